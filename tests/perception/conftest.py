import pytest
from painter import contacts_screen

from periguru.perception.pipeline import Perception
from periguru.plugins import get_registry


def build_perception(**stages) -> Perception:
    registry = get_registry()
    names = {
        "detector": "uied",
        "ocr": "rapidocr",
        "icon_labeller": "none",
        "clusterer": "dbscan",
        "sorter": "xycut",
        **stages,
    }
    return Perception(
        *(
            registry.create(stage, {"name": names[stage]})
            for stage in ("detector", "ocr", "icon_labeller", "clusterer", "sorter")
        )
    )


@pytest.fixture(scope="session")
def perception() -> Perception:
    return build_perception()


@pytest.fixture(scope="session")
def painted():
    return contacts_screen(theme="light", seed=0)


@pytest.fixture(scope="session")
def painted_keyboard():
    return contacts_screen(theme="dark", seed=0, keyboard=True)


@pytest.fixture(scope="session")
def perceived(perception, painted):
    return perception.perceive(painted.image)


@pytest.fixture(scope="session")
def yolo_perception() -> Perception:
    return build_perception(detector="yolov5")


@pytest.fixture(scope="session")
def classifier_perception() -> Perception:
    return build_perception(icon_labeller="classifier")
