# A small CNN trained here on the simulated phone's icon glyphs (periguru/perception/icons/weights/
# TRAINING.md); runs on onnxruntime. model: another ONNX file ("" = the shipped one, labels.json beside
# it); confidence: the least softmax score for an icon to get its glyph's name.
defaults:
  - /schema/icon_labeller/classifier@_here_
