"""The pipeline's contract: timings, ids in reading order, a screen that survives JSON, and the
stage plugins (their config files are checked in tests/core/test_config.py)."""

import json

import pytest

from periguru.plugins import get_registry
from periguru.screen import Screen


def test_every_stage_is_timed(perceived):
    assert set(perceived.timings) >= {"detector", "keyboard", "ocr", "merge", "icon_labeller", "clusterer", "sorter"}
    assert all(ms >= 0 for ms in perceived.timings.values())


def test_ids_are_the_reading_order(perceived):
    walked = [e.id for e in perceived.walk()]
    assert walked == perceived.order == list(range(1, len(walked) + 1))
    texts = [e.text for e in perceived.walk() if e.text]
    assert (
        texts.index("Contacts")
        < texts.index("Alice Johnson")
        < texts.index("Bob Martinez")
        < texts.index("Show online only")
        < texts.index("SEND")
    )


def test_a_screen_survives_json(perceived):
    again = Screen.from_dict(json.loads(json.dumps(perceived.to_dict())))
    assert again.to_dict() == perceived.to_dict()


def test_the_document_shows_lists_as_list_items(perceived):
    from periguru.formatters.document import render_document

    document = render_document(perceived)
    assert 'class="List"' in document and document.count('class="ListItem"') == 6
    assert "Alice Johnson" in document


def test_the_identity_rectifier_checks_the_frame(painted):
    from periguru.errors import ImageError
    from periguru.screen import Frame

    rectifier = get_registry().create("rectifier", {"name": "identity"})
    assert (rectifier.rectify(Frame(painted.image)) == painted.image).all()
    with pytest.raises(ImageError):
        rectifier.rectify(Frame(None))


def test_a_misspelt_parameter_is_refused():
    from periguru.errors import PluginError

    with pytest.raises(PluginError, match="det_sid"):
        get_registry().create("ocr", {"name": "rapidocr", "det_sid": 640})
    with pytest.raises(PluginError, match="direction"):
        get_registry().create("clusterer", {"name": "dbscan", "directions": ["diagonal"]})
