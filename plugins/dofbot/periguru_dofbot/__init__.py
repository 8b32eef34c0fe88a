"""PeriGuru plugin: a real arm. Actuator `dofbot` drives a Yahboom DOFBOT SE with a capacitive
stylus over its servo bus (I2C, as Yahboom's Arm_Lib); `+rig=dofbot` pairs it with the `webcam`
camera and the `markers` rectifier. Touch the stop file (rig.stop_file) or press Ctrl-C to stop it."""

from periguru import hookimpl


@hookimpl
def register_actuators(register):
    from .actuator import DofbotActuator

    register("dofbot", DofbotActuator)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_dofbot.conf"]
