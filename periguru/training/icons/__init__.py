"""Training the `classifier` icon labeller (needs the [train] extra): `python -m periguru.training.icons`."""
