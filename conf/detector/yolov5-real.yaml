# The yolov5 detector fine-tuned for real screens (varied training screens and the paper's
# augmentations): better on real screenshots, a little worse on the simulator's
# (periguru/perception/yolo/weights/TRAINING.md).
defaults:
  - /schema/detector/yolov5@_here_
model: gui-yolov5-real.onnx
