"""The pipeline's contract: timings, ids in reading order, a screen that survives JSON, and the
stage plugins and their config files."""
import inspect
import json
from pathlib import Path

import pytest
import yaml

from periguru.plugins import get_registry
from periguru.screen import Screen

CONF = Path(__file__).resolve().parents[2] / "conf"
OURS = {"rectifier": ["identity"], "detector": ["uied"], "ocr": ["rapidocr", "tesseract", "paddleocr"],
        "icon_labeller": ["none"], "clusterer": ["dbscan", "none"], "sorter": ["xycut", "rows"]}


def test_every_stage_is_timed(perceived):
    assert set(perceived.timings) >= {"detector", "keyboard", "ocr", "merge", "icon_labeller", "clusterer",
                                      "sorter"}
    assert all(ms >= 0 for ms in perceived.timings.values())


def test_ids_are_the_reading_order(perceived):
    walked = [e.id for e in perceived.walk()]
    assert walked == perceived.order == list(range(1, len(walked) + 1))
    texts = [e.text for e in perceived.walk() if e.text]
    assert texts.index("Contacts") < texts.index("Alice Johnson") < texts.index("Bob Martinez") < \
        texts.index("Show online only") < texts.index("SEND")


def test_a_screen_survives_json(perceived):
    again = Screen.from_dict(json.loads(json.dumps(perceived.to_dict())))
    assert again.to_dict() == perceived.to_dict()


def test_the_document_shows_lists_as_list_items(perceived):
    from periguru.formatters.document import render_document

    document = render_document(perceived)
    assert 'class="List"' in document and document.count('class="ListItem"') == 6
    assert "Alice Johnson" in document


@pytest.mark.parametrize("stage,name", [(s, n) for s, names in OURS.items() for n in names])
def test_each_config_file_names_its_plugin_and_its_defaults(stage, name):
    data = yaml.safe_load((CONF / stage / f"{name}.yaml").read_text())
    assert data.pop("name") == name
    cls = get_registry().get(stage, name).cls
    defaults = {k: (list(p.default) if isinstance(p.default, tuple) else p.default)
                for k, p in inspect.signature(cls).parameters.items() if k != "session"}
    assert data == defaults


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
