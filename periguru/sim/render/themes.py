"""Themes: a palette, a light or dark mode and a density, e.g. "light", "ocean-dark", "sand-compact".

The plain `light` and `dark` themes use the app's brand colour; a named palette replaces it and
also brings its own font and corner style, so that nothing can be tuned to one look.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...errors import PeriguruError

RGB = tuple[int, int, int]

# palette: (primary colour, font family, corner radius factor)
PALETTES = {
    "app": (None, "roboto", 1.0),
    "ocean": ("#0061A4", "roboto", 1.0),
    "forest": ("#386A20", "dejavu", 0.6),
    "sunset": ("#C1440E", "roboto", 1.4),
    "grape": ("#6750A4", "roboto", 1.6),
    "rose": ("#984061", "dejavu", 1.0),
    "slate": ("#455A64", "roboto-condensed", 0.3),
    "sand": ("#7D5700", "dejavu-serif", 0.8),
}
MODES = ("light", "dark")
DENSITIES = {"compact": 0.9, "normal": 1.0, "large": 1.12}
DEFAULT_BRAND = "#1A73E8"


def hex_rgb(value: str) -> RGB:
    value = value.strip().lstrip("#")
    if len(value) == 3:
        value = "".join(c * 2 for c in value)
    if len(value) != 6:
        raise ValueError(f"not a colour: #{value}")
    return tuple(int(value[i : i + 2], 16) for i in (0, 2, 4))


def mix(a: RGB, b: RGB, t: float) -> RGB:
    return tuple(round(x + (y - x) * t) for x, y in zip(a, b))


def luminance(c: RGB) -> float:
    return (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255


def readable_on(background: RGB) -> RGB:
    return (255, 255, 255) if luminance(background) < 0.55 else (20, 20, 24)


@dataclass(frozen=True)
class Theme:
    name: str
    dark: bool
    font: str
    density: float
    corner: float
    primary: RGB
    on_primary: RGB
    primary_container: RGB
    on_primary_container: RGB
    background: RGB
    surface: RGB
    surface_variant: RGB
    on_surface: RGB
    muted: RGB
    outline: RGB
    divider: RGB
    error: RGB
    scrim: RGB
    status_bar: RGB
    nav_bar: RGB
    keyboard: RGB
    key: RGB
    key_special: RGB
    key_text: RGB
    toast: RGB
    on_toast: RGB
    extras: dict = field(default_factory=dict, compare=False)

    def color(self, role: str) -> RGB:
        return {
            "default": self.on_surface,
            "muted": self.muted,
            "primary": self.primary,
            "error": self.error,
            "on_primary": self.on_primary,
        }.get(role, self.on_surface)


def _build(name: str, mode: str, palette: str, density: str, brand: str | None) -> Theme:
    primary_hex, family, corner = PALETTES[palette]
    base = hex_rgb(primary_hex or brand or DEFAULT_BRAND)
    white, black = (255, 255, 255), (0, 0, 0)
    if mode == "light":
        primary = base
        background = mix(white, base, 0.025)
        surface = mix(white, base, 0.05)
        return Theme(
            name=name,
            dark=False,
            font=family,
            density=DENSITIES[density],
            corner=corner,
            primary=primary,
            on_primary=readable_on(primary),
            primary_container=mix(white, base, 0.18),
            on_primary_container=mix(base, black, 0.55),
            background=background,
            surface=surface,
            surface_variant=mix(white, base, 0.1),
            on_surface=(28, 27, 31),
            muted=(92, 92, 100),
            outline=(121, 116, 126),
            divider=mix(white, (60, 60, 60), 0.14),
            error=(179, 38, 30),
            scrim=(0, 0, 0),
            status_bar=mix(white, base, 0.08),
            nav_bar=mix(white, base, 0.06),
            keyboard=(232, 234, 237),
            key=(255, 255, 255),
            key_special=(200, 204, 210),
            key_text=(32, 33, 36),
            toast=(50, 50, 54),
            on_toast=(240, 240, 240),
        )
    primary = mix(base, white, 0.45)
    background = mix((18, 18, 20), base, 0.04)
    return Theme(
        name=name,
        dark=True,
        font=family,
        density=DENSITIES[density],
        corner=corner,
        primary=primary,
        on_primary=readable_on(primary),
        primary_container=mix((30, 30, 34), base, 0.45),
        on_primary_container=mix(white, base, 0.2),
        background=background,
        surface=mix((28, 28, 31), base, 0.06),
        surface_variant=mix((44, 44, 48), base, 0.08),
        on_surface=(230, 225, 229),
        muted=(170, 168, 176),
        outline=(147, 143, 153),
        divider=(60, 60, 64),
        error=(242, 184, 181),
        scrim=(0, 0, 0),
        status_bar=mix((18, 18, 20), base, 0.06),
        nav_bar=mix((14, 14, 16), base, 0.04),
        keyboard=(33, 33, 36),
        key=(60, 61, 65),
        key_special=(45, 46, 50),
        key_text=(232, 234, 237),
        toast=(228, 226, 230),
        on_toast=(30, 30, 32),
    )


def parse_theme(name: str, brand: str | None = None) -> Theme:
    """`[palette-]light|dark[-compact|-normal|-large]`; a palette alone means its light mode."""
    if not isinstance(name, str) or not name.strip():
        raise PeriguruError(f"a theme must be a name such as {', '.join(theme_names()[:6])}")
    tokens = name.strip().lower().split("-")
    palette, mode, density = "app", "light", "normal"
    seen = set()
    for token in tokens:
        if token in PALETTES and "palette" not in seen:
            palette = token
            seen.add("palette")
        elif token in MODES and "mode" not in seen:
            mode = token
            seen.add("mode")
        elif token in DENSITIES and "density" not in seen:
            density = token
            seen.add("density")
        else:
            raise PeriguruError(
                f"unknown theme {name!r}: write [palette-]light|dark[-density] with palette one of "
                f"{', '.join(p for p in PALETTES if p != 'app')} and density one of "
                f"{', '.join(DENSITIES)} (e.g. 'dark', 'ocean-dark', 'sand-compact')"
            )
    return _build(name, mode, palette, density, brand)


def theme_names() -> list[str]:
    """A representative set: plain light/dark, every palette in both modes, two densities."""
    names = ["light", "dark", "light-compact", "dark-large"]
    for palette in PALETTES:
        if palette != "app":
            names += [palette, f"{palette}-dark"]
    return names + ["ocean-compact", "sunset-dark-large", "slate-dark-compact"]
