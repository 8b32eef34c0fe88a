"""Evaluation: scoring perceived screens against ground truth, and the themes every benchmark and
trainer holds out (held_out.HELD_OUT_THEMES)."""
