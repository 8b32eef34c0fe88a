import os
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
sys.path.insert(0, str(Path(__file__).parent))

from periguru.elements import Element
from periguru.geometry import Box
from periguru.screen import Screen
from periguru.stages import Prompt


def settings_screen() -> Screen:
    image = Image.new("RGB", (360, 780), "white")
    draw = ImageDraw.Draw(image)
    draw.text((20, 100), "Wi-Fi", fill="black")
    draw.rectangle((280, 95, 330, 115), outline="black")
    draw.text((20, 160), "Bluetooth", fill="black")
    screen = Screen.of_image(np.asarray(image))
    screen.elements = [
        Element(5, "Text", Box(20, 100, 80, 115), text="Wi-Fi"),
        Element(6, "Switch", Box(280, 95, 330, 115)),
        Element(7, "Text", Box(20, 160, 110, 175), text="Bluetooth"),
    ]
    screen.order = [5, 6, 7]
    return screen


@pytest.fixture
def prompt() -> Prompt:
    screen = settings_screen()
    text = (
        'Task: turn on Wi-Fi\n\nScreen:\n<p id=5 class="Text">Wi-Fi</p>\n<p id=6 class="Switch"></p>\n'
        '<p id=7 class="Text">Bluetooth</p>\n\nPrevious actions: none yet.'
    )
    return Prompt(system="You operate a phone.", text=text, task="turn on Wi-Fi", screen=screen, image=screen.image)


@pytest.fixture
def key(monkeypatch):
    monkeypatch.setenv("PERIGURU_TEST_KEY", "sk-test-123")
    return "PERIGURU_TEST_KEY"
