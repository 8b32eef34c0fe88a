"""onnxruntime must not talk to the network: telemetry off before the first session is made."""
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
