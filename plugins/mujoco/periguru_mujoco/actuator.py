"""Actuator `mujoco`: the rig's arm carries out the agent's actions with its stylus.

An element's centre in the perceived screenshot becomes an arm-frame point through the calibration's
homography (none, or a stale one: the actuator refuses to start and says how to make one). Every
action is a physical motion; a touch registers only where the tip presses the glass hard enough.
The arm is left hovering after an action and parks out of the camera's view before the next frame.

What it reports: `changed` is whether the phone redrew (the screen texture the camera sees changed);
`reason` "unreachable" when the arm cannot get there (nothing moves), "missed" when the touch did
not register (too light, or off the glass), "nothing_changed", "no_keyboard", "cannot_type",
"cannot_scroll" as the direct actuator does.
"""

from __future__ import annotations

import re
from difflib import SequenceMatcher

from periguru.actions import Back, Finish, LongPress, Scroll, Tap, Text
from periguru.episode import Outcome
from periguru.errors import ActionError, PeriguruError, PluginError
from periguru.geometry import Box, Point
from periguru.rig.kinematics import UnreachableError
from periguru.screen import Screen
from periguru.sim.runtime.keyboard import plan_typing
from periguru.targets import touch_point

from .calibrate import load_calibration
from .contact_touch import TouchLog
from .keyboard_keys import perceived_keys
from .rig import rig_of

NAV_BAR_DP, DP_PER_WIDTH = 48.0, 411.43  # Android's navigation bar, and the width of a phone in dp
SCROLL_TOP_DP = 80.0  # swipes start below the status and tool bars
TEXT_MATCH = 0.92  # how alike the typed and the read text must be (OCR slack)
SYMBOLS_PAGE_KEY = "ABC"  # the label of the symbols page's key back to the letters
FIELD_MATCH = 0.5  # a read line this like the typed text is the field, mistyped: it is corrected
CURSOR_GLYPHS = "|][Il1!"  # what OCR makes of the text cursor's bar after the typed text


class MujocoActuator:
    """`scroll_fraction`: how much of the scrollable area one Scroll swipes; `back`: "button" (tap the
    navigation bar's back button) or "edge" (the edge swipe); `verify_text`: after typing, read the
    screen through the camera (rectifier `markers`, OCR `rapidocr`) and say when the text is not seen;
    `correct_text`: then delete back to the last character read right and type the rest again, and read
    the field again, up to this many times (true = 1; 0 or false: never)."""

    simulated = True  # nothing it touches is real: the guard applies guard.simulated

    def __init__(
        self,
        session=None,
        scroll_fraction: float = 0.5,
        back: str = "button",
        verify_text: bool = True,
        correct_text: int = 3,
    ):
        if back not in ("button", "edge"):
            raise PluginError(f"actuator.back is 'button' or 'edge', not {back!r}")
        if not 0.1 <= scroll_fraction <= 0.9:
            raise PluginError(f"scroll_fraction must be between 0.1 and 0.9, not {scroll_fraction}")
        self.rig = rig_of(session)
        self.calibration = load_calibration(self.rig)
        self.scroll_fraction, self.back, self.verify_text = scroll_fraction, back, verify_text
        if int(correct_text) < 0:
            raise PluginError(f"actuator.correct_text is how many corrections to try (0 or more), not {correct_text}")
        self.correct_text = int(correct_text)
        self.last_touch: TouchLog | None = None  # what the stylus did in the last action (for benchmarks)
        self._reader = None

    # ------------------------------------------------------------------ the protocol
    def perform(self, action, screen: Screen) -> Outcome:
        try:
            if isinstance(action, (Tap, LongPress)):
                return self._press(action, screen)
            if isinstance(action, Text):
                return self._type(action.text, screen)
            if isinstance(action, Scroll):
                return self._scroll(action, screen)
            if isinstance(action, Back):
                return self._back(screen)
        except ActionError as problem:
            return Outcome(False, str(problem), changed=False, reason=problem.reason)
        if isinstance(action, Finish):
            return Outcome(True)
        return Outcome(False, f"the mujoco actuator cannot perform {action!r}", changed=False, reason="error")

    # ------------------------------------------------------------------ where to touch
    def _size(self, screen: Screen) -> tuple[float, float]:
        return float(screen.width or self.rig.phone.width), float(screen.height or self.rig.phone.height)

    def _arm_point(self, point: Point, screen: Screen) -> tuple[float, float]:
        width, height = self._size(screen)
        return self.calibration.to_arm(point.x, point.y, width, height)

    def _dp(self, screen: Screen) -> float:
        return self._size(screen)[0] / DP_PER_WIDTH

    # ------------------------------------------------------------------ motions
    def _touch(self, motion, what: str, point: Point, end: Point | None = None) -> Outcome | TouchLog:
        """Run one stylus motion; an Outcome when it failed, else its TouchLog."""
        before = self.rig.phone.version
        try:
            log = motion()
        except UnreachableError as exc:
            return Outcome(
                False,
                f"the arm cannot reach the {what} at ({point.x:.0f}, {point.y:.0f}): {exc}",
                _rounded(point),
                _rounded(end),
                changed=False,
                reason="unreachable",
            )
        self.last_touch = log
        if not log.registered:
            why = (
                f"the stylus pressed too lightly ({log.max_force:.2f} N) to register"
                if log.contact
                else "the stylus did not touch the screen's glass"
            )
            return Outcome(
                False,
                f"the {what} at ({point.x:.0f}, {point.y:.0f}) did not register: {why}",
                _rounded(point),
                _rounded(end),
                changed=self.rig.phone.version != before,
                reason="missed",
            )
        self._version_before = before
        return log

    def _press(self, action, screen: Screen) -> Outcome:
        long = isinstance(action, LongPress)
        # A point is the arm's to judge (its reach), not the screenshot's: a rig may touch beyond the glass.
        target = action.target
        point = target if isinstance(target, Point) else touch_point(target, screen)
        x, y = self._arm_point(point, screen)
        what = "long press" if long else "tap"
        done = self._touch(lambda: self.rig.long_press(x, y) if long else self.rig.tap(x, y), what, point)
        if isinstance(done, Outcome):
            return done
        return self._changed(point)

    def _changed(
        self,
        point: Point | None,
        end: Point | None = None,
        unchanged: str = "nothing changed on the screen",
        reason: str = "nothing_changed",
    ) -> Outcome:
        if self.rig.phone.version == self._version_before:
            return Outcome(True, unchanged, _rounded(point), _rounded(end), changed=False, reason=reason)
        return Outcome(True, "", _rounded(point), _rounded(end), changed=True)

    def _swipe(self, start: Point, end: Point, screen: Screen, what: str) -> Outcome | TouchLog:
        a, b = self._arm_point(start, screen), self._arm_point(end, screen)
        return self._touch(lambda: self.rig.swipe(a, b), what, start, end)

    def _scroll(self, action: Scroll, screen: Screen) -> Outcome:
        width, height = self._size(screen)
        dp = self._dp(screen)
        bottom = height - NAV_BAR_DP * dp
        if screen.keyboard is not None:
            bottom = min(bottom, screen.keyboard.box.y0 - 8 * dp)
        area = Box(0, SCROLL_TOP_DP * dp, width, max(SCROLL_TOP_DP * dp + 1, bottom))
        if action.target is not None:
            box = screen.element(action.target).box
            x0, y0 = max(box.x0, area.x0), max(box.y0, area.y0)
            area = Box(x0, y0, max(x0 + 1, min(box.x1, area.x1)), max(y0 + 1, min(box.y1, area.y1)))
        margin = 24 * dp
        cx = min(max(area.center.x, margin), width - margin)
        cy = area.center.y
        if action.direction in ("up", "down"):
            half = area.height * self.scroll_fraction / 2
            sign = 1 if action.direction == "down" else -1
            start, end = Point(cx, cy + sign * half), Point(cx, cy - sign * half)
        else:
            half = min(area.width, width - 2 * margin) * self.scroll_fraction / 2
            sign = 1 if action.direction == "right" else -1
            start, end = Point(cx + sign * half, cy), Point(cx - sign * half, cy)
        done = self._swipe(start, end, screen, f"swipe {action.direction}")
        if isinstance(done, Outcome):
            return done
        return self._changed(
            start, end, f"nothing moved: the screen cannot scroll {action.direction} here", "cannot_scroll"
        )

    def _back(self, screen: Screen) -> Outcome:
        width, height = self._size(screen)
        dp = self._dp(screen)
        if self.back == "edge":
            y = height / 2
            done = self._swipe(Point(3 * dp, y), Point(width * 0.45, y), screen, "back swipe")
            if isinstance(done, Outcome):
                return done
            return self._changed(Point(3 * dp, y), Point(width * 0.45, y))
        point = back_button(screen, dp)
        x, y = self._arm_point(point, screen)
        done = self._touch(lambda: self.rig.tap(x, y), "back button", point)
        if isinstance(done, Outcome):
            return done
        return self._changed(point)

    # ------------------------------------------------------------------ typing
    def _type(self, text: str, screen: Screen) -> Outcome:
        keyboard = screen.keyboard
        if keyboard is None:
            return Outcome(False, "no keyboard on screen: tap a text field first", changed=False, reason="no_keyboard")
        try:
            codes = plan_typing(text)
        except ValueError as exc:
            return Outcome(False, f"cannot type {text!r}: {exc}", changed=False, reason="cannot_type")
        before = self.rig.phone.version
        failed, last = self._tap_keys(codes, keyboard.box, screen, text, before)
        if failed is not None:
            return failed
        changed = self.rig.phone.version != before
        if not changed:
            return Outcome(
                True,
                f"typed {text!r} but nothing changed on the screen",
                _rounded(last),
                changed=False,
                reason="nothing_changed",
            )
        if not self.verify_text:
            return Outcome(True, "", _rounded(last), changed=True)
        seen, note, lines = self._check_typed(text)
        read_before: set[str] = set()
        for _ in range(self.correct_text):
            seen = None if seen is None else _without_cursor(seen, text)
            if seen is None or seen == text or _similarity(text, seen) < FIELD_MATCH or seen in read_before:
                break  # right, unread, not the field, or read the same after a correction (the OCR's slip)
            read_before.add(seen)
            # a correction (the check above forgives case and one slip; this one does not): delete back to
            # the last character read right, and type the rest again
            kept = _common_prefix(text, seen)
            fix = ["backspace"] * (len(seen) - kept) + plan_typing(text[kept:])
            if SYMBOLS_PAGE_KEY in lines:  # the key back to the letters was missed: the symbols are up
                fix = ["letters"] + fix
            page = "symbols" if fix[0] == "letters" else "letters"
            failed, fixed_last = self._tap_keys(fix, keyboard.box, screen, text, before, page)
            if failed is not None:
                return failed
            last = fixed_last or last
            seen, note, lines = self._check_typed(text)
        if SYMBOLS_PAGE_KEY in lines:  # typing ends on the letters: their key was missed, the next Text needs them
            failed, _ = self._tap_keys(["letters"], keyboard.box, screen, text, before, "symbols")
            if failed is not None:
                return failed
        return Outcome(True, note, _rounded(last), changed=True)

    def _tap_keys(
        self, codes: list[str], box: Box, screen: Screen, text: str, before: int, page: str = "letters"
    ) -> tuple[Outcome | None, Point | None]:
        """Tap each key, from `page` unshifted (a keyboard opens on its letters; typing leaves it there)."""
        shift = False
        last = None
        for code in codes + ([] if _ends_on_letters(codes, page) else ["letters"]):
            keys = perceived_keys(box, self._size(screen)[0], page, shift)
            key = keys.get(code) or keys.get(code.lower())
            if key is None:
                return Outcome(
                    False,
                    f"no key for {code!r} on the keyboard",
                    _rounded(last),
                    changed=self.rig.phone.version != before,
                    reason="cannot_type",
                ), last
            last = key.center
            x, y = self._arm_point(last, screen)
            done = self._touch(lambda x=x, y=y: self.rig.tap(x, y), f"key {code!r}", last)
            if isinstance(done, Outcome):
                done.feedback = f"typing {text!r} stopped: {done.feedback}"
                done.changed = self.rig.phone.version != before
                return done, last
            page, shift = _next_state(code, page, shift)
        return None, last

    def _check_typed(self, text: str) -> tuple[str | None, str, list[str]]:
        """Read the screen through the camera: the line most like the typed text (None when unread), a
        note when the text is not seen on it, and every line read."""
        try:
            image = self._rectified()
            lines = [e.text.strip() for e in self._ocr().read(image) if getattr(e, "text", "")]
        except PeriguruError as exc:
            return None, f"(could not check the typed text on the screen: {exc})", []
        best = max(lines, key=lambda line: _similarity(text, line), default="")
        if _similarity(text, best) >= TEXT_MATCH:
            return best, "", lines
        note = (
            f"typed {text!r}, but the screen does not show it"
            + (f" (the closest text seen: {best!r})" if best else "")
            + ": a key may have been missed"
        )
        return best or None, note, lines

    def _rectified(self):
        from periguru.plugins import get_registry

        if not hasattr(self, "_rectifier"):
            phone = self.rig.phone
            self._rectifier = get_registry().create(
                "rectifier", {"name": "markers", "width": phone.width, "height": phone.height}
            )
        return self._rectifier.rectify(self.rig.capture())

    def _ocr(self):
        if self._reader is None:
            from periguru.plugins import get_registry

            self._reader = get_registry().create("ocr", {"name": "rapidocr"})
        return self._reader


def back_button(screen: Screen, dp: float) -> Point:
    """The navigation bar's back button: a perceived element in the bar's left half if there is one,
    else where Android draws it (a quarter of the width in, in the middle of the 48 dp bar)."""
    width, height = float(screen.width), float(screen.height)
    bar_top = height - NAV_BAR_DP * dp
    candidates = [
        e for e in screen.walk() if e.box.center.y >= bar_top and e.box.center.x < width / 2 and e.box.width < width / 3
    ]
    if candidates:
        best = min(candidates, key=lambda e: abs(e.box.center.x - width / 4))
        if abs(best.box.center.x - width / 4) < 36 * dp:
            return best.box.center
    return Point(width / 4, height - NAV_BAR_DP * dp / 2)


def _next_state(code: str, page: str, shift: bool) -> tuple[str, bool]:
    if code == "shift":
        return page, not shift
    if code == "symbols":
        return "symbols", False
    if code == "letters":
        return "letters", False
    if len(code) == 1 and code.isalpha() and shift:
        return page, False
    return page, shift


def _ends_on_letters(codes: list[str], page: str = "letters") -> bool:
    for code in codes:
        page = _next_state(code, page, False)[0]
    return page == "letters"


def _normalised(text: str) -> str:
    return re.sub(r"[^0-9a-z@#$_&+()/*'\":;!?%.,-]", "", text.lower())


def _similarity(typed: str, seen: str) -> float:
    a, b = _normalised(typed), _normalised(seen)
    if not a or not b:
        return 0.0
    if a in b:
        return 1.0
    matcher = SequenceMatcher(None, a, b)
    best = matcher.find_longest_match(0, len(a), 0, len(b))
    # the read line may hold more than the field (a hint, a label): compare with its best-aligned part
    start = max(0, best.b - best.a)
    return SequenceMatcher(None, a, b[start : start + len(a)]).ratio()


def _without_cursor(seen: str, typed: str) -> str:
    """The field's line as read, less the text cursor after it (OCR reads the bar as '|', ']', 'l', ...):
    a trailing cursor-like glyph goes when the rest is the typed text, or the typed text does not end so."""
    seen = seen.rstrip()
    if seen and seen[-1] in CURSOR_GLYPHS and (seen[:-1].rstrip() == typed or not typed.endswith(seen[-1])):
        return seen[:-1].rstrip()
    return seen


def _common_prefix(wanted: str, seen: str) -> int:
    """How many of the read line's first characters are the wanted text's."""
    kept = 0
    for a, b in zip(wanted, seen):
        if a != b:
            break
        kept += 1
    return kept


def _rounded(point: Point | None) -> Point | None:
    return None if point is None else Point(round(point.x, 1), round(point.y, 1))
