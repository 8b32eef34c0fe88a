"""What a backend gets with privacy.redact=true; no network with the default stages; no API key in
any file or log a run writes (a FAKE key)."""

import json
import logging
import socket

import numpy as np
import pytest
from hydra import compose, initialize_config_module

from periguru.elements import Element
from periguru.geometry import Box
from periguru.privacy.redacting_llm import RedactingLlm, with_redaction
from periguru.runner import run_task
from periguru.screen import Screen
from periguru.stages import Prompt, Reply, StatefulLlm

FAKE_KEY = "sk-fake-PERIGURU-TEST-0123456789abcdef"  # not a real key: the tests look for it everywhere


def config(*overrides):
    with initialize_config_module(config_module="periguru.conf", version_base="1.3"):
        return compose(config_name="periguru", overrides=list(overrides))


class Recording:
    def __init__(self):
        self.prompts, self.started = [], []

    def start(self, task):
        self.started.append(task)

    def decide(self, prompt):
        self.prompts.append(prompt)
        return Reply("Function: Finish()")


def test_the_backend_gets_masked_text_and_a_blurred_picture():
    image = np.random.default_rng(1).integers(0, 255, (2340, 1080, 3), dtype=np.uint8)
    card = Element(1, "Text", Box(40, 300, 1040, 380), text="Visa 4111 1111 1111 1111")
    name = Element(2, "Text", Box(40, 500, 1040, 580), text="Anna Smith")
    screen = Screen(image=image, width=1080, height=2340, elements=[card, name], order=[1, 2])
    small = image[::2, ::2].copy()  # the picture a formatter sends may be smaller than the screen
    prompt = Prompt(
        system="", text="[1] Visa 4111 1111 1111 1111\n[2] Anna Smith", task="pay", screen=screen, image=small
    )
    inner = Recording()
    llm = RedactingLlm(inner)
    assert isinstance(llm, StatefulLlm)  # start() is the backend's own
    llm.start("pay")
    llm.decide(prompt)
    sent = inner.prompts[0]
    assert sent.text == "[1] Visa [card number]\n[2] Anna Smith" and inner.started == ["pay"]
    assert [e.text for e in sent.screen.walk()] == ["Visa [card number]", "Anna Smith"]
    diff = np.abs(sent.image.astype(int) - small).mean(axis=2)
    assert diff[150:190, 20:520].mean() > 30 and diff[250:290, 20:520].max() == 0  # the card line only
    assert prompt.text.startswith("[1] Visa 4111")  # the agent's own prompt is untouched


def test_redaction_is_off_unless_asked():
    inner = Recording()
    assert with_redaction(inner, config()) is inner
    assert isinstance(with_redaction(inner, config("privacy.redact=true")), RedactingLlm)


@pytest.fixture
def no_network(monkeypatch):
    tried = []

    def refuse(self, address, *args):
        tried.append(address)
        raise OSError(f"a test refused a network connection to {address!r}")

    def no_lookup(host, *args, **kwargs):
        tried.append(host)
        raise OSError(f"a test refused a name lookup of {host!r}")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket.socket, "connect_ex", refuse)
    monkeypatch.setattr(socket, "getaddrinfo", no_lookup)
    return tried


@pytest.mark.slow
def test_a_default_episode_opens_no_network_connection(no_network, tmp_path):
    episode = run_task(config(), tmp_path, quiet=True)
    assert no_network == []
    assert episode.result == "finished" and episode.success, episode.reason


@pytest.mark.slow
def test_no_api_key_reaches_a_log_an_episode_file_or_a_report(monkeypatch, tmp_path):
    from periguru.bench.html_report import write_episode_report
    from periguru.bench.results import TaskResult, append_result

    monkeypatch.setenv("OPENAI_API_KEY", FAKE_KEY)
    log_file = tmp_path / "run.log"
    handler = logging.FileHandler(log_file)
    logging.getLogger().addHandler(handler)
    logging.getLogger().setLevel(logging.INFO)
    try:
        cfg = config(
            "llm.name=scripted",
            f"+llm.replies=['Function: Text(\"{FAKE_KEY}\")']",
            f"+notes.api_key={FAKE_KEY}",
            f"+notes.header='Authorization: Bearer {FAKE_KEY}'",
            "agent.max_steps=2",
        )
        run = tmp_path / "run"
        episode = run_task(cfg, run, quiet=True)
        logging.getLogger("litellm").warning("401 Incorrect API key provided: %s", FAKE_KEY)
        logging.getLogger("httpx").info("POST https://api.example.com headers={'Authorization': 'Bearer %s'}", FAKE_KEY)
        write_episode_report(run)
        fields = TaskResult.__dataclass_fields__
        append_result(
            tmp_path,
            TaskResult(
                **{k: ("" if f.type in ("str",) else None) for k, f in fields.items()}
                | {"task_id": "t", "reason": f"AuthenticationError: key {FAKE_KEY} rejected"}
            ),
        )
    finally:
        logging.getLogger().removeHandler(handler)
        handler.close()
    assert FAKE_KEY in episode.steps[0].reply  # the key did go through the run ...
    written = [
        p for p in tmp_path.rglob("*") if p.is_file() and p.suffix in (".json", ".jsonl", ".html", ".log", ".txt")
    ]
    assert {p.name for p in written} >= {"episode.json", "steps.jsonl", "run.log", "results.jsonl"}
    assert any(p.suffix == ".html" for p in written)
    for path in written:  # ... and none of it was written down
        assert FAKE_KEY not in path.read_text(errors="replace"), path
    assert "Incorrect API key provided: ***" in log_file.read_text()
    assert json.loads((run / "episode.json").read_text())["config"]["notes"]["api_key"] == "***"


@pytest.mark.slow
def test_no_api_key_in_any_file_of_a_run_of_the_command(tmp_path):
    import os
    import shutil
    import subprocess

    env = {**os.environ, "OPENAI_API_KEY": FAKE_KEY}
    done = subprocess.run(
        [
            shutil.which("periguru"),
            f"hydra.run.dir={tmp_path}",
            "llm.name=scripted",
            f"+notes.api_key={FAKE_KEY}",
            "agent.max_steps=1",
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode in (0, 1), done.stderr
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert any(p.parent.name == ".hydra" for p in files)
    for path in files:
        assert FAKE_KEY not in path.read_text(errors="replace"), path
    assert FAKE_KEY not in done.stdout + done.stderr
