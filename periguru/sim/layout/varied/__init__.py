"""Varied training screens for the detector, drawn straight onto a picture with their ground truth:
launcher home screens, iOS and Android chrome, ads, pictures, many fonts and scripts. Not an app: no
touch, no state. See `screen.varied_screen`."""
