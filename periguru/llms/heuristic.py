"""Backend `heuristic`: no LLM. It matches the task's words (and ordinals such as "third") to what
the perceived screen says, follows a retrieved example's steps, types quoted text once a keyboard
is up, scrolls when nothing matches and finishes when nothing is left to do. It reads only the
prompt (task, perceived screen, history, example): the honest non-LLM baseline.

Its reply keeps the answer format. What it meant by each reply (the words it touched, the list
position, an icon guess) it remembers itself, per episode, keyed by the step; what happened it
reads from the history's structured outcomes and the screens the prompt carries.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field

from .. import hookimpl
from ..actions import Action, Back, Finish, LongPress, Scroll, Tap, Text, format_action
from ..elements import Element
from ..errors import PeriguruError
from ..geometry import Point
from ..retrievers.case_steps import parse_case_step
from ..screen import Screen
from ..stages import Example, Prompt, Reply
from ..targets import GridTargets
from .icon_roles import guesses, item_icons, label_says, roles_of
from .task_words import FINAL_WORDS, TaskWords, expand, words

SKIPPED_CLASSES = ("Keyboard",)
LIST_NOUNS_OF_IMAGES = {"photo", "picture", "image", "video", "pic", "thumbnail"}
_LONG = re.compile(r"\b(long[- ]?press|press and hold|hold down|options for|menu for)\b", re.IGNORECASE)


@dataclass
class Candidate:
    element: Element
    score: float
    matched: set[str]


@dataclass(frozen=True)
class Choice:
    """One decision: the action, the reason in words, the reply's `Action:` line, and what the
    backend remembers of it for later steps."""

    action: Action
    why: str
    said: str
    touched: tuple[str, ...] = ()  # the words of what a touch touched (and of the item it was in)
    position: int | None = None  # the list position an ordinal picked
    guess: tuple[int, str] | None = None  # (guesses made before, icon word) when a tap was a guess
    undoes_guess: bool = False  # a Back because the guessed icon did not open what it was for


@dataclass
class Memory:
    """What the history says was done: words already touched, text typed, list positions used."""

    touched: set[str] = field(default_factory=set)
    typed: list[str] = field(default_factory=list)
    ordinal_done: bool = False
    done_steps: int = 0
    trailing_scrolls: int = 0
    scroll_moved_nothing: bool = False
    long_pressed: bool = False
    just_typed: bool = False
    failed_ids: set[int] = field(default_factory=set)
    guessed: dict[str, int] = field(default_factory=dict)  # icon word -> guesses made so far
    last_guess: tuple[str, int, bool] | None = None  # (word, index, changed the screen)
    accepted: set[str] = field(default_factory=set)  # icon words whose guess was kept
    last_tapped: set[str] = field(default_factory=set)  # what the last tap touched (or guessed), in words
    before_last: set[str] | None = None  # the texts of the screen that tap was made on

    @classmethod
    def of(cls, prompt: Prompt, choices: dict[int, Choice] | None = None) -> Memory:
        """From the history's actions and outcomes, the screens the prompt carries, and `choices`,
        what this backend decided at each step (by step index)."""
        choices = choices or {}
        memory = cls()
        awaiting = None
        for step in prompt.history:
            action = step.action
            choice = choices.get(step.index)
            if isinstance(action, Scroll):
                memory.trailing_scrolls += 1
            elif action is not None:
                memory.trailing_scrolls = 0
            if not step.outcome.ok:
                continue
            if action is None or isinstance(action, Finish):
                continue
            memory.done_steps += 1
            memory.long_pressed = memory.long_pressed or isinstance(action, LongPress)
            if isinstance(action, Text):
                memory.typed.append(action.text)
            if isinstance(action, Back):
                memory.touched.add("back")
            memory.just_typed = isinstance(action, Text)
            if awaiting is not None and not (isinstance(action, Back) and choice is not None and choice.undoes_guess):
                memory.accepted.add(awaiting)
            awaiting = None
            guess = choice.guess if choice is not None and isinstance(action, Tap) else None
            if guess and step.outcome.changed is not False:
                awaiting = guess[1]
            if guess:
                memory.guessed[guess[1]] = max(memory.guessed.get(guess[1], 0), guess[0] + 1)
            if choice is not None and isinstance(action, (Tap, LongPress)):
                if choice.position is not None:
                    memory.ordinal_done = True
                memory.touched.update(choice.touched)
        last = prompt.history[-1] if prompt.history else None
        if last is None:
            return memory
        choice = choices.get(last.index)
        guess = choice.guess if choice is not None and isinstance(last.action, Tap) else None
        if guess and last.outcome.ok:
            memory.last_guess = (guess[1], guess[0], last.outcome.changed is not False)
        if last.outcome.ok and isinstance(last.action, Tap):
            memory.last_tapped = set(words(guess[1])) if guess else set(choice.touched if choice else ())
            before = prompt.screen_before(last)
            if before is not None:
                memory.before_last = {e.text for e in before.walk() if e.text}
        if not last.outcome.ok and isinstance(last.action, (Tap, LongPress)) and isinstance(last.action.target, int):
            memory.failed_ids = {last.action.target}
        before = prompt.screen_before(last)
        if isinstance(last.action, Scroll) and before is not None:
            memory.scroll_moved_nothing = _signature(before) == _signature(prompt.screen)
        return memory


def _signature(screen: Screen) -> list[str]:
    """What a screen says, in reading order: equal before and after a scroll when nothing moved."""
    return [e.content for e in screen.walk() if e.content and e.cls not in SKIPPED_CLASSES]


def _leaves_and_items(screen: Screen) -> list[Element]:
    """Elements worth touching, in reading order: all but the keyboard and the app bar's title."""
    found: list[Element] = []

    titles = {
        next((c.id for c in bar.children if c.cls == "Text"), None)
        for bar in screen.walk()
        if bar.cls == "UpperTaskBar" and bar.box.y0 < 0.2 * screen.height
    }

    def visit(element: Element) -> None:
        if element.cls in SKIPPED_CLASSES:
            return
        if element.id not in titles:  # the app bar's title names the screen; it is not a control
            found.append(element)
        for child in element.children:
            visit(child)

    for root in screen.elements:
        visit(root)
    rank = {element_id: i for i, element_id in enumerate(screen.order)}
    found.sort(key=lambda e: rank.get(e.id, len(rank) + e.id))
    return found


def _content_of(element: Element) -> str:
    if element.content:
        return element.content
    return next((e.content for e in element.walk() if e.content), "")


class Matcher:
    """Scores an element by the task words its text or icon label says."""

    def __init__(self, task: TaskWords, memory: Memory):
        pending = {w: weight for w, weight in task.weights.items() if not (expand(w) & memory.touched)}
        # once the first clause ("X, then Y") is done, the next one counts in full
        top = max((v for w, v in pending.items() if w in task.content), default=1.0) or 1.0
        self.pending = {w: min(1.0, v / top) for w, v in pending.items()}
        self.quoted = {t.casefold() for t in task.texts}

    def score(self, element: Element) -> Candidate:
        content = element.content
        if not content or content.casefold() in self.quoted:
            return Candidate(element, 0.0, set())
        said = set(words(content))
        if not said:
            return Candidate(element, 0.0, set())
        total, matched = 0.0, set()
        for word, weight in self.pending.items():
            if word in said:
                total += weight
                matched.add(word)
            elif element.label and expand(word) & said:  # synonyms only for what an icon means
                total += 0.6 * weight
                matched.add(word)
        if not matched:
            return Candidate(element, 0.0, set())
        score = total / math.sqrt(len(said))
        if said <= {w for m in matched for w in expand(m)}:
            score += 0.25 * max(self.pending[m] for m in matched)
        return Candidate(element, score, matched)


class HeuristicLlm:
    """The offline baseline. `min_score`: weakest word match it acts on; `max_scrolls`: scrolls in
    a row before it gives up; `follow_example`: use the retrieved example's steps; `targets`:
    `id`, `point` (for the grid formatter) or `auto` (points when the prompt is a grid)."""

    def __init__(
        self,
        min_score: float = 0.4,
        strong_score: float = 0.7,
        max_scrolls: int = 3,
        follow_example: bool = True,
        targets: str = "auto",
    ):
        if targets not in ("auto", "id", "point"):
            raise ValueError(f"targets must be auto, id or point, got {targets!r}")
        self.min_score, self.strong_score = min_score, strong_score
        self.max_scrolls, self.follow_example, self.targets = max_scrolls, follow_example, targets
        self.choices: dict[int, Choice] = {}

    def start(self, task: str) -> None:
        """A new episode: forget the decisions of the one before."""
        self.choices = {}

    def decide(self, prompt: Prompt) -> Reply:
        choice = self.choose(prompt)
        self.choices[len(prompt.history)] = choice  # the index the agent gives this step
        return Reply(text=self._reply(prompt, choice), backend="heuristic")

    # ------------------------------------------------------------------ choosing

    def choose(self, prompt: Prompt) -> Choice:
        """The action, why, and what to remember of it."""
        task = TaskWords.of(prompt.task)
        memory = Memory.of(prompt, self.choices)
        screen = prompt.screen
        elements = [e for e in _leaves_and_items(screen) if e.id not in memory.failed_ids and not _is_heading(e)]
        pending_texts = [t for t in task.texts if t not in memory.typed and not set(words(t)) <= memory.touched]
        long_press = bool(_LONG.search(prompt.task))
        if long_press and memory.long_pressed:
            return Choice(Finish(), "the long press the task asks for is done", "finish")
        roles = roles_of(prompt.task, task.places)
        if memory.last_guess is not None:
            word, index, changed = memory.last_guess
            role = roles.get(word, "")
            if changed and role == "toolbar" and not _guess_confirmed(word, screen):
                return Choice(
                    Back(),
                    f"the icon I tried did not open {word}, so I go back and try another",
                    "go back",
                    undoes_guess=True,
                )
            if changed:
                memory.accepted.add(word)
        for word in memory.accepted:
            role = roles.get(word, "")
            memory.touched.update(w for w, r in roles.items() if w == word or (r == role and r in ("side", "new")))
            memory.ordinal_done = memory.ordinal_done or role == "item"
        matcher = Matcher(task, memory)
        if long_press:
            matcher.pending = {w: v for w, v in matcher.pending.items() if w not in ("long", "press", "hold")}

        if "back" in matcher.pending and memory.done_steps and _back_comes_next(task, matcher):
            return Choice(Back(), "the task says to go back now", "go back")
        if pending_texts and screen.keyboard is not None:
            text = pending_texts[0]
            return Choice(Text(text), "the keyboard is open, so I type the text the task asks for", f'type "{text}"')
        if memory.just_typed and not pending_texts:
            sent = self._submit(elements, prompt)
            if sent is not None:
                return sent
        confirm = _confirmation(roles, memory, elements)
        if confirm is not None:
            return self._touch(confirm, prompt, False, "it confirms the action I just started, as the task asks")
        guess = None if long_press else self._icon_guess(roles, memory, elements, prompt, pending_texts)
        if guess is not None:
            return guess
        if not long_press and (task.ordinal is None or memory.ordinal_done):
            action = self._named_item_action(roles, memory, elements, matcher, prompt)
            if action is not None:
                return action

        candidates = [c for c in (matcher.score(e) for e in elements) if c.score >= self.min_score]
        if pending_texts:  # typing comes first: a field the task names wins, the send button waits
            candidates = [c for c in candidates if c.element.cls == "EditText" or not c.matched <= FINAL_WORDS]
            for candidate in candidates:
                if candidate.element.cls == "EditText":
                    candidate.score += 0.5
        candidates.sort(key=lambda c: (-c.score, _prefer_touchable(c.element)))
        best = candidates[0] if candidates else None
        edit_texts = [e for e in elements if e.cls == "EditText"]

        text_first = pending_texts and 0 <= task.text_at < task.ordinal_at
        ordinal_pending = task.ordinal is not None and not memory.ordinal_done and not text_first
        ordinal_says_which = (
            ordinal_pending
            and best is not None
            and _repeated_in_nth_item(best, _pick_item(task, elements, roles, memory), matcher)
        )
        if best is not None and best.score >= self.strong_score and not ordinal_says_which:
            return self._touch(
                best.element, prompt, long_press, f"it says {', '.join(sorted(best.matched))}, which the task asks for"
            )
        if ordinal_pending:
            chosen = self._ordinal(task, elements, matcher, prompt, long_press, roles, memory)
            if chosen is not None:
                return chosen
        step = self._example_step(prompt.example, memory)
        if step is not None:
            chosen = self._follow(step, elements, prompt, long_press)
            if chosen is not None:
                return chosen
        if pending_texts and edit_texts:
            field_ = max(edit_texts, key=lambda e: matcher.score(e).score)
            return self._touch(field_, prompt, False, "the text must be typed into this field first")
        if best is not None:
            return self._touch(
                best.element,
                prompt,
                long_press,
                f"it is the closest match to the task ({', '.join(sorted(best.matched))})",
            )
        if "back" in matcher.pending and memory.done_steps and not memory.trailing_scrolls:
            return Choice(Back(), "the task asks to go back and no element on screen says back", "go back")
        if memory.just_typed and not pending_texts:
            submit = next(
                (
                    e
                    for e in elements
                    if e.cls != "EditText" and set(words(e.content)) & FINAL_WORDS and len(words(e.content)) <= 2
                ),
                None,
            )
            if submit is not None:
                return self._touch(submit, prompt, False, "the text is typed, so I send it")
        if memory.done_steps and not pending_texts and _mostly_done(task, matcher):
            return Choice(
                Finish(), "most of what the task names has been done and nothing on screen matches the rest", "finish"
            )
        if memory.trailing_scrolls < self.max_scrolls and not memory.scroll_moved_nothing:
            return Choice(
                Scroll("down"), "nothing on the screen matches the task, so I look further down", "scroll down"
            )
        moved = "nothing" if memory.scroll_moved_nothing else "the screen"
        return Choice(
            Finish(),
            f"nothing matched after {memory.trailing_scrolls} scrolls (the last moved {moved}); nothing is left to try",
            "finish",
        )

    def _submit(self, elements: list[Element], prompt: Prompt):
        """After typing: the button that says send (or search, post...), else the icon at the right
        of the field (a paper plane), else the keyboard's enter key."""
        screen = prompt.screen
        button = next(
            (
                e
                for e in elements
                if e.cls != "EditText" and words(e.content) and set(words(e.content)) <= FINAL_WORDS | {"now"}
            ),
            None,
        )
        if button is not None:
            return self._touch(button, prompt, False, "the text is typed, so I send it")
        fields = [e for e in elements if e.cls == "EditText"]
        beside = [
            i
            for f in fields
            for i in elements
            if i.cls == "Icon"
            and not i.content
            and i.box.x0 >= f.box.x1 - 10
            and abs(i.box.center.y - f.box.center.y) < max(f.box.height, 40)
        ]
        if beside:
            return self._touch(
                min(beside, key=lambda i: i.box.x0),
                prompt,
                False,
                "the text is typed and the icon beside the field is its send button",
            )
        if screen.keyboard is not None:
            return Choice(
                Text("\n"), "the text is typed, so I press the keyboard's enter key to submit it", "press enter"
            )
        return None

    def _icon_guess(
        self, roles: dict[str, str], memory: Memory, elements: list[Element], prompt: Prompt, pending_texts: list[str]
    ):
        """An icon-only button the task names by meaning (cart, menu, new...), found by where such
        buttons sit: the one there labelled for it, else a guess when no text or label says the word."""
        screen = prompt.screen
        said = {w for e in elements for w in words(e.content)}
        for word, role in roles.items():
            if role == "item" or word in memory.touched:
                continue
            if word == "search" and (screen.keyboard is not None or any(e.cls == "EditText" for e in elements)):
                continue
            if word == "search" and not pending_texts:
                continue
            tried = memory.guessed.get(word, 0)
            options = guesses(role, word, screen)
            if options and label_says(options[0], word):
                if _done(word, memory):
                    continue
                return self._touch(
                    options[0],
                    prompt,
                    False,
                    f"it is labelled {options[0].label}, which means {word}, where a {word} button usually sits",
                )
            if word in said:
                continue
            options = options[tried:]
            if options:
                return self._touch(
                    options[0],
                    prompt,
                    False,
                    f"no text on screen says {word}; an icon there is where a {word} button usually sits",
                    guess=(tried, word),
                )
        return None

    def _named_item_action(
        self, roles: dict[str, str], memory: Memory, elements: list[Element], matcher: Matcher, prompt: Prompt
    ):
        """A per-item action ("remove the milk", "star 'la manzana'"): the icon labelled for it inside
        the one list item whose text names what the task names."""
        actions = [w for w, role in roles.items() if role == "item" and not _done(w, memory)]
        meant = {m for w in actions for m in expand(w)}

        def names(text: Element) -> float:
            if text.text.casefold() in matcher.quoted:
                return 1.0
            candidate = matcher.score(text)
            return candidate.score if candidate.matched - meant else 0.0

        found = []  # (how well its text names it, that text, the action's icon) per item
        for item in (e for e in elements if e.cls == "ListItem"):
            icons = [icon for word in actions for icon in item_icons(item, word)[:1] if label_says(icon, word)]
            texts = [e for e in item.walk() if e.text and e.cls != "Icon"]
            if icons and texts:
                name = max(texts, key=names)
                found.append((names(name), name.text, icons[0]))
        found.sort(key=lambda f: -f[0])
        if not found or found[0][0] < self.min_score or (len(found) > 1 and found[1][0] == found[0][0]):
            return None
        _, name, icon = found[0]
        return self._touch(
            icon, prompt, False, f"it is labelled {icon.label} inside the item that says {name}", within=name
        )

    def _ordinal(
        self,
        task: TaskWords,
        elements: list[Element],
        matcher: Matcher,
        prompt: Prompt,
        long_press: bool,
        roles: dict[str, str] | None = None,
        memory: Memory | None = None,
    ):
        """The n-th item of the list, or what inside it matches the task (its like button)."""
        picked = _pick_item(task, elements, roles or {}, memory)
        if picked is None:
            return None
        item, position = picked
        said = {w for e in item.walk() for w in words(e.text)}
        for word, role in (roles or {}).items():
            if role != "item" or memory is None or word in memory.touched or word in said:
                continue
            tried = memory.guessed.get(word, 0)
            icons = item_icons(item, word)[tried:]
            if icons and not long_press and label_says(icons[0], word):
                return self._touch(
                    icons[0],
                    prompt,
                    False,
                    f"its icon inside item {position} of the list is labelled {icons[0].label}, which means {word}",
                    position,
                )
            if icons and not long_press:
                return self._touch(
                    icons[0],
                    prompt,
                    False,
                    f"item {position} of the list has an icon where its {word} button usually sits",
                    guess=(tried, word),
                )
        inside = [c for c in (matcher.score(e) for e in item.walk() if e is not item) if c.score >= self.min_score]
        if inside:
            best = max(inside, key=lambda c: c.score)
            return self._touch(
                best.element,
                prompt,
                long_press,
                f"it says {', '.join(sorted(best.matched))} inside item {position} of the list, as the task says",
                position,
            )
        return self._touch(item, prompt, long_press, f"it is item {position} of the list, as the task says", position)

    def _example_step(self, example: Example | None, memory: Memory):
        if not self.follow_example or example is None or memory.done_steps >= len(example.steps):
            return None
        try:
            return example, parse_case_step(example.steps[memory.done_steps])
        except PeriguruError:
            return None

    def _follow(self, found, elements: list[Element], prompt: Prompt, long_press: bool):
        """The example's next step, unless it names what only the example's task is about."""
        example, step = found
        own_words = set(words(example.instruction))
        if step.verb == "Back":
            return Choice(Back(), "the similar solved task went back at this point", "go back")
        if step.verb == "Scroll":
            return Choice(Scroll(step.argument), "the similar solved task scrolled here", f"scroll {step.argument}")
        if step.verb not in ("Tap", "Long_press"):
            return None
        label = set(words(step.argument))
        task_words = set(words(prompt.task))
        if not label or (label & own_words and not label & task_words):  # about the example's own things
            return None
        for element in elements:
            said = set(words(element.content))
            if said and 2 * len(label & said) >= len(label | said):
                reason = f'the similar solved task ("{example.instruction}") tapped "{step.argument}" here'
                return self._touch(element, prompt, step.verb == "Long_press" or long_press, reason)
        return None

    def _touch(
        self,
        element: Element,
        prompt: Prompt,
        long_press: bool,
        reason: str,
        position: int | None = None,
        guess: tuple[int, str] | None = None,
        within: str = "",
    ) -> Choice:
        target: int | Point = element.id
        if self.targets == "point" or (self.targets == "auto" and isinstance(prompt.targets, GridTargets)):
            centre = element.box.center
            target = Point(round(centre.x), round(centre.y))
        verb = "long-press" if long_press else "tap"
        where = f" item {position} of the list" if position is not None else ""
        content = _content_of(element).replace('"', "'")
        action = LongPress(target) if long_press else Tap(target)
        if guess is not None:
            return Choice(
                action,
                f"I tap element {element.id} because {reason}",
                f'tap icon guess {guess[0]} for "{guess[1]}"',
                guess=guess,
            )
        # "tap "bin" in "Whole milk"": the item's words count as touched too
        inside = ' in "{}"'.format(within.replace('"', "'")) if within else ""
        touched = tuple(words(content)) + tuple(words(within.replace('"', "'")))
        return Choice(
            action,
            f"I {verb} element {element.id} because {reason}",
            f'{verb}{where} "{content}"{inside}',
            touched=touched,
            position=position,
        )

    # ------------------------------------------------------------------ the reply

    def _reply(self, prompt: Prompt, choice: Choice) -> str:
        screen = prompt.screen
        texts = [e.content for e in _leaves_and_items(screen) if e.content][:6]
        seen = ", ".join(f'"{t}"' for t in texts) or "nothing readable"
        keyboard = " The keyboard is open." if screen.keyboard is not None else ""
        return (
            f"Observation: {sum(1 for _ in screen.walk())} elements; it shows {seen}.{keyboard}\n"
            f"Thought: {choice.why}.\n"
            f"Action: {choice.said}\n"
            f"Function: {format_action(choice.action)}"
        )


def _is_heading(element: Element) -> bool:
    """A section heading in capitals ("LATEST"), or a list item that is only one: not a control."""
    texts = [e.text for e in element.walk() if e.text]
    if element.cls not in ("Text", "ListItem") or len(texts) != 1 or len(list(element.walk())) > 2:
        return False
    text = texts[0]
    return len(text) >= 3 and text.isupper() and len(text.split()) <= 3


def _pick_item(
    task: TaskWords, elements: list[Element], roles: dict[str, str], memory: Memory | None
) -> tuple[Element, int] | None:
    """The list item the task's ordinal points at; with a per-item action to do ("bookmark the third
    story"), counting only the items that have an icon labelled for it when some do."""
    actions = [w for w, role in roles.items() if role == "item" and (memory is None or not _done(w, memory))]

    def has_action_icon(item: Element) -> bool:
        return any(label_says(e, word) for e in item.walk() for word in actions)

    return _nth_item(
        elements, task.ordinal, task.ordinal_noun, horizontal=task.row, wanted=has_action_icon if actions else None
    )


def _repeated_in_nth_item(best: Candidate, picked: tuple[Element, int] | None, matcher: Matcher) -> bool:
    """Whether what the best match says (a bookmark icon) is also inside the item the task's ordinal
    points at, and the best match is not: then the ordinal says which one."""
    if picked is None or any(e is best.element for e in picked[0].walk()):
        return False
    return any(matcher.score(e).matched & best.matched for e in picked[0].walk() if e is not picked[0])


def _done(word: str, memory: Memory) -> bool:
    """Whether an icon word was touched, itself or through a label's synonym ("mail" for inbox)."""
    return bool(expand(word) & memory.touched)


def _confirmation(roles: dict[str, str], memory: Memory, elements: list[Element]) -> Element | None:
    """The button of a dialog that the last tap opened to confirm a per-item action ("Remove" after
    the bin icon): it says the action's word, and it was not on the screen before that tap."""
    for word, role in roles.items():
        meant = expand(word)
        if role != "item" or not meant & memory.last_tapped:
            continue
        for element in elements:
            said = set(words(element.text))
            new = memory.before_last is None or element.text not in memory.before_last
            if element.cls == "TextButton" and said and said <= meant and new:
                return element
    return None


def _guess_confirmed(word: str, screen: Screen) -> bool:
    """Whether the screen after an icon guess shows what the icon was for."""
    if word == "search":
        return screen.keyboard is not None or any(e.cls == "EditText" for e in screen.walk())
    if word in {"more", "option", "share", "filter"}:
        return True
    return any(expand(word) & set(words(e.content)) for e in screen.walk() if e.cls not in SKIPPED_CLASSES)


def _prefer_touchable(element: Element) -> int:
    order = {
        "TextButton": 0,
        "EditText": 0,
        "Icon": 1,
        "Switch": 1,
        "CheckedTextView": 1,
        "ListItem": 2,
        "Text": 3,
        "Image": 4,
    }
    return order.get(element.cls, 5)


def _back_comes_next(task: TaskWords, matcher: Matcher) -> bool:
    """Whether what the task names before "back" is mostly done, so going back is next."""
    back = task.positions.get("back", 0)
    earlier = [w for w in task.content if task.positions.get(w, 0) < back]
    done_before = [w for w in earlier if w not in matcher.pending]
    return bool(done_before) and 2 * len(done_before) >= len(earlier)


def _mostly_done(task: TaskWords, matcher: Matcher) -> bool:
    """Whether at most half of the task's content words (not light verbs) are still untouched:
    with nothing on screen matching the rest, more wandering rarely helps."""
    untouched = [w for w in task.content if w in matcher.pending]
    return 2 * len(untouched) <= len(task.content)


def _nth_item(
    elements: list[Element],
    ordinal: int,
    noun: str,
    horizontal: bool = False,
    wanted: Callable[[Element], bool] | None = None,
) -> tuple[Element, int] | None:
    lists = [e for e in elements if e.cls == "List" and any(c.cls == "ListItem" for c in e.children)]
    if lists:
        position = {e.id: i for i, e in enumerate(elements)}

        def long_enough_then_named_then_orientation_then_size(element: Element) -> tuple[bool, bool, bool, float]:
            """A list with as many items as the ordinal counts comes first, then one whose heading
            (the element just before it) names the noun."""
            enough = sum(c.cls == "ListItem" and not _is_heading(c) for c in element.children) >= ordinal
            before = position[element.id] - 1
            heading = elements[before].content if before >= 0 and elements[before] not in element.walk() else ""
            named = bool(noun) and noun in words(heading)
            rows = [c.box.center.y for c in element.children]
            columns = [c.box.center.x for c in element.children]
            vertical = max(rows) - min(rows) >= max(columns) - min(columns)
            return enough, named, vertical != horizontal, element.box.area

        chosen = max(lists, key=long_enough_then_named_then_orientation_then_size)
        items = [c for c in chosen.children if c.cls == "ListItem"]
    elif noun in LIST_NOUNS_OF_IMAGES:
        items = [e for e in elements if e.cls == "Image"]
    else:
        return None
    items = [e for e in items if not _is_heading(e)]
    if wanted is not None and any(wanted(e) for e in items):  # the others are parts of items, or not items
        items = [e for e in items if wanted(e)]
    rank = {e.id: i for i, e in enumerate(elements)}
    items.sort(key=lambda e: rank.get(e.id, 0))
    if not items or ordinal > len(items) or ordinal == 0:
        return None
    position = len(items) if ordinal == -1 else ordinal
    return items[position - 1], position


@hookimpl
def register_llms(register):
    register("heuristic", HeuristicLlm)
