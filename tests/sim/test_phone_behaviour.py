"""What the phone does with touches: navigation, back order, pop-ups, drawers, toasts, state."""

from sim_helpers import find, tap_node

from periguru.sim.runtime.phone import Phone


def test_back_closes_the_modal_then_the_drawer_order_then_the_screen():
    phone = Phone("news")
    tap_node(phone, desc="Open navigation drawer")
    assert phone.state["drawer"]
    phone.back()
    assert not phone.state["drawer"] and phone.screen_name == "home"
    tap_node(phone, list="articles", index=0)
    tap_node(phone, desc="Share")
    assert phone.state["modal"] == "share_current"
    phone.back()
    assert phone.state["modal"] is None and phone.screen_name == "article"
    phone.back()
    assert phone.screen_name == "home"
    phone.back()
    assert phone.screen_name == "home" and phone.state["stack"] == ["home"]


def test_a_tap_outside_a_pop_up_dismisses_it_and_does_not_reach_the_screen():
    phone = Phone("news")
    item = find(phone, list="articles", index=0).bounds
    phone.long_press(item.center.x, item.center.y)
    assert phone.state["modal"] == "article_menu"
    phone.tap(540, 2150)
    assert phone.state["modal"] is None and phone.screen_name == "home"


def test_a_modal_option_runs_and_closes_the_modal():
    phone = Phone("news")
    item = find(phone, list="articles", index=2).bounds
    phone.long_press(item.center.x, item.center.y)
    tap_node(phone, text="Save for later")
    assert phone.state["bookmarks"] == ["a3"] and phone.state["modal"] is None


def test_the_navigation_bar_buttons():
    phone = Phone("shop")
    tap_node(phone, desc="Cart")
    assert phone.screen_name == "cart"
    tap_node(phone, desc="Home")
    assert phone.screen_name == "home"
    tap_node(phone, desc="Cart")
    tap_node(phone, desc="Back")
    assert phone.screen_name == "home"


def test_bottom_navigation_switches_screens_and_marks_the_selection():
    phone = Phone("shop")
    tap_node(phone, text="Orders")
    assert phone.screen_name == "orders" and phone.state["stack"] == ["orders"]
    assert find(phone, desc="Orders").selected


def test_a_toast_shows_until_the_next_touch():
    phone = Phone("shop")
    tap_node(phone, list="products", index=0)
    tap_node(phone, id="add_to_cart")
    assert phone.state["toast"] == "Added 1 × Bananas"
    assert find(phone, text="Added 1 × Bananas")
    phone.tap(540, 1000)
    assert phone.state["toast"] is None


def test_switches_and_checkboxes_toggle_their_variables():
    phone = Phone("news", start="settings")
    assert phone.state["notifications"] and phone.state["breaking_alerts"]
    tap_node(phone, id="notifications")
    tap_node(phone, id="breaking_alerts")
    assert not phone.state["notifications"] and not phone.state["breaking_alerts"]
    assert find(phone, id="notifications").checked is False


def test_disabled_buttons_do_nothing():
    phone = Phone("shop", start="cart", state={"cart": [{"id": "milk", "qty": 1}]})
    assert not find(phone, id="checkout").enabled
    tap_node(phone, id="checkout")
    assert phone.screen_name == "cart"


def test_state_is_a_copy_and_starts_from_overrides():
    phone = Phone("shop", state={"favourites": ["honey"]})
    state = phone.state
    state["favourites"].append("milk")
    assert phone.state["favourites"] == ["honey"]
    assert phone.state["screen"] == "home" and phone.state["keyboard"] is False
