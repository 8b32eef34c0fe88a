"""Actuators: turn an action into touches on a phone (simulated or real)."""
