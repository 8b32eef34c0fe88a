# @package _global_
# The simulated rig with the `contour` rectifier (the screen's quad from its edges, no markers). The rig's
# camera sees the phone's top at the image's left.
defaults:
  - mujoco
  - _self_
rectifier: {name: contour, top: image_left}
