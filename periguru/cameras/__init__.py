"""Cameras: where the picture of the phone comes from."""
