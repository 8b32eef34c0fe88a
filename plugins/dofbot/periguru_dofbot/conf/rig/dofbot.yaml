# @package _global_
# A real rig: a webcam looks down at the phone in its marker case, the markers rectifier turns its
# frame into the screenshot, a Yahboom DOFBOT SE taps with a capacitive stylus.
# First: `periguru calibrate +rig=dofbot` (the arm taps a grid; the camera sees where). Every `rig:`
# value is optional (defaults: periguru_dofbot.settings.DofbotSettings). Stop the arm: touch rig.stop_file.
camera: {name: webcam}
rectifier: {name: markers}
actuator: {name: dofbot}
rig:
  name: dofbot
  calibrator: periguru_dofbot.calibrate:calibrate_from_config
  i2c_device: /dev/i2c-1
  glass_z: 0.012          # m: the phone's glass above the table the arm stands on (measure it)
  press_depth: 0.003      # m past the glass
  max_press_depth: 0.008  # m: never deeper, whatever is asked
  max_servo_speed_dps: 150.0
  stop_file: /tmp/periguru-stop
