# The yolov5 detector fine-tuned for real screens (varied training screens, the paper's
# augmentations, tight warped labels, position jitter): the best on real screenshots; the default
# model is a mix of it with the base model (periguru/perception/yolo/weights/TRAINING.md).
defaults:
  - /schema/detector/yolov5@_here_
model: gui-yolov5-real.onnx
