"""onnxruntime for every model here: telemetry off before the first session is made (it must not
talk to the network), threads that do not busy-wait, one session per model file."""

from __future__ import annotations

import os
from functools import lru_cache


@lru_cache(maxsize=1)
def quiet_onnxruntime():
    os.environ.setdefault("ORT_DISABLE_TELEMETRY", "1")
    import onnxruntime

    onnxruntime.disable_telemetry_events()
    onnxruntime.set_default_logger_severity(3)
    return onnxruntime


def polite_options(threads: int = 0):
    """Session options without busy-waiting threads: on a machine shared with a renderer, an arm
    controller or other users, spinning burns a core for nothing (measured: a third more CPU)."""
    ort = quiet_onnxruntime()
    options = ort.SessionOptions()
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    options.log_severity_level = 3
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")
    if threads > 0:
        options.intra_op_num_threads = threads
    return options


@lru_cache(maxsize=8)
def model_session(path: str, plugin: str, threads: int = 0):
    """One onnxruntime session per model file and process; `plugin` ("detector 'yolov5'") names who
    asked, in the error a truncated or foreign file gives."""
    from ..errors import PluginError

    try:
        return quiet_onnxruntime().InferenceSession(path, polite_options(threads), providers=["CPUExecutionProvider"])
    except Exception as exc:
        raise PluginError(f"{plugin}: cannot load the model {path}: {exc}") from None
