"""The default task with the other detector, chosen from the command line."""

import pytest

from periguru.perception.yolo import WEIGHTS


@pytest.mark.slow
@pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
def test_the_default_task_runs_with_the_yolov5_detector(periguru):
    result = periguru("+detector=yolov5")
    assert result.returncode == 0, result.stderr[-3000:]
    assert "SUCCESS" in result.stdout
