# @package _global_
# A real Android phone over adb: its screenshot is the camera, `adb shell input` the finger.
# Pick the phone with rig.serial=SERIAL (see `adb devices`; default: $ANDROID_SERIAL, else the only one).
camera: {name: adb}
rectifier: {name: identity}
actuator: {name: adb}
rig:
  name: adb
  serial: ""
  adb: adb          # the adb executable, a name on PATH or a path
  timeout_s: 20.0   # one adb command longer than this means the phone is lost
