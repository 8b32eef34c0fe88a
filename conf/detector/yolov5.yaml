# YOLOv5-family widget detector trained here on simulated screens (periguru/perception/yolo/weights/
# TRAINING.md); runs on onnxruntime. model: another ONNX file ("" = the shipped one).
name: yolov5
model: ""
confidence: 0.65
overlap: 0.6
