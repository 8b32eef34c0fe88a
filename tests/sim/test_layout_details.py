"""Layout details on real rendered screens: meta text beside trailing buttons, characters the theme's
font lacks, icons in grids, subtitles in large toolbars."""

import numpy as np
import pytest
from sim_helpers import all_nodes, find

from periguru.sim.render import fonts
from periguru.sim.runtime.phone import Phone
from periguru.sim.spec.loader import load_app_text

PLAIN = """\
id: plain
name: Plain
start: home
data:
  mails:
    - {id: m1, sender: Ada Lovelace, subject: "Notes on the engine, with a rather long subject line", time: "Yesterday"}
    - {id: m2, sender: Bob, subject: "Lunch?", time: "12:45"}
    - {id: m3, sender: Charles Babbage, subject: "Difference engine parts", time: "Mon"}
state:
  starred: []
screens:
  home:
    toolbar: {title: Inbox}
    body:
      - type: list
        id: mails
        items: mails
        item:
          avatar: "avatar:{item.sender}"
          title: "{item.sender}"
          subtitle: "{item.subject}"
          meta: "{item.time}"
          trailing: {icon: star_border, desc: Star, on_tap: [{toggle_in: {starred: "{item.id}"}}]}
      - type: list
        id: short
        items: mails
        item: {title: "{item.sender}", meta: "{item.time}", trailing: {icon: more_vert, desc: More}}
"""


def parts(item):
    texts = [n for n in item.walk() if n.vins == "Text"]
    icon = next(n for n in item.walk() if n.vins == "Icon")
    return texts, icon


@pytest.mark.parametrize("size", [(1080, 2340), (720, 1600)])
@pytest.mark.parametrize("list_id", ["mails", "short"])
def test_meta_and_trailing_button_do_not_overlap_in_plain_lists(size, list_id):
    phone = Phone(load_app_text(PLAIN, "plain.yaml"), size=size)
    items = [n for n in all_nodes(phone) if n.vins == "ListItem" and n.list_id == list_id]
    assert len(items) == 3
    for item in items:
        texts, icon = parts(item)
        meta = next(t for t in texts if t.text in ("Yesterday", "12:45", "Mon"))
        assert meta.bounds.intersection(icon.bounds) == 0, item.describe()
        assert meta.bounds.intersection(icon.hit) == 0, "the meta text lies under the button's touch area"
        assert meta.bounds.x1 <= icon.hit.x0
        for other in texts:
            if other is not meta:
                assert other.bounds.intersection(meta.bounds) == 0 and other.bounds.x1 <= meta.bounds.x0
        assert item.bounds.x0 <= meta.bounds.x0 and icon.bounds.x1 <= item.bounds.x1


def test_the_trailing_button_still_works_beside_the_meta_text():
    phone = Phone(load_app_text(PLAIN, "plain.yaml"))
    icon = parts(find(phone, list="mails", index=1))[1]
    phone.tap(icon.bounds.center.x, icon.bounds.center.y)
    assert phone.state["starred"] == ["m2"]


SYMBOLS = """\
id: symbols
name: Symbols
start: home
screens:
  home:
    body:
      - {type: text, id: full, text: "★★★", style: headline}
      - {type: text, id: empty, text: "☆☆☆", style: headline}
      - {type: text, id: mixed_full, text: "Rated ★ 4", style: headline}
      - {type: text, id: mixed_empty, text: "Rated ☆ 4", style: headline}
"""


def ink(image, node, background) -> np.ndarray:
    x0, y0, x1, y1 = node.bounds.rounded()
    return np.abs(image[y0:y1, x0:x1].astype(int) - background).sum(axis=2) > 120


@pytest.mark.parametrize("theme", ["light", "slate-dark", "sand"])
def test_characters_missing_from_the_font_are_drawn_from_dejavu(theme):
    phone = Phone(load_app_text(SYMBOLS, "symbols.yaml"), theme=theme)
    image = phone.screenshot()
    background = np.array(phone.theme.background)
    for filled, outlined, stars in (("full", "empty", 3), ("mixed_full", "mixed_empty", 1)):
        a = ink(image, find(phone, id=filled), background)
        b = ink(image, find(phone, id=outlined), background)
        # With the font's empty box for both, the two would be drawn the same; a filled star has
        # more ink than an outlined one.
        assert a.shape == b.shape and a.sum() - b.sum() > 150 * stars, theme
    from periguru.sim.render.canvas import TextOp

    size = next(op.size for op in phone.layout().ops if isinstance(op, TextOp) and op.lines == ("★★★",))
    width = fonts.font("dejavu", "regular", size).getlength("★★★")
    assert abs(find(phone, id="full").bounds.width - width) <= 2


def test_text_runs_split_only_where_the_font_lacks_a_glyph():
    assert fonts.runs("roboto", "regular", "Plain text, 12 €") == ((False, "Plain text, 12 €"),)
    assert fonts.runs("roboto", "medium", "4.5 ★ → ok") == (
        (False, "4.5 "),
        (True, "★"),
        (False, " "),
        (True, "→"),
        (False, " ok"),
    )
    assert fonts.text_width("roboto", "regular", 30, "a★") == pytest.approx(
        fonts.font("roboto", "regular", 30).getlength("a") + fonts.font("dejavu", "regular", 30).getlength("★")
    )


def test_grid_items_show_their_icon():
    phone = Phone("bazaar")
    image = phone.screenshot()
    for index, name in enumerate(("devices", "kitchen", "checkroom")):
        item = find(phone, list="categories", index=index)
        icon = next(n for n in item.walk() if n.vins == "Icon")
        title = next(n for n in item.walk() if n.vins == "Text")
        assert icon.content_desc == name.replace("_", " ")
        assert icon.bounds.y1 <= title.bounds.y0 and item.bounds.x0 <= icon.bounds.x0
        x0, y0, x1, y1 = icon.bounds.rounded()
        patch = image[y0:y1, x0:x1].astype(int)
        assert np.abs(patch - patch[0, 0]).sum(axis=2).max() > 100


def test_a_grid_item_rejects_what_it_cannot_show():
    from periguru.sim.errors import SpecError

    text = PLAIN.replace("      - type: list\n        id: short", "      - type: grid\n        id: short", 1)
    with pytest.raises(SpecError, match="unknown key 'meta'"):
        load_app_text(text, "plain.yaml")


def test_a_large_toolbar_shows_its_subtitle_under_the_title():
    phone = Phone("headlines")
    bar = find(phone, vins="UpperTaskBar")
    title = find(phone, id="toolbar_title")
    subtitle = find(phone, id="toolbar_subtitle")
    assert subtitle.text.startswith("Today · ")
    assert title.bounds.y1 <= subtitle.bounds.y0 and subtitle.bounds.y1 <= bar.bounds.y1
    assert abs(subtitle.bounds.x0 - title.bounds.x0) <= 2
    image = phone.screenshot()
    x0, y0, x1, y1 = subtitle.bounds.rounded()
    assert np.abs(image[y0:y1, x0:x1].astype(int) - np.array(phone.theme.background)).sum(axis=2).max() > 100
    plain = find(Phone("campus"), vins="UpperTaskBar")
    assert bar.bounds.height - plain.bounds.height == pytest.approx(24 * phone.dp, abs=1.5)
