# A USB webcam, a /dev/video* device, a stream URL or a video file looking at the phone in its case;
# pair it with +rectifier=markers (or contour). E.g. camera.source=/dev/video2 camera.width=1920 camera.height=1080
defaults:
  - /schema/camera/webcam@_here_
