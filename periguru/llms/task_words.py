"""What an instruction asks for, in words a screen can be matched against: content words (stemmed),
quoted text to type, and an ordinal ("the third song")."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

STOP_WORDS = frozenset(
    [
        "a",
        "an",
        "the",
        "and",
        "or",
        "then",
        "to",
        "of",
        "in",
        "on",
        "at",
        "for",
        "from",
        "with",
        "by",
        "into",
        "onto",
        "my",
        "me",
        "i",
        "you",
        "your",
        "it",
        "its",
        "this",
        "that",
        "these",
        "those",
        "is",
        "are",
        "be",
        "been",
        "am",
        "please",
        "can",
        "could",
        "would",
        "will",
        "should",
        "now",
        "first",
        "so",
        "up",
        "as",
        "all",
        "any",
        "some",
        "there",
        "here",
        "just",
        "also",
        "app",
        "application",
        "screen",
        "page",
        "button",
        "icon",
        "item",
        "option",
        "called",
        "named",
        "which",
        "what",
        "who",
        "whose",
        "where",
        "when",
        "how",
        "list",
        "row",
        "about",
    ]
)
# Verbs that say how, not what: they match a screen's words only weakly.
LIGHT_WORDS = frozenset(
    [
        "open",
        "tap",
        "click",
        "press",
        "touch",
        "select",
        "choose",
        "go",
        "goto",
        "navigate",
        "turn",
        "switch",
        "set",
        "make",
        "show",
        "view",
        "see",
        "check",
        "find",
        "look",
        "play",
        "start",
        "launch",
        "use",
        "enter",
        "put",
        "get",
        "take",
        "let",
        "want",
        "need",
        "try",
        "visit",
        "pick",
        "change",
        "toggle",
        "enable",
        "disable",
        "type",
        "write",
        "read",
        "watch",
        "study",
        "listen",
    ]
)
# Words that name the last touch after typing (they wait until the text is typed).
FINAL_WORDS = frozenset(
    [
        "send",
        "search",
        "submit",
        "post",
        "save",
        "ok",
        "done",
        "confirm",
        "reply",
        "comment",
        "publish",
        "go",
        "enter",
        "apply",
    ]
)

ORDINALS = {
    "top": 1,
    "first": 1,
    "second": 2,
    "third": 3,
    "fourth": 4,
    "fifth": 5,
    "sixth": 6,
    "seventh": 7,
    "eighth": 8,
    "ninth": 9,
    "tenth": 10,
    "last": -1,
}
_ORDINAL_NUMBER = re.compile(r"^(\d+)(?:st|nd|rd|th)$")


def _plural(word: str) -> str:
    if len(word) >= 5 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) >= 5 and word.endswith("es") and word[-3] in "sxz" or word.endswith(("ches", "shes")):
        return word[:-2]
    if len(word) >= 4 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


def stem(word: str) -> str:
    """A crude stem, the same on both sides of a match: settings, setting -> sett; syncing -> sync;
    boxes -> box; played -> play."""
    word = _plural(word)
    if len(word) >= 6 and word.endswith("ing"):
        word = word[:-3]
    elif len(word) >= 5 and word.endswith("ed") and not word.endswith("eed"):
        word = word[:-2]
    if len(word) >= 4 and word[-1] == word[-2] and word[-1] not in "aeiouls" and word != "sett":  # settings: not set
        word = word[:-1]
    return word


# Icon names (Material, Font Awesome) and the words people use for them.
SYNONYMS = {
    "search": {"find", "magnify", "magnifier", "loupe", "lookup"},
    "setting": {"gear", "cog", "preference", "tune", "option", "config"},
    "menu": {"hamburger", "more", "vert", "drawer", "overflow", "option"},
    "add": {"plus", "new", "create", "compose", "write"},
    "edit": {"pencil", "pen", "modify", "rename", "compose"},
    "delete": {"trash", "remove", "bin", "erase", "discard"},
    "favorite": {"heart", "like", "love", "favourite", "star", "wishlist"},
    "share": {"forward"},
    "home": {"house", "start"},
    "person": {"profile", "account", "me", "user", "contact", "avatar"},
    "cart": {"basket", "bag", "trolley", "checkout"},
    "chat": {"message", "sms", "conversation", "bubble", "messaging"},
    "call": {"phone", "dial", "ring"},
    "camera": {"photo", "picture", "shoot", "snap"},
    "mail": {"email", "envelope", "inbox"},
    "notification": {"bell", "alert", "alarm"},
    "close": {"cancel", "dismiss", "exit", "x", "clear"},
    "back": {"arrow", "previous", "return"},
    "play": {"start", "resume", "listen", "watch"},
    "pause": {"stop", "hold"},
    "send": {"submit", "post"},
    "bookmark": {"save", "saved"},
    "refresh": {"reload", "sync", "update"},
    "location": {"map", "place", "pin", "marker", "where"},
    "calendar": {"date", "event", "schedule"},
    "wifi": {"wireless", "wlan", "internet", "network"},
    "bluetooth": {"bt"},
    "volume": {"sound", "speaker", "audio", "mute"},
    "download": {"save", "get"},
    "filter": {"sort", "funnel"},
    "thumb": {"like", "upvote"},
}
_EXPANSIONS: dict[str, set[str]] = {}
for _head, _others in SYNONYMS.items():
    _group = {stem(w) for w in (_head, *_others)}
    for _word in _group:
        _EXPANSIONS.setdefault(_word, set()).update(_group - {_word})

# "... to your wishlist": where the thing goes, usually reached by a button on the thing itself.
_DESTINATION = re.compile(r"\b(?:to|into|in)\s+(?:my|your|the)\s+([\w' -]+?)\s*[.!]?$", re.IGNORECASE)
_SEARCH_FOR = re.compile(
    r"\bsearch(?:\s+\w+)?\s+for\s+(?:news\s+about\s+|the\s+)?([\w' -]+?)(?=\s+and\b|\s+then\b|[,.;]|$)", re.IGNORECASE
)
_THEN = re.compile(r",?\s+(?:and\s+)?then\s+", re.IGNORECASE)
_WORD = re.compile(r"[a-z0-9]+(?:['’-][a-z0-9]+)*")
_QUOTED = re.compile(r'"([^"]+)"|“([^”]+)”|‘([^’]+)’|(?<![A-Za-z])\'([^\']+)\'(?![A-Za-z])')


def words(text: str) -> list[str]:
    """Lower-case stems; `Wi-Fi` -> `wifi`, `arrow_back` -> `arrow`, `back`."""
    found = _WORD.findall(text.lower().replace("_", " "))
    return [stem(re.sub(r"['’-]", "", w)) for w in found]


def expand(word: str) -> set[str]:
    return {word} | _EXPANSIONS.get(word, set())


def quoted_texts(instruction: str) -> list[str]:
    return [next(g for g in match.groups() if g) for match in _QUOTED.finditer(instruction)]


def unquoted_query(instruction: str) -> list[str]:
    """`Search for oat milk and add it` -> ["oat milk"]: what to type when nothing is quoted."""
    match = _SEARCH_FOR.search(instruction)
    return [match.group(1).strip()] if match else []


@dataclass
class TaskWords:
    """An instruction taken apart: what to type, which position, and weighted content words."""

    instruction: str
    texts: list[str] = field(default_factory=list)
    ordinal: int | None = None
    ordinal_noun: str = ""
    weights: dict[str, float] = field(default_factory=dict)
    content: set[str] = field(default_factory=set)
    row: bool = False
    positions: dict[str, int] = field(default_factory=dict)
    places: set[str] = field(default_factory=set)
    ordinal_at: int = -1  # where the ordinal's word starts in the instruction
    text_at: int = -1  # where the first text to type is named in the instruction

    @classmethod
    def of(cls, instruction: str) -> TaskWords:
        texts = quoted_texts(instruction)
        rest = _QUOTED.sub(" ", instruction)
        if not texts:
            texts = unquoted_query(instruction)
            rest = rest.replace(texts[0], " ") if texts else rest
        destination = _DESTINATION.search(rest)
        places = set(words(destination.group(1))) if destination else set()
        clauses = _THEN.split(rest)
        tagged = [(word, order) for order, clause in enumerate(clauses) for word in words(clause)]
        tokens = [word for word, _ in tagged]
        ordinal, noun = None, ""
        for i, token in enumerate(tokens):
            number = ORDINALS.get(token) if i > 0 and tokens[i - 1] == "the" else None
            match = _ORDINAL_NUMBER.match(token)
            if number is None and match:
                number = int(match.group(1))
            if number is None:
                continue
            following = [t for t in tokens[i + 1 :] if t not in STOP_WORDS]
            if following and following[0] in LIGHT_WORDS:
                continue
            ordinal, noun = number, following[0] if following else ""
            tagged = tagged[:i] + [(t, c) for t, c in tagged[i + 1 :] if t != noun]
            break
        weights: dict[str, float] = {}
        for token, order in tagged:
            if token in STOP_WORDS:
                continue
            weight = (0.3 if token in LIGHT_WORDS | places else 1.0) * 0.5**order  # later clauses wait
            weights[token] = max(weights.get(token, 0.0), weight)
        content = {t for t, _ in tagged if t not in STOP_WORDS | LIGHT_WORDS | places | FINAL_WORDS}
        positions: dict[str, int] = {}
        for index, (token, _) in enumerate(tagged):
            positions.setdefault(token, index)
        ordinal_at = -1
        if ordinal is not None:
            spelled = [w for w, n in ORDINALS.items() if n == ordinal] + [rf"{ordinal}(?:st|nd|rd|th)"]
            found = re.search(rf"\b(?:{'|'.join(spelled)})\b", instruction, re.IGNORECASE)
            ordinal_at = found.start() if found else -1
        text_at = instruction.find(texts[0]) if texts else -1
        if texts and unquoted_query(instruction) == texts[:1]:
            text_at = max(0, instruction.lower().find("search"))
        return cls(
            instruction,
            texts,
            ordinal,
            noun,
            weights,
            content,
            row=" row" in instruction.lower(),
            positions=positions,
            places=places,
            ordinal_at=ordinal_at,
            text_at=text_at,
        )
