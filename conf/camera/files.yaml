# Photos of your phone: an image, a folder of images (in name order) or a glob. Pair it with
# +rectifier=markers or +rectifier=contour. E.g. camera.path=photos/ camera.loop=true
defaults:
  - /schema/camera/files@_here_
