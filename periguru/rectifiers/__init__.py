"""Rectifiers: from a camera frame to an upright screenshot of the phone's screen."""
