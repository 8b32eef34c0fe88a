"""Through the whole perception: a real-looking keyboard becomes one Keyboard element and its letters
stay out of the document; the simulated phone's keyboard is found as before."""

from pathlib import Path

import cv2
import pytest
from drawn_keyboards import DARK, keyboard_screen
from sim_keyboard import sim_keyboard_phone, sim_keyboard_widgets

from periguru.perception.keyboard_rows import find_keyboard_rows

REAL = Path(__file__).resolve().parents[2] / "data" / "real_screens" / "images"
REAL_KEYBOARDS = {
    "anysoftkeyboard-arabic",
    "anysoftkeyboard-sms",
    "pielauncher-search",
    "shadereditor-code",
    "simplekeyboard-dark",
    "simplekeyboard-light",
}


@pytest.fixture(scope="module")
def perception():
    from periguru.perception.pipeline import Perception
    from periguru.plugins import get_registry

    registry = get_registry()
    names = {"detector": "uied", "ocr": "rapidocr", "icon_labeller": "none", "clusterer": "dbscan", "sorter": "xycut"}
    return Perception(*(registry.create(stage, {"name": name}) for stage, name in names.items()))


@pytest.mark.slow
@pytest.mark.parametrize("keys", [True, False], ids=["rounded keys", "letters only"])
def test_a_real_looking_keyboard_is_one_element_and_its_letters_stay_out(perception, keys):
    drawn = keyboard_screen(colours=DARK, keys=keys, strip=True)
    screen = perception.perceive(drawn.image)
    keyboards = [e for e in screen.walk() if e.cls == "Keyboard"]
    assert len(keyboards) == 1 and keyboards[0].children == []
    assert keyboards[0].box.y0 <= drawn.strip.y0 + 10
    texts = [e.text for e in screen.walk() if e.text]
    assert not any(len(t.strip()) == 1 for t in texts)  # no key letters
    assert "tonight" not in texts  # nor the suggestions
    assert any("Are we still on" in t for t in texts)  # the app is still read


@pytest.mark.slow
def test_the_simulated_keyboard_is_found_as_before(perception):
    from periguru.perception.keyboard import touching_keys

    _, widgets, size = sim_keyboard_widgets()
    screen = perception.perceive(sim_keyboard_phone().screenshot())
    assert screen.keyboard is not None and screen.keyboard.box == touching_keys(widgets, size)


@pytest.mark.skipif(not REAL.is_dir(), reason="the real screens' pictures are not in git (data/real_screens)")
def test_on_the_real_development_screens_exactly_the_keyboards_are_found():
    found = set()
    for path in sorted(REAL.iterdir()):
        image = cv2.cvtColor(cv2.imread(str(path)), cv2.COLOR_BGR2RGB)
        if find_keyboard_rows(image) is not None:
            found.add(path.stem)
    assert found == REAL_KEYBOARDS
