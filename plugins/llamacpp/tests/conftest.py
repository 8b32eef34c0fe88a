import sys
from pathlib import Path

import pytest

pytest.importorskip("llama_cpp", reason="llama-cpp-python is not installed: bash scripts/setup.sh --local-llm")
pytest.importorskip("periguru_llamacpp", reason="plugins/llamacpp is not installed: bash scripts/setup.sh --local-llm")
sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests" / "decision"))
