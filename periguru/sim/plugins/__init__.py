"""The simulator's own stage plugins: the `screenshot` camera and the `direct` actuator."""
