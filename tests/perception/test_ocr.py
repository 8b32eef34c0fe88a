"""The OCR readers and the text geometry around them."""

import shutil

import numpy as np
import pytest

from periguru.elements import Element
from periguru.errors import PluginError
from periguru.evaluation.scoring import text_errors
from periguru.geometry import Box
from periguru.perception.ocr_boxes import clean_text
from periguru.perception.rapidocr_reader import RapidOcrReader
from periguru.perception.text_boxes import line_box, merge_paragraphs
from periguru.perception.text_lines import merge_lines
from periguru.plugins import get_registry


def accuracy(truths, texts):
    chars = errors = 0
    for t in truths:
        inside = [e.text for e in texts if t.box.contains(e.box.center)]
        c, e = text_errors(t.text, " ".join(inside))
        chars, errors = chars + c, errors + e
    return 1 - errors / chars


@pytest.fixture(scope="module")
def rapidocr():
    return RapidOcrReader()


@pytest.mark.slow
def test_rapidocr_reads_a_painted_screen(rapidocr, painted):
    truths = [t for t in painted.truth if t.text and t.cls != "EditText"]
    texts = rapidocr.read(painted.image)
    assert accuracy(truths, texts) >= 0.98
    for t in truths:  # and its boxes are where the words are
        if t.cls == "Text":
            assert any(e.box.iou(t.box) >= 0.5 for e in texts), t.text


@pytest.mark.slow
def test_rapidocr_reads_light_text_on_dark(rapidocr):
    from painter import contacts_screen

    painted = contacts_screen(theme="dark", seed=3)
    truths = [t for t in painted.truth if t.text and t.cls == "Text"]
    assert accuracy(truths, rapidocr.read(painted.image)) >= 0.98


@pytest.mark.slow
def test_a_crop_read_before_is_not_read_again(rapidocr, painted):
    first = rapidocr.read(painted.image)
    entries = len(rapidocr.read_crops.entries)
    again = rapidocr.read(painted.image)
    assert len(rapidocr.read_crops.entries) == entries
    assert [(e.text, e.box) for e in again] == [(e.text, e.box) for e in first]


@pytest.mark.slow
def test_the_engine_loads_once_per_process():
    registry = get_registry()
    a = registry.create("ocr", {"name": "rapidocr"})
    b = registry.create("ocr", {"name": "rapidocr"})
    assert a.engine is b.engine
    assert registry.create("ocr", {"name": "rapidocr", "det_side": 512}).engine is not a.engine


def test_blank_and_tiny_images_read_nothing(rapidocr):
    assert rapidocr.read(np.full((300, 300, 3), 255, np.uint8)) == []
    assert rapidocr.read(np.zeros((4, 300, 3), np.uint8)) == []


def test_words_on_one_line_join_and_columns_stay_apart():
    h = 40
    words = [
        Element(0, "Text", Box(x, 100, x + w, 100 + h), t)
        for x, w, t in [(0, 100, "Show"), (115, 90, "online"), (220, 60, "only"), (700, 80, "Off")]
    ]
    lines = merge_lines(words)
    assert [line.text for line in lines] == ["Show online only", "Off"]


def test_a_line_box_is_the_font_line_not_the_ink():
    ink_caps = Box(0, 100, 300, 136)  # 'Hello': cap height ink
    ink_low = Box(0, 100, 300, 147)  # 'Happy': reaches down to the descender
    a, b = line_box(ink_caps, "Hello"), line_box(ink_low, "Happy")
    assert a.height == pytest.approx(b.height, rel=0.02)  # same font size, same line
    assert a.y0 < 100 and a.y1 > 136


def test_wrapped_lines_of_one_text_become_one_paragraph():
    lines = [
        Element(0, "Text", Box(40, 100, 700, 160), "Coral reefs show surprising recovery"),
        Element(0, "Text", Box(40, 160, 300, 220), "after record heat"),
        Element(0, "Text", Box(40, 222, 400, 270), "Field Notes · 8 min read"),
    ]
    dark, muted = (30, 30, 30), (110, 110, 110)
    out = merge_paragraphs(lines, [dark, dark, muted])
    assert [e.text for e in out] == [
        "Coral reefs show surprising recovery after record heat",
        "Field Notes · 8 min read",
    ]


def test_icon_glyphs_read_as_chinese_are_dropped_from_latin_text():
    assert clean_text("文A  Course: Spanish") == "A Course: Spanish"
    assert clean_text("Unit 1·8 words ·done") == "Unit 1 · 8 words · done"
    assert clean_text("你好") == "你好"


def test_text_accuracy_compares_what_an_ellipsis_shows():
    assert text_errors("Chipmaker shares jump 12% on strong demand", "Chipmaker shares jump…") == (21, 0)
    assert text_errors("Notifications", "NOTIFICATIONS") == (13, 0)
    assert text_errors("Send", "Bend")[1] == 1


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("tesseract") is None, reason="Debian tesseract-ocr is not installed")
def test_tesseract_reads_dark_text_on_light(painted):
    reader = get_registry().create("ocr", {"name": "tesseract"})
    truths = [t for t in painted.truth if t.cls == "Text" and t.box.y0 > 300]
    texts = reader.read(painted.image)
    assert accuracy(truths, texts) >= 0.9


def test_tesseract_missing_is_a_clear_error():
    with pytest.raises(PluginError, match="apt-get install tesseract-ocr"):
        get_registry().create("ocr", {"name": "tesseract", "binary": "/nonexistent/tesseract"})


def test_paddleocr_without_its_models_is_a_clear_error():
    import importlib.util

    if importlib.util.find_spec("paddleocr") is None:
        with pytest.raises(PluginError, match="rapidocr"):
            get_registry().create("ocr", {"name": "paddleocr"})
    else:  # installed but offline: it cannot fetch its models
        with pytest.raises(PluginError, match="downloads its models|could not start"):
            get_registry().create("ocr", {"name": "paddleocr"})
