import sys
from pathlib import Path

import pytest

pytest.importorskip("llama_cpp", reason="llama-cpp-python is not installed (see plugins/llamacpp/README.md)")
sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tests" / "decision"))
