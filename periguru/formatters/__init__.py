"""Formatters: how a perceived screen is written into the prompt."""
