"""Perception: from a screenshot to a structured `Screen`."""
