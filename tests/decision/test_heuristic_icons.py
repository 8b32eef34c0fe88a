"""The heuristic on icon-only buttons, typing then submitting, and headings: synthetic screens for
the rules, and whole episodes through real perception of the simulated phone."""

import pytest
from hydra import compose, initialize_config_module
from screens import Ids, element, prompt_for, screen_of

from periguru.actions import Back, Tap, Text, parse_action
from periguru.episode import Outcome, Step
from periguru.llms.heuristic import HeuristicLlm
from periguru.llms.icon_roles import roles_of
from periguru.runner import run_task


def toolbar_screen():
    ids = Ids()
    bar = element(
        ids,
        "UpperTaskBar",
        60,
        h=160,
        children=[
            element(ids, "Icon", 90, x0=30, x1=130, h=100),
            element(ids, "Text", 100, "Morning Post", x0=170, x1=600, h=80),
            element(ids, "Icon", 90, x0=820, x1=920, h=100),
            element(ids, "Icon", 90, x0=950, x1=1050, h=100),
        ],
    )
    items = [
        element(
            ids,
            "ListItem",
            400 + 300 * i,
            h=280,
            children=[
                element(ids, "Text", 420 + 300 * i, f"Story number {i + 1} about the weather", x0=60, x1=800),
                element(ids, "Icon", 560 + 300 * i, x0=940, x1=1020, h=80),
            ],
        )
        for i in range(3)
    ]
    heading = element(ids, "Text", 300, "LATEST", x1=300, h=60)
    return screen_of(bar, heading, element(ids, "List", 400, h=900, children=items))


def icons(screen):
    return [e for e in screen.walk() if e.cls == "Icon"]


def test_roles_come_from_meaning_and_skip_where_things_go():
    assert roles_of("Open my shopping cart") == {"cart": "toolbar"}
    assert roles_of("Open the side menu") == {"side": "side", "menu": "side"}
    assert roles_of("Add bananas to the cart", {"cart"}) == {}
    assert roles_of("Show the sports news") == {}


def test_a_cart_with_no_label_is_tried_at_the_right_of_the_top_bar_then_the_next_one():
    screen = toolbar_screen()
    left, right_inner, right_outer = icons(screen)[:3]
    llm = HeuristicLlm()
    first = llm.decide(prompt_for("Open my shopping cart", screen))
    assert parse_action(first.text) == Tap(right_outer.id)
    # the guess opened a screen that does not say cart: go back, then try the other icon
    history = [Step(0, "", first.text, Tap(right_outer.id), Outcome(True, "", changed=True))]
    second = llm.decide(prompt_for("Open my shopping cart", screen, history, screens=[screen]))
    assert parse_action(second.text) == Back()
    history.append(Step(1, "", second.text, Back(), Outcome(True, "", changed=True)))
    third = llm.decide(prompt_for("Open my shopping cart", screen, history, screens=[screen, screen]))
    assert parse_action(third.text) == Tap(right_inner.id)


def test_a_guess_that_changed_nothing_is_not_kept_and_the_next_icon_is_tried():
    screen = toolbar_screen()
    _, right_inner, right_outer = icons(screen)[:3]
    llm = HeuristicLlm()
    first = llm.decide(prompt_for("Open my shopping cart", screen))
    assert parse_action(first.text) == Tap(right_outer.id)
    stayed = Outcome(True, "the screen stayed the same", changed=False, reason="nothing_changed")
    history = [Step(0, "", first.text, Tap(right_outer.id), stayed)]
    second = llm.decide(prompt_for("Open my shopping cart", screen, history, screens=[screen]))
    assert parse_action(second.text) == Tap(right_inner.id), "it reads Outcome.changed, not the feedback's words"


def test_a_new_episode_forgets_the_guesses_of_the_last():
    screen = toolbar_screen()
    right_outer = icons(screen)[2]
    llm = HeuristicLlm()
    first = llm.decide(prompt_for("Open my shopping cart", screen))
    history = [Step(0, "", first.text, Tap(right_outer.id), Outcome(True, "", changed=True))]
    assert (
        parse_action(llm.decide(prompt_for("Open my shopping cart", screen, history, screens=[screen])).text) == Back()
    )
    llm.start("Open my shopping cart")
    assert (
        parse_action(llm.decide(prompt_for("Open my shopping cart", screen, history, screens=[screen])).text) != Back()
    ), "without its own guess on record, the earlier tap is not a guess to undo"


def test_the_side_menu_is_the_top_left_icon():
    screen = toolbar_screen()
    reply = HeuristicLlm().decide(prompt_for("Open the side menu", screen))
    assert parse_action(reply.text) == Tap(icons(screen)[0].id)


def test_an_ordinal_with_a_per_item_action_taps_the_icon_inside_that_item():
    screen = toolbar_screen()
    third = [e for e in screen.walk() if e.cls == "ListItem"][2]
    icon = next(e for e in third.walk() if e.cls == "Icon")
    reply = HeuristicLlm().decide(prompt_for("Bookmark the third story", screen))
    assert parse_action(reply.text) == Tap(icon.id)


def test_the_top_story_is_the_first_item_not_a_tab_or_heading():
    screen = toolbar_screen()
    first = [e for e in screen.walk() if e.cls == "ListItem"][0]
    reply = HeuristicLlm().decide(prompt_for("Open the top story in the list of latest news", screen))
    assert parse_action(reply.text) == Tap(first.id)


def test_after_typing_with_no_send_button_it_presses_enter():
    ids = Ids()
    field = element(ids, "EditText", 200, "Search stories", h=120)
    keyboard = element(ids, "Keyboard", 1500, h=700)
    screen = screen_of(field, keyboard)
    task = 'Search for "Mars"'
    typed = Step(0, "", 'Action: type "Mars"\nFunction: Text("Mars")', Text("Mars"), Outcome(True, ""))
    reply = HeuristicLlm().decide(prompt_for(task, screen, [typed]))
    assert parse_action(reply.text) == Text("\n")


def run(task_id, tmp_path):
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose("periguru", overrides=[f"task.id={task_id}", "llm_cache.enabled=false"])
    return run_task(cfg, tmp_path, quiet=True)


@pytest.mark.slow
@pytest.mark.parametrize(
    "task_id, most_steps", [("news.open_top_story", 2), ("shop.open_cart", 4), ("messages.tell_daniel", 6)]
)
@pytest.mark.slow
def test_real_screens_from_the_simulated_phone(task_id, most_steps, tmp_path):
    episode = run(task_id, tmp_path)
    assert episode.success, episode.reason
    assert len(episode.steps) <= most_steps
