"""What every layout function needs: the theme, the pixel scale, the canvas, the state and the
controller that touch handlers call back into (the phone)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from ...geometry import Box
from ..render import fonts
from ..render.canvas import Canvas, TextOp
from ..render.themes import Theme
from ..spec.model import AppSpec

# style: (size in sp, weight, line height in sp)
TEXT_STYLES = {
    "display": (32, "regular", 40),
    "headline": (24, "regular", 32),
    "title": (20, "medium", 28),
    "toolbar": (22, "regular", 28),
    "subtitle": (16, "medium", 24),
    "body": (15, "regular", 22),
    "body_small": (14, "regular", 20),
    "label": (14, "medium", 20),
    "caption": (12, "regular", 16),
    "item_title": (16, "regular", 24),
    "item_title_bold": (16, "medium", 22),
    "overline": (11, "medium", 16),
    "key": (22, "regular", 28),
    "nav_label": (12, "medium", 16),
}


class Controller(Protocol):
    """The phone, as touch handlers see it."""

    def run(self, effects, context: dict | None = None) -> None: ...
    def focus(self, field_key: str, info: dict) -> None: ...
    def toggle_var(self, name: str) -> None: ...
    def set_var(self, name: str, value) -> None: ...
    def press_key(self, code: str) -> None: ...
    def system(self, button: str) -> None: ...
    def set_page(self, key: str, var: str | None, page: int) -> None: ...
    def choose(self, effects, context: dict) -> None: ...


@dataclass
class Measured:
    lines: tuple
    height: float
    width: float
    family: str
    weight: str
    size: int
    line_height: float


class LayoutContext:
    def __init__(
        self,
        app: AppSpec,
        theme: Theme,
        width: int,
        height: int,
        seed: int,
        canvas: Canvas,
        state,
        controller: Controller,
        namespace: dict,
    ):
        self.app, self.theme, self.width, self.height, self.seed = app, theme, width, height, seed
        self.canvas, self.state, self.ctl, self.ns = canvas, state, controller, namespace
        self.dp = width / 411.43 * theme.density

    def px(self, value_dp: float) -> float:
        return value_dp * self.dp

    def radius(self, value_dp: float) -> float:
        return value_dp * self.dp * self.theme.corner

    def style(self, name: str, bold: bool = False) -> tuple[str, str, int, float]:
        size, weight, line = TEXT_STYLES.get(name, TEXT_STYLES["body"])
        if bold:
            weight = "bold"
        return self.theme.font, weight, max(6, round(size * self.dp)), line * self.dp

    def measure(
        self, text: str, style: str = "body", width: float = 1e9, max_lines: int = 0, bold: bool = False
    ) -> Measured:
        family, weight, size, line = self.style(style, bold)
        text = "" if text is None else str(text)
        if style == "overline":
            text = text.upper()
        lines = tuple(fonts.wrap(family, weight, size, text, max(width, size), max_lines)) if text else ()
        widest = max((fonts.text_width(family, weight, size, ln) for ln in lines), default=0.0)
        return Measured(lines, line * len(lines), min(widest, width), family, weight, size, line)

    def draw_text(self, m: Measured, x: float, y: float, color, width: float | None = None, align: str = "left") -> Box:
        """Draw measured text; returns the tight box of the ink area (for ground truth)."""
        width = m.width if width is None else width
        self.canvas.text(TextOp(x, y, m.lines, m.family, m.weight, m.size, m.line_height, color, width, align))
        if align == "center":
            x0 = x + (width - m.width) / 2
        elif align == "right":
            x0 = x + width - m.width
        else:
            x0 = x
        return Box(x0, y, x0 + max(m.width, 1), y + max(m.height, 1))

    def value(self, compiled, namespace: dict | None = None, default: Any = None):
        if compiled is None:
            return default
        return compiled.render(self.ns if namespace is None else namespace)

    def text_of(self, compiled, namespace: dict | None = None) -> str:
        value = self.value(compiled, namespace, "")
        return "" if value is None else str(value)

    def truth(self, compiled, namespace: dict | None = None, default: bool = True) -> bool:
        if compiled is None:
            return default
        return bool(compiled.evaluate(self.ns if namespace is None else namespace))

    def with_context(self, **context) -> dict:
        return {**self.ns, **context}

    def resource_id(self, short: str | None) -> str:
        return self.app.resource_id(short) if short else ""
