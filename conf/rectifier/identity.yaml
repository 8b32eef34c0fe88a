# The frame is already the screenshot (the simulated phone's own pixels).
defaults:
  - /schema/rectifier/identity@_here_
