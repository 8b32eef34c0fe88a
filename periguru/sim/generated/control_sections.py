"""Generated controls and content: settings toggles, forms, a media player, a profile header, filter
chips, decoration and a carousel, with the tasks they allow."""

from __future__ import annotations

from . import content as C
from .builder import Candidate, ScreenBuilder, person


def settings_section(b: ScreenBuilder) -> None:
    rng = b.rng
    labels = b.pick(C.SETTINGS, rng.randint(3, 6))
    b.suggest_titles("Settings", "Notifications", "Privacy", "Connections", "Preferences")
    if rng.random() < 0.5:
        b.body.append(
            {
                "type": "text",
                "text": rng.choice(["General", "Connections", "Privacy", "Notifications", "Display"]),
                "style": "overline",
                "color": "primary",
            }
        )
    for label in labels:
        var = b.name("opt")
        value = rng.random() < 0.5
        b.state[var] = value
        checkbox = rng.random() < 0.3
        b.body.append({"type": "checkbox" if checkbox else "switch", "id": var, "label": label, "var": var})
        if checkbox:
            verb = "Uncheck" if value else "Check"
        else:
            verb = "Turn off" if value else "Turn on"
        b.add(
            Candidate(
                "toggle",
                f'{verb} "{label}"',
                f"{'not ' if value else ''}{var}",
                [{"tap": {"id": var}}],
                ["checkbox" if checkbox else "switch"],
            )
        )
    if rng.random() < 0.4:
        b.body.append({"type": "divider"})


def form_section(b: ScreenBuilder) -> None:
    rng = b.rng
    fields = b.pick(C.FIELDS, rng.randint(2, 4))
    b.suggest_titles("Sign in", "Create account", "Checkout", "Contact us", "Edit profile", "Delivery details")
    style = rng.choice(["outlined", "filled"])
    for label, key in fields:
        var = b.name("field")
        b.state[var] = ""
        b.body.append(
            {"type": "text_field", "id": var, "var": var, "hint": label, "style": style, "password": key == "password"}
        )
        value = rng.choice(C.FIELD_VALUES[key])
        b.add(
            Candidate(
                "text",
                f'Enter "{value}" as the {label.lower()}',
                f"{var}.strip().lower() == {value.lower()!r}",
                [{"tap": {"id": var}}, {"text": value}],
                ["text"],
            )
        )
    if rng.random() < 0.6:
        label = b.pick(C.CHECKS)[0]
        var = b.name("check")
        b.state[var] = False
        b.body.append({"type": "checkbox", "id": var, "label": label, "var": var})
        b.add(Candidate("toggle", f'Tick "{label}"', var, [{"tap": {"id": var}}], ["checkbox"]))
    label, done = b.pick(C.BUTTONS)[0]
    bid = b.name("button")
    b.state[f"{bid}_pressed"] = False
    b.body.append(
        {
            "type": "button",
            "id": bid,
            "label": label,
            "full_width": rng.random() < 0.7,
            "on_tap": [{"set": {f"{bid}_pressed": True}}],
        }
    )
    b.add(Candidate("button", f'Press "{label}"', f"{bid}_pressed", [{"tap": {"id": bid}}], []))


def media_section(b: ScreenBuilder) -> None:
    rng = b.rng
    song = b.pick(C.SONGS)[0]
    b.suggest_titles("Now playing", "Player", "Music")
    b.body.append({"type": "image", "image": f"art:{song}", "height": rng.choice([220, 260, 300]), "shape": "rounded"})
    b.body.append({"type": "text", "text": song, "style": "headline", "align": "center"})
    b.body.append({"type": "text", "text": rng.choice(C.ARTISTS), "color": "muted", "align": "center"})
    controls = [m for m in C.MEDIA if rng.random() < 0.8 or m[0] in ("play_arrow", "skip_next")]
    row = []
    for icon, desc, ask in controls:
        row.append(
            {
                "type": "icon",
                "icon": icon,
                "desc": desc,
                "size": 36 if icon == "play_arrow" else 28,
                "on_tap": b.action(icon),
            }
        )
        b.add(Candidate("icon", ask, f"last == {icon!r}", [{"tap": {"desc": desc}}], ["icon"]))
    b.body.append({"type": "row", "justify": "between", "children": row})


def profile_section(b: ScreenBuilder) -> None:
    rng = b.rng
    name = person(b)
    b.suggest_titles("Profile", name, "Creator")
    b.body.append(
        {
            "type": "row",
            "children": [
                {"type": "image", "image": f"avatar:{name}", "width": 72, "height": 72, "shape": "circle"},
                {
                    "type": "column",
                    "flex": 1,
                    "children": [
                        {"type": "text", "text": name, "style": "title"},
                        {
                            "type": "text",
                            "text": f"{rng.randint(10, 900)} posts · {rng.randint(1, 99)}K followers",
                            "style": "caption",
                            "color": "muted",
                        },
                    ],
                },
            ],
        }
    )
    b.body.append(
        {
            "type": "text",
            "text": rng.choice(
                [
                    "Photographer and coffee lover.",
                    "Runner, reader, cook.",
                    "Travelling the world one city at a time.",
                    "Designer at a small studio.",
                ]
            ),
        }
    )
    buttons = b.pick(
        [
            ("Follow", "follow", "Follow {}"),
            ("Message", "message", "Send {} a message"),
            ("Subscribe", "subscribe", "Subscribe to {}"),
            ("Share profile", "share", "Share {}'s profile"),
        ],
        rng.randint(2, 3),
    )
    row = []
    for label, value, ask in buttons:
        style = "filled" if not row else "outlined"
        row.append({"type": "button", "label": label, "style": style, "on_tap": b.action(value)})
        b.add(Candidate("button", ask.format(name), f"last == {value!r}", [{"tap": {"text": label}}], []))
    b.body.append({"type": "row", "children": row})


def chips_section(b: ScreenBuilder) -> None:
    rng = b.rng
    labels = rng.choice(C.CHIP_SETS)
    var = b.name("chip")
    b.state[var] = labels[0]
    b.body.append(
        {"type": "chips", "id": var, "var": var, "items": [{"label": label, "value": label} for label in labels]}
    )
    target = rng.choice(labels[1:])
    b.add(Candidate("chips", f'Filter by "{target}"', f"{var} == {target!r}", [{"tap": {"text": target}}], ["tabs"]))


def decor_section(b: ScreenBuilder) -> None:
    """Content with nothing to do: a banner, a headline and a paragraph."""
    rng = b.rng
    topic = rng.choice(C.HEADLINES)
    if rng.random() < 0.6:
        b.body.append(
            {
                "type": "image",
                "image": f"{rng.choice(['photo', 'pattern', 'art'])}:{topic}",
                "height": rng.choice([120, 160, 200]),
                "shape": rng.choice(["rect", "rounded"]),
            }
        )
    b.body.append({"type": "text", "text": topic, "style": rng.choice(["headline", "title"])})
    b.body.append(
        {
            "type": "text",
            "text": rng.choice(
                [
                    "Everything you need in one place. Updated every morning.",
                    "Tap an item to see the details, or press and hold to select it.",
                    "Your changes are saved automatically on this device.",
                    "Free delivery on orders over $30 this week only.",
                ]
            ),
            "color": "muted",
            "style": "body",
        }
    )


def carousel_section(b: ScreenBuilder) -> None:
    rng = b.rng
    var = b.name("page")
    b.state[var] = 0
    pages = [{"image": f"photo:{t}", "title": t} for t in b.pick(C.PHOTOS, rng.randint(3, 5))]
    b.body.append({"type": "carousel", "id": var, "pages": pages, "var": var, "height": rng.choice([150, 180])})
