"""Bad input gets a message that says what was wrong — never a traceback."""

import pytest


@pytest.mark.slow
def test_an_unknown_plugin_lists_the_installed_ones(periguru):
    result = periguru("detector.name=nope")
    assert result.returncode == 2
    assert "unknown detector 'nope'" in result.stderr and "uied (periguru)" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_plugin_of_another_package_names_that_package(periguru):
    result = periguru("llm.name=litellm", env={"PERIGURU_LOAD_PLUGINS": ""})
    assert result.returncode == 2 and "periguru-litellm" in result.stderr


@pytest.mark.slow
def test_the_vlm_icon_labeller_without_its_key_names_the_variable(periguru):
    result = periguru("icon_labeller.name=vlm", env={"OPENAI_API_KEY": ""})
    assert result.returncode == 2 and "OPENAI_API_KEY" in result.stderr and "icon_labeller.api_key_env" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_misspelt_parameter_names_the_key_and_the_plugin(periguru):
    result = periguru("+formatter=grid", "+formatter.colums=4")
    assert result.returncode == 2
    assert "'colums'" in result.stderr and "grid" in result.stderr and "columns" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_wrong_type_names_the_key(periguru):
    result = periguru("+formatter=grid", "formatter.columns=many")  # refused while Hydra composes
    assert result.returncode != 0 and "columns" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_wrong_type_of_an_inline_stage_names_the_key(periguru):
    result = periguru("formatter.name=grid", "+formatter.columns=many")  # refused when the stage is built
    assert result.returncode == 2 and "columns" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_misspelt_key_of_a_group_file_is_refused_before_the_run(periguru):
    result = periguru("+formatter=grid", "formatter.colums=4")
    assert result.returncode != 0 and "colums" in result.stderr and "Traceback" not in result.stderr
    assert not (periguru.run_dir / "steps.jsonl").exists()


@pytest.mark.slow
def test_a_misspelt_agent_setting_is_refused_before_the_run(periguru):
    result = periguru("agent.max_step=3")
    assert result.returncode != 0 and "max_step" in result.stderr and "AgentSettings" in result.stderr
    assert "Traceback" not in result.stderr
    result = periguru("+agent.max_step=3")
    assert result.returncode == 2 and "agent has no setting max_step" in result.stderr
    assert not (periguru.run_dir / "steps.jsonl").exists()


@pytest.mark.slow
def test_an_unknown_task_says_so(periguru):
    result = periguru("task.id=no.such_task")
    assert result.returncode == 2 and "no.such_task" in result.stderr and "Traceback" not in result.stderr
