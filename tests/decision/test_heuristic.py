"""The heuristic backend on perceived screens: word and icon matches, ordinals, typing, examples,
scrolling and finishing, each decided from the prompt alone."""

from screens import Ids, chat, contacts, done, element, find, home, prompt_for, screen_of, settings, songs

from periguru.actions import Back, Finish, LongPress, Scroll, Tap, Text, parse_action
from periguru.episode import Outcome, Step
from periguru.geometry import Point
from periguru.llms.heuristic import HeuristicLlm
from periguru.stages import Example


def drive(task, screens, example=None, llm=None):
    """Ask for one action per screen, feeding the backend its own replies as history."""
    llm = llm or HeuristicLlm()
    history, actions = [], []
    for index, screen in enumerate(screens):
        reply = llm.decide(prompt_for(task, screen, history, example))
        action = parse_action(reply.text)
        actions.append(action)
        history.append(Step(index, "", reply.text, action, Outcome(True, "done")))
    return actions


def test_taps_the_element_whose_text_the_task_names():
    screen = settings()
    reply = HeuristicLlm().decide(prompt_for("Turn on Wi-Fi", screen))
    assert parse_action(reply.text) == Tap(find(screen, "Wi-Fi"))
    assert reply.text.splitlines()[-1] == f"Function: Tap({find(screen, 'Wi-Fi')})"
    assert reply.backend == "heuristic"


def test_matches_icon_labels_through_synonyms():
    screen = home()
    assert drive("Take a photo", [screen])[0] == Tap(find(screen, "camera"))
    assert drive("Open my messages", [screen])[0] == Tap(find(screen, "chat"))


def test_picks_the_nth_list_item_for_an_ordinal():
    screen = songs()
    third = [e for e in screen.walk() if e.cls == "ListItem"][2]
    assert drive("Play the third song", [screen])[0] == Tap(third.id)
    last = [e for e in screen.walk() if e.cls == "ListItem"][-1]
    assert drive("Open the last song", [screen])[0] == Tap(last.id)


def test_types_into_a_field_only_once_the_keyboard_is_open_then_sends():
    task = 'Send "see you at 8" to Alice'
    first, second, third = chat(), chat(keyboard=True), chat(keyboard=True, typed="see you at 8")
    actions = drive(task, [contacts(), first, second, third, third])
    assert actions[0] == Tap(find(contacts(), "Alice"))
    assert actions[1] == Tap(find(first, "Message"))
    assert actions[2] == Text("see you at 8")
    assert actions[3] == Tap(find(third, "send"))
    assert actions[4] == Finish()


def test_scrolls_when_nothing_matches_and_gives_up_after_max_scrolls():
    screen = settings()
    actions = drive("Change the ringtone", [screen] * 4, llm=HeuristicLlm(max_scrolls=3))
    assert actions == [Scroll("down")] * 3 + [Finish()]


def test_finishes_when_the_history_shows_every_named_thing_done():
    screen = settings()
    assert drive("Open Bluetooth", [screen, screen]) == [Tap(find(screen, "Bluetooth")), Finish()]


def test_follows_the_general_steps_of_a_similar_solved_task():
    example = Example("Turn on Bluetooth", "settings", ['Tap "Settings"', 'Tap "Bluetooth"', "Finish"])
    start, page = home(), settings()
    assert drive("Turn on Wi-Fi", [start, page], example) == [Tap(find(start, "settings")), Tap(find(page, "Wi-Fi"))]
    assert drive("Turn on Wi-Fi", [start]) == [Scroll("down")]


def test_does_not_retap_an_element_that_just_failed():
    screen = settings()
    wifi = find(screen, "Wi-Fi")
    failed = done(
        0, Tap(wifi), reply=f'Action: tap "Wi-Fi"\nFunction: Tap({wifi})', ok=False, feedback="the tap missed"
    )
    reply = HeuristicLlm().decide(prompt_for("Turn on Wi-Fi", screen, [failed]))
    assert parse_action(reply.text) not in (Tap(wifi), Finish())


def test_long_press_and_back():
    screen = songs()
    song = find(screen, "Song B")
    assert drive("Long press Song B", [screen])[0] == LongPress(song)
    assert drive("Open Song B and go back", [screen, settings()]) == [Tap(song), Back()]


def test_answers_with_points_for_the_grid_prompt():
    screen = settings()
    wifi = screen.find(find(screen, "Wi-Fi"))
    reply = HeuristicLlm().decide(prompt_for("Turn on Wi-Fi", screen, grid=True))
    centre = wifi.box.center
    assert parse_action(reply.text) == Tap(Point(round(centre.x), round(centre.y)))


def test_ignores_the_keys_of_the_keyboard():
    screen = chat(keyboard=True)
    reply = HeuristicLlm().decide(prompt_for("Tap q", screen))
    assert parse_action(reply.text) == Scroll("down")


def test_a_destination_named_after_to_your_waits_for_the_thing_itself():
    ids_screen = songs()
    favourites = [e for e in ids_screen.walk() if e.content == "Play all"][0]
    favourites.text = "Favourites"
    second = [e for e in ids_screen.walk() if e.cls == "ListItem"][1]
    assert drive("Add the second song to my favourites", [ids_screen])[0] == Tap(second.id)


def test_options_come_from_one_long_press_and_then_it_finishes():
    screen = songs()
    actions = drive("Show the options for Song C", [screen, screen])
    assert actions == [LongPress(find(screen, "Song C")), Finish()]


def test_synonyms_stretch_icon_meanings_not_texts():
    screen = settings()
    screen.find(find(screen, "Display")).text = "Add account"
    assert drive("Open the news", [screen])[0] == Scroll("down")


def test_then_clauses_are_done_in_order_with_one_back_between():
    screen = settings()
    actions = drive("Open Battery, then go back and open Display", [screen, settings(), screen, screen])
    assert actions == [Tap(find(screen, "Battery")), Back(), Tap(find(screen, "Display")), Finish()]


def test_typed_text_is_sent_with_the_button_that_says_so():
    ids = Ids()
    composer = screen_of(
        element(ids, "EditText", 1300, "On my way!", x1=800),
        element(ids, "TextButton", 1300, "Send", x0=850),
        element(ids, "Keyboard", 1450, h=800),
    )
    typed = done(1, Text("On my way!"), reply='Action: type "On my way!"\nFunction: Text("On my way!")')
    opened = done(0, Tap(1), reply='Action: tap "Daniel"\nFunction: Tap(1)')
    reply = HeuristicLlm().decide(prompt_for('Tell Daniel "On my way!"', composer, [opened, typed]))
    assert parse_action(reply.text) == Tap(find(composer, "Send"))


def test_an_ordinal_goes_to_the_list_its_heading_names():
    ids = Ids()
    chips = element(
        ids,
        "List",
        200,
        h=100,
        children=[
            element(
                ids,
                "ListItem",
                200,
                x0=40 + 200 * i,
                x1=220 + 200 * i,
                h=100,
                children=[element(ids, "Text", 210, name, x0=50 + 200 * i, x1=210 + 200 * i, h=60)],
            )
            for i, name in enumerate(["All", "Fashion", "Home"])
        ],
    )
    heading = element(ids, "Text", 400, "Deals of the day")
    deals = element(
        ids,
        "List",
        500,
        h=300,
        children=[
            element(
                ids,
                "ListItem",
                500,
                x0=40 + 330 * i,
                x1=340 + 330 * i,
                h=300,
                children=[element(ids, "Text", 700, f"Deal {i + 1}", x0=50 + 330 * i, x1=330 + 330 * i, h=60)],
            )
            for i in range(3)
        ],
    )
    screen = screen_of(chips, heading, deals)
    second = list(deals.children)[1]
    assert drive("Open the second deal", [screen])[0] == Tap(second.id)


def test_an_unquoted_search_is_typed_into_the_search_field_first():
    ids = Ids()
    shop = screen_of(
        element(ids, "EditText", 150, "Search groceries"),
        element(ids, "Text", 400, "Whole milk"),
        element(ids, "TextButton", 500, "Add to cart"),
    )
    ids = Ids()
    typing = screen_of(element(ids, "EditText", 150, "Search groceries"), element(ids, "Keyboard", 1450, h=800))
    task = "Search for oat milk and add it to the cart"
    assert drive(task, [shop, typing]) == [Tap(find(shop, "Search groceries")), Text("oat milk")]


def test_an_example_step_about_the_examples_own_subject_is_not_copied():
    screen = settings()
    screen.find(find(screen, "Wi-Fi")).text = "Network"
    example = Example("Turn on Bluetooth", "settings", ['Tap "Bluetooth"', "Finish"])
    assert drive("Turn on Wi-Fi", [screen], example)[0] != Tap(find(screen, "Bluetooth"))
    general = Example("Check the battery", "settings", ['Tap "Network"', "Finish"])
    assert drive("Turn on Wi-Fi", [screen], general)[0] == Tap(find(screen, "Network"))
