"""The shipped `classifier` icon labeller on screens in themes it never trained on, alone and inside
the whole perception pipeline; clear errors for a missing or broken model; the phone's ground-truth
glyph names it learns from; and a tiny real training run whose export the plugin loads."""

import json
import subprocess
import sys
import time

import pytest

from periguru.elements import Element
from periguru.errors import PluginError
from periguru.geometry import Box
from periguru.perception.icons import WEIGHTS, IconClassifier
from periguru.sim.render.icons import spoken_name
from periguru.sim.runtime.node import walk_all
from periguru.sim.runtime.phone import Phone

shipped = pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
HELD_OUT_SCREENS = [
    ("headlines", "home", "sunset"),
    ("bazaar", "home", "slate"),
    ("chirp", "home", "rose"),
    ("campus", "home", "grape-dark"),
    ("pixgram", "home", "forest-dark"),
]


def icon_nodes(phone):
    return [n for n in walk_all(phone.hierarchy()) if n.vins == "Icon"]


def expected_label(glyph: str) -> str:
    """The glyph's spoken name, or that of the glyph it is drawn exactly like (learnt as one)."""
    alike = json.loads((WEIGHTS.parent / "metrics.json").read_text())["drawn_alike"]
    return spoken_name(alike.get(glyph, glyph))


def as_elements(nodes):
    return [Element(i + 1, "Icon", n.bounds) for i, n in enumerate(nodes)]


@pytest.fixture(scope="module")
def classifier():
    return IconClassifier()


def test_icon_nodes_carry_their_glyph_but_the_dump_does_not():
    phone = Phone("bazaar", theme="light", start="home")
    nodes = icon_nodes(phone)
    assert nodes and all(n.icon for n in nodes)
    assert {"search", "shopping_cart"} <= {n.icon for n in nodes}
    assert all("icon" not in n.to_dict() and "shopping_cart" not in repr(n) for n in nodes)


@shipped
@pytest.mark.parametrize("app,screen,theme", HELD_OUT_SCREENS)
def test_most_icons_of_a_held_out_theme_get_their_glyphs_name(classifier, app, screen, theme):
    phone = Phone(app, theme=theme, start=screen)
    nodes = icon_nodes(phone)
    labelled = classifier.label(phone.screenshot(), as_elements(nodes))
    right = sum(e.label == expected_label(n.icon) for e, n in zip(labelled, nodes))
    assert right >= 0.8 * len(nodes), [(n.icon, e.label) for e, n in zip(labelled, nodes)]


@shipped
def test_the_headlines_search_icon_is_labelled_search(classifier):
    phone = Phone("headlines", theme="sunset")
    search = [n for n in icon_nodes(phone) if n.icon == "search"]
    assert search
    assert [e.label for e in classifier.label(phone.screenshot(), as_elements(search))] == ["search"] * len(search)


@pytest.mark.slow
@shipped
def test_the_pipeline_with_the_classifier_gives_icons_their_labels(classifier_perception):
    from periguru.formatters.document import render_document

    screen = classifier_perception.perceive(Phone("bazaar", theme="slate").screenshot())
    icons = [e for e in screen.walk() if e.cls == "Icon"]
    assert sum(bool(e.label) for e in icons) >= 0.6 * len(icons)
    document = render_document(screen)
    assert 'class="Icon">search<' in document and 'class="Icon">shopping cart<' in document


@shipped
def test_boxes_at_edges_tiny_or_outside_do_not_crash_and_20_icons_take_little_time(classifier):
    image = Phone("news", theme="rose").screenshot()
    h, w = image.shape[:2]
    odd = [
        Box(0, 0, 0, 0),
        Box(0, 0, 1, 1),
        Box(w - 3, h - 3, w, h),
        Box(w - 10, 5, w + 40, 60),
        Box(-30, -30, 10, 10),
        Box(w + 5, h + 5, w + 50, h + 50),
        Box(100, 100, 400, 102),
    ]
    elements = [Element(i, "Icon", b) for i, b in enumerate(odd)]
    inner = Element(100, "Icon", Box(10, 250, 70, 310))
    elements.append(Element(99, "ListItem", Box(0, 200, w, 400), children=[inner]))
    labelled = classifier.label(image, elements)
    assert all(isinstance(e.label, str) for root in labelled for e in root.walk())
    assert classifier.label(image, []) == []
    many = [Element(i, "Icon", Box(40 * i, 300, 40 * i + 63, 363)) for i in range(20)]
    classifier.label(image, many)
    fastest = min(_timed(lambda: classifier.label(image, many)) for _ in range(3))
    assert fastest < 0.1, fastest


def _timed(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def test_a_missing_or_broken_model_file_says_what_to_do(tmp_path):
    with pytest.raises(PluginError, match="no model file at .*periguru.training.icons"):
        IconClassifier(model=str(tmp_path / "absent.onnx"))
    broken = tmp_path / "broken.onnx"
    broken.write_bytes(b"not a model")
    with pytest.raises(PluginError, match="cannot load the model"):
        IconClassifier(model=str(broken))


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """One epoch on a few drawn glyphs, two screens and two held-out screens, exported."""
    torch = pytest.importorskip("torch", reason="training needs the [train] extra")
    from periguru.training.icons import __main__ as trainer

    out = tmp_path_factory.mktemp("icons") / "weights"
    threads = torch.get_num_threads()
    try:
        code = trainer.main(
            [
                "--per-glyph",
                "2",
                "--screens",
                "2",
                "--val-limit",
                "2",
                "--epochs",
                "1",
                "--batch",
                "32",
                "--widths",
                "4",
                "8",
                "8",
                "8",
                "--threads",
                "1",
                "--seed",
                "3",
                "--reject-per-glyph",
                "1",
                "--out",
                str(out),
            ]
        )
    finally:
        torch.set_num_threads(threads)
    assert code == 0
    return out


@pytest.mark.slow
def test_a_tiny_training_run_exports_a_model_the_plugin_loads(tiny_run):
    report = json.loads((tiny_run / "metrics.json").read_text())
    classes = json.loads((tiny_run / "labels.json").read_text())
    labels = [c["glyph"] for c in classes]
    assert all(c["spoken"] == (spoken_name(c["glyph"]) if c["glyph"] else "") for c in classes)
    assert report["seed"] == 3 and report["classes"] == labels and labels[-1] == ""
    assert {"search", "shopping_cart", "arrow_back", "favorite_border"} <= set(labels)
    assert report["drawn_alike"].get("photo_camera") == "camera_alt"
    assert not set(report["drawn_alike"]) & set(labels)
    assert report["samples"]["drawn"] == 2 * (len(labels) - 1) and report["samples"]["screen_crops"] > 0
    assert report["samples"]["drawn_other_families"] > 2000 and report["samples"]["drawn_not_an_icon"] > 1500
    assert 0 < report["confidence"] < 1 and report["tuning_family"] == "phosphor"
    assert "## Saying nothing when unsure" in (tiny_run / "TRAINING.md").read_text()
    assert len(report["history"]) == 1 and report["history"][0]["loss"] > 0
    assert "--per-glyph 2" in report["command"] and report["command"] in (tiny_run / "TRAINING.md").read_text()
    classifier = IconClassifier(model=str(tiny_run / "icon-classifier.onnx"), confidence=0.0)
    phone = Phone("headlines", theme="ocean")
    labelled = classifier.label(phone.screenshot(), as_elements(icon_nodes(phone)))
    assert all(e.label in {spoken_name(n) for n in labels} for e in labelled)


@pytest.mark.slow
def test_a_model_and_class_list_that_disagree_are_refused(tiny_run, tmp_path):
    model = tmp_path / "icon-classifier.onnx"
    model.write_bytes((tiny_run / "icon-classifier.onnx").read_bytes())
    with pytest.raises(PluginError, match="cannot read the class names"):
        IconClassifier(model=str(model))
    (tmp_path / "labels.json").write_text(json.dumps(["search", "menu"]))
    with pytest.raises(PluginError, match="without their spoken names; add them with `python -m periguru.training"):
        IconClassifier(model=str(model))
    (tmp_path / "labels.json").write_text(
        json.dumps([{"glyph": "search", "spoken": "search"}, {"glyph": "", "spoken": ""}])
    )
    with pytest.raises(PluginError, match="names 2"):
        IconClassifier(model=str(model))
    with pytest.raises(PluginError, match="confidence"):
        IconClassifier(model=str(tiny_run / "icon-classifier.onnx"), confidence=1.5)


@pytest.mark.slow
def test_an_older_label_file_gets_its_spoken_names_from_the_conversion_step(tiny_run, tmp_path):
    from periguru.training.icons import labels

    model = tmp_path / "icon-classifier.onnx"
    model.write_bytes((tiny_run / "icon-classifier.onnx").read_bytes())
    shipped_form = json.loads((tiny_run / "labels.json").read_text())
    (tmp_path / "labels.json").write_text(json.dumps([c["glyph"] for c in shipped_form]))
    assert labels.main([str(tmp_path / "labels.json")]) == 0
    assert json.loads((tmp_path / "labels.json").read_text()) == shipped_form
    assert [c.spoken for c in IconClassifier(model=str(model)).classes] == [c["spoken"] for c in shipped_form]


@pytest.mark.slow
@shipped
def test_the_runtime_labeller_and_pipeline_import_nothing_of_the_simulator():
    """The shipped labels carry the spoken names: perception at run time needs no periguru.sim."""
    code = (
        "import sys\n"
        "from periguru.perception.dbscan_lists import DbscanClusterer\n"
        "from periguru.perception.icons import IconClassifier\n"
        "from periguru.perception.pipeline import Perception\n"
        "from periguru.perception.rapidocr_reader import RapidOcrReader\n"
        "from periguru.perception.sorters import XyCutSorter\n"
        "from periguru.perception.uied import UiedDetector\n"
        "Perception(UiedDetector(), RapidOcrReader(), IconClassifier(), DbscanClusterer(), XyCutSorter())\n"
        "print(sorted(m for m in sys.modules if m.startswith('periguru.sim')))\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]"
