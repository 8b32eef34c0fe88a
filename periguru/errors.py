"""Errors meant for people: the CLI prints their message, never a traceback."""


class PeriguruError(Exception):
    """Something the user can fix; the message says what was wrong and what to do."""


class PluginError(PeriguruError):
    """An unknown, duplicate, broken or misconfigured plugin."""


class ImageError(PeriguruError):
    """An image that cannot be used (empty, wrong type, unreadable)."""
