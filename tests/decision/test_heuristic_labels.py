"""The heuristic on labelled icons (the `classifier` labeller names Material glyphs): a label's
synonyms stand for the task's word, the task's ordinal or the item's name says which item's icon,
a label that fits a role keeps the icon in that role's guesses, a dialog that follows is confirmed;
and whole episodes through real perception."""

import pytest
from hydra import compose, initialize_config_module
from screens import Ids, element, prompt_for, screen_of

from periguru.actions import Finish, Tap, parse_action
from periguru.episode import Outcome, Step
from periguru.llms.heuristic import HeuristicLlm
from periguru.llms.icon_roles import item_icons, new_icons
from periguru.llms.task_words import TaskWords, words
from periguru.runner import run_task


def feed(label="favorite border", top_right="search"):
    """A top bar, then posts: an unlabelled avatar, a name, a line of text and a labelled action icon."""
    ids = Ids()
    bar = element(
        ids,
        "UpperTaskBar",
        60,
        h=160,
        children=[
            element(ids, "Icon", 90, label="menu", x0=30, x1=130, h=100),
            element(ids, "Text", 100, "Morning Post", x0=170, x1=600, h=80),
            element(ids, "Icon", 90, label=top_right, x0=950, x1=1050, h=100),
        ],
    )
    posts = [
        element(
            ids,
            "ListItem",
            300 + 300 * i,
            h=280,
            children=[
                element(ids, "Icon", 320 + 300 * i, x0=50, x1=150, h=100),
                element(ids, "Text", 320 + 300 * i, f"Writer {i + 1} @writer{i + 1}", x0=180, x1=800, h=60),
                element(ids, "Text", 400 + 300 * i, f"Post number {i + 1} about the weather", x0=180, x1=800, h=60),
                element(ids, "Icon", 480 + 300 * i, label=label, x0=940, x1=1020, h=80),
            ],
        )
        for i in range(3)
    ]
    return screen_of(bar, element(ids, "List", 300, h=900, children=posts))


def action_icon(screen, index):
    item = [e for e in screen.walk() if e.cls == "ListItem"][index]
    return next(e for e in item.walk() if e.cls == "Icon" and e.label)


def tap_for(task, screen):
    return parse_action(HeuristicLlm().decide(prompt_for(task, screen)).text)


def test_a_labelled_heart_is_the_like_button_not_the_avatar_beside_it():
    screen = feed()
    assert tap_for("Like the first post in your timeline", screen) == Tap(action_icon(screen, 0).id)
    assert tap_for("Add the second post to your wishlist", screen) == Tap(action_icon(screen, 1).id)


def test_the_ordinal_says_which_items_bookmark_even_when_another_bookmark_comes_first():
    screen = feed("bookmark border", top_right="bookmark border")
    assert tap_for("Bookmark the third post", screen) == Tap(action_icon(screen, 2).id)
    assert tap_for("Save the second post", screen) == Tap(action_icon(screen, 1).id)


def test_a_label_of_another_action_of_the_role_comes_after_the_unlabelled_icons():
    screen = feed("bookmark border")
    item = [e for e in screen.walk() if e.cls == "ListItem"][0]
    assert item_icons(item, "like") == [action_icon(screen, 0)]  # the avatar is left out
    blank = element(Ids(), "Icon", 500, x0=850, x1=920)
    item.children.append(blank)
    assert item_icons(item, "like") == [blank, action_icon(screen, 0)]


def test_a_floating_button_labelled_edit_starts_something_new():
    screen = feed("share")
    fab = element(Ids(), "Icon", 1900, label="edit", x0=880, x1=1020, h=140)
    fab.id = 99
    screen.elements.append(fab)
    screen.order.append(fab.id)
    assert new_icons(screen, "new")[0] is fab
    assert tap_for("Start a new conversation", screen) == Tap(fab.id)


def test_settings_is_a_thing_to_open_not_the_light_verb_set():
    assert words("Settings") != words("set")
    assert TaskWords.of("Open the app settings").content == set(words("settings"))
    screen = feed(top_right="settings")
    settings = next(e for e in screen.walk() if e.label == "settings")
    assert tap_for("Open the app settings", screen) == Tap(settings.id)


def split_stories():
    """A one-story banner list, then stories that perception split in two items: the headline, then
    its source with the bookmark."""
    ids = Ids()
    banner = element(
        ids,
        "List",
        200,
        h=500,
        children=[
            element(
                ids,
                "ListItem",
                200,
                h=500,
                children=[element(ids, "Text", 500, "Top story of the day about the weather", x1=900)],
            )
        ],
    )
    parts = []
    for i in range(3):
        y = 800 + 300 * i
        parts.append(element(ids, "ListItem", y, h=100, children=[element(ids, "Text", y, f"Headline {i + 1}")]))
        parts.append(
            element(
                ids,
                "ListItem",
                y + 120,
                h=100,
                children=[
                    element(ids, "Text", y + 130, f"Source {i + 1} · 2 min read", x1=700),
                    element(ids, "Icon", y + 130, label="bookmark border", x0=940, x1=1020),
                ],
            )
        )
    return screen_of(banner, element(ids, "List", 800, h=900, children=parts))


def test_an_ordinal_counts_the_items_that_have_the_action_and_skips_lists_too_short():
    screen = split_stories()
    bookmarks = [e for e in screen.walk() if e.label]
    assert tap_for("Bookmark the second story", screen) == Tap(bookmarks[1].id)
    assert tap_for("Bookmark the third story", screen) == Tap(bookmarks[2].id)


def cart(dialog=False):
    ids = Ids()
    items = [
        element(
            ids,
            "ListItem",
            300 + 200 * i,
            h=180,
            children=[
                element(ids, "Text", 320 + 200 * i, name, x0=60, x1=700),
                element(ids, "Icon", 320 + 200 * i, label="delete outline", x0=940, x1=1020),
            ],
        )
        for i, name in enumerate(["Sourdough loaf", "Whole milk", "Wildflower honey"])
    ]
    roots = [element(ids, "Text", 120, "Your cart"), element(ids, "List", 300, h=600, children=items)]
    if dialog:
        roots += [
            element(ids, "Text", 1200, "Remove Whole milk?"),
            element(ids, "TextButton", 1400, "Keep", x1=500),
            element(ids, "TextButton", 1400, "Remove", x0=580),
        ]
    return screen_of(*roots)


def test_the_item_the_task_names_gets_its_labelled_action_then_the_dialog_is_confirmed():
    task, screen = "Remove the milk from my cart", cart()
    milk = next(e for e in screen.walk() if e.cls == "ListItem" and "Whole milk" in [c.text for c in e.children])
    llm = HeuristicLlm()
    first = llm.decide(prompt_for(task, screen))
    assert parse_action(first.text) == Tap(action_icon(screen, 1).id) and action_icon(screen, 1) in milk.children
    history = [Step(0, "", first.text, parse_action(first.text), Outcome(True, "done"))]
    dialog = cart(dialog=True)
    remove = next(e for e in dialog.walk() if e.text == "Remove")
    assert parse_action(llm.decide(prompt_for(task, dialog, history, screens=[screen])).text) == Tap(remove.id)


def test_a_quoted_name_says_which_items_icon_and_is_not_typed_afterwards():
    ids = Ids()
    words_ = [
        element(
            ids,
            "ListItem",
            400 + 200 * i,
            h=180,
            children=[
                element(ids, "Text", 420 + 200 * i, word, x0=60, x1=700),
                element(ids, "Icon", 420 + 200 * i, label="star border", x0=940, x1=1020),
            ],
        )
        for i, word in enumerate(["hola", "gracias", "la manzana"])
    ]
    screen = screen_of(
        element(ids, "EditText", 150, "Search in Spanish or English"), element(ids, "List", 400, h=600, children=words_)
    )
    task = 'Star the word "la manzana"'
    llm = HeuristicLlm()
    first = llm.decide(prompt_for(task, screen))
    assert parse_action(first.text) == Tap(action_icon(screen, 2).id)
    history = [Step(0, "", first.text, parse_action(first.text), Outcome(True, "done"))]
    assert parse_action(llm.decide(prompt_for(task, screen, history, screens=[screen])).text) == Finish()


def test_a_search_icon_labelled_search_opens_the_field_for_an_unquoted_search():
    screen = feed("bookmark border")
    search = next(e for e in screen.walk() if e.label == "search")
    assert tap_for("Search for news about Mars and open the first result", screen) == Tap(search.id)


def run(task_id, tmp_path, labeller):
    with initialize_config_module("periguru.conf", version_base=None):
        cfg = compose(
            "periguru", overrides=[f"task.id={task_id}", "llm_cache.enabled=false", f"icon_labeller.name={labeller}"]
        )
    return run_task(cfg, tmp_path, quiet=True)


@pytest.mark.slow
@pytest.mark.parametrize(
    "task_id, most_steps",
    [
        ("chirp.like_first", 2),
        ("headlines.save_second", 2),
        ("campus.bookmark_third_lecture", 2),
        ("news.bookmark_third", 2),
        ("bazaar.wish_second_deal", 3),
        ("messages.new_chat", 2),
        ("flashcards.open_settings", 2),
        ("shop.remove_milk", 4),
        ("news.search_mars", 7),
    ],
)
@pytest.mark.slow
def test_real_screens_with_labelled_icons(task_id, most_steps, tmp_path):
    episode = run(task_id, tmp_path, "classifier")
    assert episode.success, episode.reason
    assert len(episode.steps) <= most_steps
