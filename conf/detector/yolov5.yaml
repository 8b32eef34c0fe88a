# YOLOv5-family widget detector trained here on simulated screens (periguru/perception/yolo/weights/
# TRAINING.md); runs on onnxruntime. model: another ONNX file ("" = the shipped one).
defaults:
  - /schema/detector/yolov5@_here_
