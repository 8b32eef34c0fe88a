"""A bottom tab row on a screenshot without a navigation bar is app content, not the system's bar:
its labels are read."""

import pytest
from drawn_text import Page

from periguru.elements import Element
from periguru.geometry import Box
from periguru.perception.chrome import nav_bar_top
from periguru.plugins import get_registry


def test_labels_at_the_bottom_edge_are_not_a_navigation_bar():
    size = (864, 1920)
    labels = [Element(0, "Text", Box(x, 1805, x + 95, 1838)) for x in (40, 204, 384, 555, 743)]
    assert nav_bar_top(labels, size) == 1920
    marks = [Element(0, "Icon", Box(x, 1860, x + 50, 1910)) for x in (180, 407, 634)]  # back, home, recents
    assert nav_bar_top(marks, size) < 1860


@pytest.mark.slow
def test_a_tab_row_at_the_bottom_is_read():
    from periguru.perception.pipeline import Perception

    page = Page(width=864, height=1920, background=(30, 30, 36))
    page.text(40, 300, "History", 60, colour=(230, 230, 230))
    tabs = ["Library", "Updates", "History", "Browse", "More"]
    for k, tab in enumerate(tabs):
        page.block(Box(70 + 172 * k, 1730, 120 + 172 * k, 1780), (200, 200, 205))  # the tab's icon
        page.text(40 + 172 * k, 1802, tab, 30, colour=(220, 220, 225))
    registry = get_registry()
    stages = ("detector", "ocr", "icon_labeller", "clusterer", "sorter")
    names = ("uied", "rapidocr", "classifier", "dbscan", "xycut")
    perception = Perception(*(registry.create(s, {"name": n}) for s, n in zip(stages, names)))
    read = [e.text for e in perception.perceive(page.array()).walk() if e.text]
    assert all(tab in " ".join(read) for tab in tabs), read
