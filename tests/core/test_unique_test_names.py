"""pytest's default import mode refuses two test modules of the same name in one run, and the
README's one command collects tests/ and every plugin's tests together."""

from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_every_test_module_has_a_name_of_its_own():
    modules = [*ROOT.glob("tests/**/test_*.py"), *ROOT.glob("plugins/*/tests/**/test_*.py")]
    assert len(modules) > 50
    repeated = {name: n for name, n in Counter(m.name for m in modules).items() if n > 1}
    assert not repeated, f"rename these test modules so that each name is unique: {repeated}"
