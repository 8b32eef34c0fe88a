"""A third-party package, installed for real, adds a formatter with its own YAML group file."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from e2e_helpers import read_steps, run_periguru

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "periguru-json-formatter"


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    target = tmp_path_factory.mktemp("site")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target), str(EXAMPLE)],
        check=True,
        capture_output=True,
    )
    return {"PYTHONPATH": str(target)}


@pytest.mark.slow
def test_the_plugin_is_listed_with_its_package(installed, tmp_path):
    result = run_periguru("plugins", "--json", cwd=tmp_path, env=installed)
    listing = json.loads(result.stdout)
    assert {"name": "json", "package": "periguru-json-formatter"} in listing["formatter"]


@pytest.mark.slow
def test_the_plugin_is_selected_by_its_group_file(installed, tmp_path):
    result = run_periguru(
        f"hydra.run.dir={tmp_path / 'run'}",
        "+formatter=json",
        "formatter.with_boxes=true",
        "llm.name=scripted",
        cwd=tmp_path,
        env=installed,
    )
    # The scripted backend calls Finish() at once, so the task fails (exit 1): the prompt is what counts.
    assert result.returncode == 1, result.stderr[-3000:]
    prompt = read_steps(tmp_path / "run")[0]["prompt"]
    document = prompt.split("Screen:\n", 1)[1].split("\n\n", 1)[0]
    assert isinstance(json.loads(document), list) and '"box"' in document


@pytest.mark.slow
def test_the_load_variable_can_keep_it_out(installed, tmp_path):
    env = dict(installed, PERIGURU_LOAD_PLUGINS="")
    listing = json.loads(run_periguru("plugins", "--json", cwd=tmp_path, env=env).stdout)
    assert all(entry["name"] != "json" for entry in listing["formatter"])
