# No markers: the lit screen inside its dark bezel. rectifier.top says which end is the phone's top
# (image_top: the end nearer the image's top; image_bottom, image_left, image_right).
defaults:
  - /schema/rectifier/contour@_here_
