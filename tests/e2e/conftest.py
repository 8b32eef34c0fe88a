import pytest
from e2e_helpers import run_periguru


@pytest.fixture
def periguru(tmp_path):
    def call(*args, **kwargs):
        return run_periguru(f"hydra.run.dir={tmp_path / 'run'}", *args, cwd=tmp_path, **kwargs)

    call.run_dir = tmp_path / "run"
    return call
