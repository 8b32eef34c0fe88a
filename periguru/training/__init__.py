"""Training the learned perception models on the simulated phone (needs the [train] extra):
`python -m periguru.training.yolo` (the `yolov5` detector) and `python -m periguru.training.icons`
(the `classifier` icon labeller). The runtime loads what they write from periguru/perception/*/weights/."""
