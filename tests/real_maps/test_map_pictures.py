"""A map is one Image, not its place names and streets: through the whole perception on a drawn map,
and a plain screen of text rows that is left as it was."""

import pytest
from drawn_maps import map_screen, picture_grid_screen, settings_screen

from periguru.perception import pipeline
from periguru.perception.maps import map_pictures


@pytest.fixture(scope="module")
def perception():
    from periguru.perception.pipeline import Perception
    from periguru.plugins import get_registry

    registry = get_registry()
    names = {"detector": "uied", "ocr": "rapidocr", "icon_labeller": "none", "clusterer": "dbscan", "sorter": "xycut"}
    return Perception(*(registry.create(stage, {"name": name}) for stage, name in names.items()))


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1])
def test_a_drawn_map_is_one_image_and_its_place_names_are_dropped(perception, seed):
    drawn = map_screen(seed=seed)
    elements = list(perception.perceive(drawn.image).walk())
    maps = [e for e in elements if e.cls == "Image" and e.box.iou(drawn.map_box) > 0.85]
    assert len(maps) == 1
    inside = [e for e in elements if e is not maps[0] and drawn.map_box.ioa(e.box) > 0.6]
    assert not [e for e in inside if e.text], "the map's place names are not elements of their own"
    assert inside and all(drawn.zoom.contains(e.box.center) for e in inside), "only the zoom button over it stays"
    texts = " ".join(e.text for e in elements)
    assert "Nearby places" in texts and "Open today until 18:00" in texts


@pytest.mark.slow
def test_a_screen_of_text_rows_is_left_as_it_was(perception, monkeypatch):
    seen = []

    def recorded(image, elements, size, top):
        result = map_pictures(image, elements, size, top)
        seen.append((elements, result))
        return result

    monkeypatch.setattr(pipeline, "map_pictures", recorded)
    elements = list(perception.perceive(settings_screen().image).walk())
    ((before, after),) = seen
    assert after == before and len([e for e in before if e.text]) >= 15
    assert not [e for e in elements if e.source == "maps"]


@pytest.mark.slow
def test_a_grid_of_pictures_stays_one_image_a_card_and_no_map_spans_two(perception):
    drawn = picture_grid_screen()
    elements = list(perception.perceive(drawn.image).walk())
    for card in drawn.cards:
        assert [e for e in elements if e.cls == "Image" and e.box.iou(card) > 0.8]
    assert not [e for e in elements if e.source == "maps"]
