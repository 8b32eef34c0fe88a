"""Rendering: the draw list, the painter, fonts, icons, generated pictures and themes."""
