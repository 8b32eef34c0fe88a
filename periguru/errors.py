"""Errors meant for people: the CLI prints their message, never a traceback."""


class PeriguruError(Exception):
    """Something the user can fix; the message says what was wrong and what to do."""


class PluginError(PeriguruError):
    """An unknown, duplicate, broken or misconfigured plugin."""


class ImageError(PeriguruError):
    """An image that cannot be used (empty, wrong type, unreadable)."""


class ActionError(PeriguruError):
    """An action that cannot be carried out as asked; `reason` is one of periguru.episode.REASONS,
    the message is fed back to the LLM."""

    reason = "error"


class NoElementError(ActionError):
    """The action names an element id that is not on the screen."""

    reason = "no_element"


class BadTargetError(ActionError):
    """A target that cannot be touched: a grid cell outside the grid, a cell where ids are elements."""

    reason = "bad_target"


class RectifyError(PeriguruError):
    """A camera frame with no usable screen (no phone, part of it, dark, glare, too small, a bad fit):
    `reason` names which; `retry` is True where a fresh frame may help (something moved or flickered)."""

    def __init__(self, message: str, reason: str = "unusable", retry: bool = False):
        super().__init__(message)
        self.reason, self.retry = reason, retry


class HardwareError(PeriguruError):
    """A camera, phone or arm that cannot be used (missing, unplugged, not allowed, lost mid-run); the
    message is one line that says what to check."""
