"""The whole loop with real plugins: the simulated phone, real perception, real touches."""

import json
import signal
import subprocess
import sys
import time

import pytest
from e2e_helpers import read_steps


@pytest.mark.slow
def test_the_default_run_solves_its_task_and_writes_every_step(periguru):
    result = periguru()
    assert result.returncode == 0, result.stderr[-3000:]
    assert "SUCCESS" in result.stdout
    episode = json.loads((periguru.run_dir / "episode.json").read_text())
    steps = read_steps(periguru.run_dir)
    assert episode["success"] is True and len(steps) == len(episode["steps"]) >= 1
    assert all((periguru.run_dir / s["screenshot"]).exists() for s in steps)
    assert "Task:" in steps[0]["prompt"] and "Function:" in steps[0]["prompt"]


@pytest.mark.slow
def test_unusable_replies_become_feedback_and_the_loop_goes_on(periguru):
    replies = '["I am not sure what to do here.", "Function: Tap(9999)", "Function: Scroll(\\"down\\")"]'
    result = periguru("llm.name=scripted", f"+llm.replies={replies}")
    assert result.returncode == 1, result.stderr[-3000:]  # 1: Finish() before the task was done
    steps = read_steps(periguru.run_dir)
    assert steps[0]["action"] is None and "no function call" in steps[0]["outcome"]["feedback"]
    assert not steps[1]["outcome"]["ok"] and "no element 9999" in steps[1]["outcome"]["feedback"]
    assert steps[2]["outcome"]["ok"]
    assert steps[3]["action"] == {"call": "Finish()"}
    assert "no element 9999" in steps[2]["prompt"], "the feedback reaches the next prompt"
    assert json.loads((periguru.run_dir / "episode.json").read_text())["result"] == "finished"


@pytest.mark.slow
def test_the_same_bad_reply_three_times_ends_the_episode(periguru):
    result = periguru("llm.name=scripted", '+llm.replies=["Tap(the big one)","Tap(the big one)","Tap(the big one)"]')
    assert result.returncode == 1, result.stderr[-3000:]  # 1: the episode failed
    episode = json.loads((periguru.run_dir / "episode.json").read_text())
    assert episode["result"] == "failed" and "same unusable reply 3 times" in episode["reason"]
    assert len(episode["steps"]) == 3


@pytest.mark.slow
def test_ctrl_c_loses_no_finished_step(tmp_path):
    run_dir = tmp_path / "run"
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "periguru.cli",
            f"hydra.run.dir={run_dir}",
            "llm.name=scripted",
            "+llm.then='Scroll(\"down\")'",
            "agent.max_steps=60",
        ],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    steps_file = run_dir / "steps.jsonl"
    deadline = time.time() + 240
    while time.time() < deadline and process.poll() is None:
        if steps_file.exists() and len(steps_file.read_text().splitlines()) >= 2:
            break
        time.sleep(0.2)
    assert process.poll() is None, process.communicate()[1][-3000:]
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130 and "Traceback" not in err, err[-3000:]
    steps = read_steps(run_dir)
    assert len(steps) >= 2
    episode = json.loads((run_dir / "episode.json").read_text())
    assert episode["result"] == "interrupted"
    assert len(episode["steps"]) == len(steps)


@pytest.mark.slow
def test_a_sweep_runs_one_job_per_value(tmp_path):
    from e2e_helpers import run_periguru

    result = run_periguru(
        "-m", f"hydra.sweep.dir={tmp_path / 'sweep'}", "+formatter=document,labels", "llm.name=scripted", cwd=tmp_path
    )
    assert result.returncode == 1, result.stderr[-3000:]  # 1: both jobs Finish() before the task is done
    prompts = [read_steps(tmp_path / "sweep" / str(job))[0]["prompt"] for job in (0, 1)]
    assert "<div id=" in prompts[0] or "<p id=" in prompts[0]
    assert "Numbered elements" in prompts[1]
