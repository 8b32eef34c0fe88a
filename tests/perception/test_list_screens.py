"""List grouping on real phone screens, one test per way a list used to be missed. Tuning themes
only: the benchmark's held-out themes stay unseen."""

import pytest

from periguru.evaluation.scoring import match, truths_from_nodes

phone_module = pytest.importorskip("periguru.sim.runtime.phone")
SIZE = (1080, 2340)


def shown(app, screen, theme, keyboard=False, opened=None):
    """The phone on `screen`; with `opened`, on the screen its first list item opens (named so)."""
    phone = phone_module.Phone(app, theme=theme, size=SIZE, seed=0, start=screen)
    if opened:
        item = next(n for n in phone.nodes() if n.vins == "ListItem" and n.on_tap)
        phone.tap(item.bounds.center.x, item.bounds.center.y)
        assert phone.screen_name == opened
    if keyboard:
        field = next(n for n in phone.nodes() if n.vins == "EditText" and n.on_tap)
        phone.tap(field.bounds.center.x, field.bounds.center.y)
        assert phone.keyboard_visible
    return phone


def perceived_items(perception, phone):
    """(the phone's list items, the perceived ListItem boxes, the perceived screen)."""
    screen = perception.perceive(phone.screenshot())
    _, items = truths_from_nodes(phone.hierarchy(), SIZE)
    return items, [e.box for e in screen.walk() if e.cls == "ListItem"], screen


def found(items, predicted):
    return len(match(items, predicted, 0.5))


@pytest.mark.parametrize(
    "app,screen,theme,opened",
    [
        ("campus", "home", "sunset-dark-large", "course"),  # a check icon leading, a bookmark trailing each row
        ("lingo", "home", "slate-dark-compact", None),  # one row's icon read as text: the others vote it in
        ("flashcards", "home", "rose-dark", None),  # subtitles of two rows merged: every other row chains
        ("chirp", "search", "sunset-dark-large", None),  # the search field's icon and a tab's stay out
    ],
)
@pytest.mark.slow
def test_every_item_of_a_regular_list_is_found(perception, app, screen, theme, opened):
    items, predicted, _ = perceived_items(perception, shown(app, screen, theme, opened=opened))
    assert items and found(items, predicted) == len(items)


@pytest.mark.slow
def test_rows_with_a_leading_and_a_trailing_icon_are_rows_not_a_grid(perception):
    phone = shown("campus", "home", "sunset-dark-large", opened="course")
    items, predicted, _ = perceived_items(perception, phone)
    rows = [b for b in predicted if b.width >= 0.95 * SIZE[0]]
    assert found(items, rows) == len(items)
    assert not [b for b in predicted if b.width < 0.2 * SIZE[0]]  # no item of a lone icon


@pytest.mark.slow
def test_two_items_alone_on_screen_are_a_list(perception):
    """The deals under the category grid: two complete items and a third cut by the tab bar."""
    phone = shown("bazaar", "home", "dark")
    items, predicted, _ = perceived_items(perception, phone)
    deals = [b for b in items if b.width >= 0.95 * SIZE[0]]
    assert len(deals) == 3 and found(deals, predicted) == 3


@pytest.mark.slow
def test_a_grid_keeps_its_row_cut_by_the_tab_bar(perception):
    phone = shown("bazaar", "category", "ocean")
    items, predicted, _ = perceived_items(perception, phone)
    cut = [b for b in items if b.y1 >= max(i.y1 for i in items) - 1]
    assert len(cut) == 2 and cut[0].height < 0.8 * items[0].height
    assert found(items, predicted) == len(items)


@pytest.mark.slow
def test_one_row_of_a_grid_and_its_cut_second_row_are_four_cells(perception):
    phone = shown("shop", "home", "ocean")
    items, predicted, _ = perceived_items(perception, phone)
    assert len(items) == 4 and found(items, predicted) == 4


@pytest.mark.parametrize(
    "app,screen,theme",
    [
        ("shop", "orders", "forest"),  # one order: icon, title over subtitle, icon
        ("bazaar", "cart", "slate-dark-compact"),  # one cart line right under a compact toolbar
        ("bazaar", "cart", "sunset-dark-large"),  # its picture read by OCR as "0"
        ("headlines", "home", "rose-dark"),  # the lead story's card
    ],
)
@pytest.mark.slow
def test_a_list_of_one_is_found_by_its_shape(perception, app, screen, theme):
    items, predicted, _ = perceived_items(perception, shown(app, screen, theme))
    assert items and found(items, predicted) == len(items)


@pytest.mark.slow
def test_a_profile_header_is_not_a_list_item(perception):
    phone = shown("lingo", "profile", "sand")
    avatar = next(n.bounds for n in phone.nodes() if n.vins == "Image")
    _, predicted, _ = perceived_items(perception, phone)
    assert not [b for b in predicted if b.ioa(avatar) > 0.5]


def test_cards_cut_by_the_keyboard_stay_two_pictures(perception):
    from periguru.perception.uied import UiedDetector

    phone = shown("shop", "home", "ocean", keyboard=True)
    _, cards = truths_from_nodes(phone.hierarchy(), SIZE)
    assert len(cards) == 2
    images = [e.box for e in UiedDetector().detect(phone.screenshot()) if e.cls == "Image"]
    assert len(match(cards, images, 0.8)) == 2
    assert not [b for b in images if all(b.ioa(card) > 0.8 for card in cards)]  # not one across both
