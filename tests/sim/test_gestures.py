"""Touch semantics: tap, long press, drag by the distance swiped, fling, edge back, carousels."""

from sim_helpers import find, tap_node

from periguru.sim.runtime.gestures import TouchEvent, classify, swipe_events
from periguru.sim.runtime.phone import Phone


def test_classify_tells_taps_from_long_presses_and_drags():
    dp = 2.625
    assert classify([(100, 100, 0.0), (101, 100, 0.2)], dp, 1080).kind == "tap"
    assert classify([(100, 100, 0.0), (101, 101, 0.45)], dp, 1080).kind == "tap"
    assert classify([(100, 100, 0.0), (102, 100, 0.3), (101, 101, 0.55)], dp, 1080).kind == "long_press"
    drag = [(500, 1500, t / 10) for t in range(10)] + [(500, 1000, 1.0), (500, 1000, 1.2)]
    assert classify(drag, dp, 1080).kind == "drag"
    fast = [(500, 1500, 0.0), (500, 1300, 0.03), (500, 1000, 0.06)]
    assert classify(fast, dp, 1080).kind == "fling"
    edge = [(5, 1000, 0.0), (150, 1005, 0.1), (300, 1010, 0.2)]
    assert classify(edge, dp, 1080).kind == "back"


def test_a_short_press_taps_and_a_long_press_opens_the_menu():
    phone = Phone("news")
    item = find(phone, list="articles", index=1).bounds.center
    phone.touch([TouchEvent("down", item.x, item.y, 0.0), TouchEvent("up", item.x, item.y, 0.3)])
    assert phone.screen_name == "article"
    phone.back()
    phone.touch(
        [
            TouchEvent("down", item.x, item.y, 0.0),
            TouchEvent("move", item.x + 3, item.y, 0.3),
            TouchEvent("up", item.x + 3, item.y, 0.6),
        ]
    )
    assert phone.screen_name == "home" and phone.state["modal"] == "article_menu"


def body_offset(phone):
    return phone._state.scroll_of("body")


def test_a_drag_scrolls_the_list_by_exactly_the_distance_dragged():
    phone = Phone("news")
    first = find(phone, list="articles", index=1).bounds
    phone.swipe(540, 1700, 540, 1300, duration=0.5)
    assert body_offset(phone) == 400
    moved = find(phone, list="articles", index=1).bounds
    assert moved.y1 == first.y1 - 400
    phone.swipe(540, 1300, 540, 1500, duration=0.5)
    assert body_offset(phone) == 200


def test_a_fling_carries_the_list_further_than_the_drag():
    phone = Phone("news")
    phone.fling(540, 1700, 540, 1300, duration=0.08)
    assert body_offset(phone) > 800


def test_scrolling_stops_at_the_ends():
    phone = Phone("news")
    phone.swipe(540, 1200, 540, 1800)
    assert body_offset(phone) == 0
    for _ in range(30):
        phone.fling(540, 1900, 540, 500, duration=0.05)
    end = body_offset(phone)
    phone.fling(540, 1900, 540, 500, duration=0.05)
    assert body_offset(phone) == end > 0


def test_the_edge_swipe_is_back_and_a_mid_screen_sideways_drag_is_not():
    phone = Phone("news")
    tap_node(phone, list="articles", index=0)
    assert phone.screen_name == "article"
    phone.touch(swipe_events(900, 1200, 500, 1200))
    assert phone.screen_name == "article"
    phone.touch(swipe_events(3, 1200, 400, 1210))
    assert phone.screen_name == "home"


def test_a_horizontal_swipe_turns_the_carousel_and_its_dots():
    phone = Phone("news")
    banner = find(phone, id="featured").bounds
    assert find(phone, vins="PageIndicator").content_desc == "Page 1 of 3"
    phone.swipe(banner.x1 - 80, banner.center.y, banner.x0 + 80, banner.center.y)
    assert phone.state["featured_page"] == 1
    assert find(phone, vins="PageIndicator").content_desc == "Page 2 of 3"
    phone.swipe(banner.x0 + 80, banner.center.y, banner.x1 - 80, banner.center.y)
    assert phone.state["featured_page"] == 0


def test_tabs_scroll_sideways_when_they_do_not_fit():
    phone = Phone("news")
    tabs = find(phone, id="tabs").bounds
    before = find(phone, text="Business").bounds
    phone.swipe(800, tabs.center.y, 400, tabs.center.y)
    after = find(phone, text="Business").bounds
    assert after.x0 < before.x0


def test_touches_outside_the_screen_are_clamped_not_crashes():
    phone = Phone("news")
    phone.tap(-50, 99999)
    assert phone.screen_name == "home"
