defaults:
  - /schema/camera/screenshot@_here_
