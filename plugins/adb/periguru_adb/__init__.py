"""PeriGuru plugin: a real Android phone over adb, the software route for users without an arm.
Camera `adb` (the phone's screenshot), actuator `adb` (`input tap / swipe / text / keyevent`);
`+rig=adb` picks both, with the identity rectifier. Needs Android's `adb` on PATH."""

from periguru import hookimpl


@hookimpl
def register_cameras(register):
    from .camera import AdbCamera

    register("adb", AdbCamera)


@hookimpl
def register_actuators(register):
    from .actuator import AdbActuator

    register("adb", AdbActuator)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_adb.conf"]
