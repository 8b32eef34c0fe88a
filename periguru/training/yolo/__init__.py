"""Training the `yolov5` detector (needs the [train] extra): `python -m periguru.training.yolo`."""
