"""Layout: one screen of an app spec as draw operations, ground-truth nodes and touch targets."""
