"""The embedded model through llama.cpp: whatever it thinks, the grammar makes every reply a
well-formed action over ids that exist on the screen."""

from dataclasses import replace

import pytest
from hydra import compose, initialize_config_module
from llama_cpp import LlamaGrammar
from screens import chat, prompt_for, settings, songs

from periguru.actions import LongPress, Tap, Text, parse_action
from periguru.errors import PeriguruError
from periguru.plugins import get_registry
from periguru.targets import GridTargets
from periguru_llamacpp.action_grammar import action_grammar, target_ids


@pytest.fixture(scope="module")
def llm():
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=["+llm=local", "llm.n_ctx=2048", "llm.thought_chars=60"])
    return get_registry().create("llm", cfg.llm)


@pytest.mark.parametrize(
    "task, screen",
    [("Turn on Wi-Fi", settings()), ("Play the third song", songs()), ('Send "hi" to Alice', chat(keyboard=True))],
)
@pytest.mark.slow
def test_every_reply_is_one_valid_action_over_the_screens_ids(llm, task, screen):
    reply = llm.decide(prompt_for(task, screen))
    action = parse_action(reply.text)
    assert reply.text.startswith("Thought: ") and "\nFunction: " in reply.text
    if isinstance(action, (Tap, LongPress)):
        assert screen.find(action.target) is not None and action.target != screen.keyboard
    if isinstance(action, Text):
        assert action.text == "hi"
    assert reply.usage.prompt_tokens > 50 and reply.usage.cost == 0.0 and reply.backend == "local"


def test_the_grammar_offers_typing_only_on_a_keyboard_and_only_the_quoted_text():
    task = 'Send "see you" to Alice'
    without = action_grammar(prompt_for(task, chat()))
    with_keyboard = action_grammar(prompt_for(task, chat(keyboard=True)))
    assert "text" not in without.split("call ::=")[1].splitlines()[0]
    assert 'words ::= "see you"' in with_keyboard
    keys = [e.id for e in chat(keyboard=True).walk() if e.cls == "Keyboard"]
    assert f'"{keys[0]}"' not in with_keyboard.split("id ::=")[1].splitlines()[0]
    for grammar in (without, with_keyboard, action_grammar(prompt_for(task, settings()), thought_chars=40)):
        LlamaGrammar.from_string(grammar, verbose=False)


@pytest.mark.slow
def test_a_prompt_longer_than_the_context_is_refused_clearly():
    llm = get_registry().create("llm", {"name": "local", "n_ctx": 256})
    long_task = "Turn on Wi-Fi " + "and then check it again " * 80
    with pytest.raises(PeriguruError, match="raise llm.n_ctx"):
        llm.decide(prompt_for(long_task, settings()))


def test_a_missing_model_file_is_named():
    with pytest.raises(PeriguruError, match="model_path='/nowhere/model.gguf' is not a file"):
        get_registry().create("llm", {"name": "local", "model_path": "/nowhere/model.gguf"})


def test_on_a_grid_the_ids_are_the_cells_the_targets_give():
    prompt = replace(
        prompt_for("Turn on Wi-Fi", settings()), targets=GridTargets(rows=2, columns=3, width=1080, height=2340)
    )
    assert target_ids(prompt) == [1, 2, 3, 4, 5, 6]
    assert 'id ::= "1" | "2" | "3" | "4" | "5" | "6"\n' in action_grammar(prompt)
