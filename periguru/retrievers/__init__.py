"""Retrievers: the nearest solved task from a case database, as an example for the prompt."""
