"""The running phone: state, effects, touch gestures, the soft keyboard and the ground truth."""
