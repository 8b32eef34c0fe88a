"""Clusterers `dbscan` (lists as List/ListItem containers) and `none`.

A list is a repetition: in every item the same things sit at the same place. So
1. DBSCAN (scikit-learn) finds columns: elements of one kind (a glyph or a picture; a card or a
   chip; a text ...) aligned on their left (or right) edge with about the same height, in
   coordinates divided by the screen's shorter side (resolution-independent);
2. a column splits into tracks: members one period apart (a column may hold a title and a
   subtitle per item, and things that merely share its edge), each in the same kind of holder (a
   title in every card); a column of same-sized pictures or icons at comparable gaps is a track
   even when the gaps vary (a feed of posts of different lengths);
3. tracks of the same period (or of every other item) over the same span form one list; tracks
   that are copies of each other side by side (same kind, same size, nothing reaching across the
   middle between them) make it a grid, whose cells are items;
4. the longest track's members (or every cell of a grid) seed the items; everything else within
   the list joins the nearest seed; items of a list meet halfway across the gaps between them;
5. repair: each track votes its majority class onto its members, a row whose seed was missed but
   whose other parts are there is a row, a block that holds a grid cell's contents is that cell
   (a chip in a grid of categories), and an item cut by the edge of the view (a bar, the
   keyboard) is kept when what it shows lines up with the items next to it;
6. what the lists left: two items alone (their third is off screen) when at least PAIR_TRACKS of
   their parts repeat, then lists of one by their shape (`lone_items`).
The same runs across the screen (rows of stories, chips) on what the vertical pass left.
"""

from __future__ import annotations

from bisect import bisect_left
from collections import Counter
from dataclasses import dataclass
from statistics import median

import numpy as np

from .. import hookimpl
from ..elements import Element
from ..errors import PluginError
from ..geometry import Box
from .hints import BLOCK
from .lone_items import lone_items

LIST_MEMBER_CLASSES = (
    "Text",
    "Icon",
    "Image",
    "TextButton",
    "EditText",
    "CheckedTextView",
    "Switch",
    "PageIndicator",
    BLOCK,
)
BLOCK_CLASSES = ("TextButton", BLOCK)
VOTING_CLASSES = ("Icon", "Image")  # the confusion a column repairs: a glyph or a picture
KINDS = (VOTING_CLASSES, BLOCK_CLASSES)  # classes one column may mix; any other class stands alone
DIRECTIONS = ("vertical", "horizontal")
SAME_SIZE = 0.15
GRID_TRACK = 2  # a grid may show two rows (or columns) only
UNEVEN_STEPS = 2.5  # a feed's posts differ in length, but not by more than this
PAIR_TRACKS = 3  # two items alone show their likeness in this many parts (title, picture, ...)
BUTTON_HEIGHT = 0.14  # of the shorter side (56 dp): a block this tall is a button or a chip, not a card


def _transposed(box: Box) -> Box:
    return Box(box.y0, box.x0, box.y1, box.x1)


class _Item:
    """An element and its box in list coordinates: the list runs along y."""

    def __init__(self, element: Element, box: Box):
        self.element, self.box = element, box
        self.pos = box.center.y
        self.holder = ""  # the class of the smallest thing holding it (a card, a chip), if any


HOLDERS = ("TextButton", "EditText", "CheckedTextView", "Image", BLOCK)


def _find_holders(items: list[_Item]) -> None:
    for item in items:
        around = [
            o
            for o in items
            if o is not item and o.element.cls in HOLDERS and o.box.area > item.box.area and o.box.ioa(item.box) >= 0.8
        ]
        if around:
            item.holder = kind(min(around, key=lambda o: o.box.area).element.cls)


def _alike(track: _Track) -> bool:
    """The same part of every item sits in the same kind of thing: a title in each card, not a
    chip's label, a card's title and a tab's label that happen to line up."""
    holders = Counter(m.holder for m in track.members)
    return holders.most_common(1)[0][1] >= 2 / 3 * len(track.members)


@dataclass
class _Track:
    period: float
    members: list[_Item]

    @property
    def cls(self) -> str:
        return Counter(m.element.cls for m in self.members).most_common(1)[0][0]

    @property
    def size(self) -> tuple[float, float]:
        return median(m.box.width for m in self.members), median(m.box.height for m in self.members)

    @property
    def span(self) -> tuple[float, float]:
        return self.members[0].box.y0, self.members[-1].box.y1

    @property
    def cross(self) -> tuple[float, float]:
        return min(m.box.x0 for m in self.members), max(m.box.x1 for m in self.members)


def _close(a: float, b: float, share: float = SAME_SIZE) -> bool:
    return abs(a - b) <= share * max(a, b, 1e-9)


# ---------------------------------------------------------------- columns and tracks


def kind(cls: str) -> str:
    return next((k[0] for k in KINDS if cls in k), cls)


def _columns(items: list[_Item], unit: float, eps: float, min_items: int) -> list[list[_Item]]:
    """DBSCAN on (edge, height): elements of one kind sharing their left edge (top edge across the
    screen) and height, then their right (bottom) edge."""
    from sklearn.cluster import DBSCAN

    columns: list[list[_Item]] = []
    kinds: dict[str, list[_Item]] = {}
    for item in items:
        kinds.setdefault(kind(item.element.cls), []).append(item)
    for same in kinds.values():
        if len(same) < min_items:
            continue
        for edge in ("x0", "x1"):
            features = np.array([[getattr(i.box, edge) / unit, i.element.box.height / unit] for i in same])
            labels = DBSCAN(eps=eps, min_samples=min_items, algorithm="kd_tree").fit_predict(features)
            groups: dict[int, list[_Item]] = {}
            for item, label in zip(same, labels):
                if label >= 0:
                    groups.setdefault(int(label), []).append(item)
            columns.extend(sorted(g, key=lambda m: m.pos) for g in groups.values())
    return columns


def _chains(members: list[_Item], period: float, tol: float, min_items: int) -> list[list[_Item]]:
    """Greedy chains of members one period apart (members sorted by position)."""
    positions = [m.pos for m in members]
    used = [False] * len(members)
    chains = []
    for start in range(len(members)):
        if used[start]:
            continue
        chain = [start]
        while True:
            target = positions[chain[-1]] + period
            j = bisect_left(positions, target - tol)
            best = None
            while j < len(members) and positions[j] <= target + tol:
                if (
                    not used[j]
                    and j not in chain
                    and (best is None or abs(positions[j] - target) < abs(positions[best] - target))
                ):
                    best = j
                j += 1
            if best is None:
                break
            chain.append(best)
        if len(chain) >= min_items:
            for j in chain:
                used[j] = True
            chains.append([members[j] for j in chain])
    return chains


def _uniform_track(column: list[_Item], min_items: int) -> _Track | None:
    """Same-sized pictures or icons one under the other, at whatever gaps: one track."""
    if len(column) < min_items or any(m.element.cls == "Text" for m in column):
        return None
    w, h = median(m.box.width for m in column), median(m.box.height for m in column)
    if not all(_close(m.box.width, w) and _close(m.box.height, h) for m in column):
        return None
    if any(b.box.y0 < a.box.y1 for a, b in zip(column, column[1:])):
        return None
    steps = [b.pos - a.pos for a, b in zip(column, column[1:])]
    if max(steps) > UNEVEN_STEPS * min(steps):  # a search field's icon above a list, a tab bar's below
        return None
    return _Track(float(median(steps)), list(column))


def _tracks(
    column: list[_Item], unit: float, min_items: int, tol_share: float, horizontal: bool = False, both: bool = False
) -> list[_Track]:
    """The column's tracks. Along a row, labels are centred under their icons or start where their
    cards start: both are tried, and the better kept (`both`: both kept, for pairs to choose)."""
    uniform = _uniform_track(column, min_items)
    if uniform is not None:
        return [uniform]
    if not (horizontal and any(m.element.cls == "Text" for m in column)):
        return _periodic(column, unit, min_items, tol_share, horizontal)
    variants = []
    for start in (False, True):
        for m in column:
            m.pos = m.box.y0 if start else m.box.center.y
        found = _periodic(sorted(column, key=lambda m: m.pos), unit, min_items, tol_share, horizontal)
        variants.append((sum(len(t.members) for t in found), start, found))
    best = max(variants, key=lambda v: v[0])  # the first (centred) on a tie
    chosen = {id(m) for t in best[2] for m in t.members}
    for m in column:
        m.pos = m.box.y0 if best[1] and id(m) in chosen else m.box.center.y
    return [t for v in variants for t in v[2]] if both else best[2]


def _periodic(column: list[_Item], unit: float, min_items: int, tol_share: float, horizontal: bool) -> list[_Track]:
    tracks = []
    remaining = list(column)
    lines = not horizontal and any(m.element.cls == "Text" for m in column)
    while len(remaining) >= min_items:
        # items do not overlap, and a list of texts is sparser than the lines of a paragraph
        floor = (1.6 if lines else 1.0) * median(m.box.height for m in remaining)
        candidates = {
            round(remaining[j].pos - remaining[i].pos, 1)
            for i in range(len(remaining))
            for j in range(i + 1, min(i + 4, len(remaining)))
        }
        best = None
        for period in sorted(c for c in candidates if c >= floor):
            chains = _chains(remaining, period, tol_share * period + 0.008 * unit, min_items)
            covered = sum(len(c) for c in chains)
            # every other item (a multiple of the period) chains as well, more loosely: not better
            multiple = (
                best is not None
                and round(period / best[2]) >= 2
                and abs(period / best[2] - round(period / best[2])) <= tol_share
            )
            if covered and (best is None or covered > (1.25 if multiple else 1.0) * best[0]):
                best = (covered, chains, period)
        if best is None:
            break
        taken = {id(m) for chain in best[1] for m in chain}
        for chain in best[1]:
            tracks.append(_Track(best[2], chain))
        remaining = [m for m in remaining if id(m) not in taken]
    return tracks


# ---------------------------------------------------------------- lists and grids


def _copies(a: _Track, b: _Track) -> bool:
    """Two columns of a grid: the same kind and size of thing side by side (across the list, a
    row of a grid may be taller than the next, and texts are as wide as their words)."""
    (wa, ha), (wb, hb) = a.size, b.size
    (a0, a1), (b0, b1) = a.cross, b.cross
    wide = a.cls == "Text" or _close(wa, wb, 0.35)
    return a.cls == b.cls and wide and _close(ha, hb) and (a1 <= b0 or b1 <= a0)


def _bridged(a: _Track, b: _Track, items: list[_Item]) -> bool:
    """Something between two rows of a grid reaches from one of its columns into the other: these
    are rows of different things (story captions above a feed, a tab bar below it), not a grid."""
    (a0, a1), (b0, b1) = a.cross, b.cross
    left, right = min(a1, b1), max(a0, b0)
    for (x, y), (nx, ny) in zip(zip(a.members, b.members), zip(a.members[1:], b.members[1:])):
        top, bottom = max(x.box.y1, y.box.y1), min(nx.box.y0, ny.box.y0)
        if any(top <= i.pos <= bottom and i.box.x0 < left and i.box.x1 > right for i in items):
            return True
    return False


def _grid_columns(short: list[_Track], tol_share: float, items: list[_Item]) -> list[_Track]:
    """Of the short tracks, those that have a copy beside them at the same rows: a small grid."""

    def aligned(a: _Track, b: _Track) -> bool:  # the cheap tests first
        if not (
            _close(a.period, b.period, tol_share)
            and all(abs(x.pos - y.pos) <= 0.1 * a.period for x, y in zip(a.members, b.members))
        ):
            return False
        across = abs(a.cross[0] + a.cross[1] - b.cross[0] - b.cross[1]) / 2
        return a.period <= 2 * across and _copies(a, b) and not _bridged(a, b, items)

    return [t for t in short if any(o is not t and aligned(t, o) for o in short)]


def _same_list(group: list[_Track], track: _Track, tol_share: float, horizontal: bool) -> bool:
    first = group[0]
    (a0, a1), (b0, b1) = first.span, track.span
    times = round(track.period / first.period)
    every_other = (
        times >= 2
        and _close(times * first.period, track.period, tol_share)
        and a0 - first.period <= b0
        and b1 <= a1 + first.period
    )
    if not (_close(first.period, track.period, tol_share) or every_other):
        return False  # a track of every other item, within the list, belongs to it as well
    if min(a1, b1) - max(a0, b0) < 0.5 * min(a1 - a0, b1 - b0):
        return False
    if horizontal:  # a row of items is compact across: stacked picture and caption, or grid rows
        c0 = min(t.cross[0] for t in group)
        c1 = max(t.cross[1] for t in group)
        gap = max(track.cross[0] - c1, c0 - track.cross[1])
        return gap <= max(0.5 * first.period, 1.5 * first.size[0])
    return True


def _regular(track: _Track, heights_share: float = 0.1, steps_share: float = 0.06) -> bool:
    """Texts repeat strictly in a list: a column of texts that merely share their left edge
    (everything does) is not one."""
    heights = [m.element.box.height for m in track.members]  # of a line of text, across a row too
    steps = [b.pos - a.pos for a, b in zip(track.members, track.members[1:])]
    return (
        max(heights) - min(heights) <= heights_share * median(heights)
        and max(steps) - min(steps) <= steps_share * track.period
    )


def _lists(tracks: list[_Track], tol_share: float, horizontal: bool, min_items: int) -> list[list[_Track]]:
    groups: list[list[_Track]] = []
    placed: set[int] = set()
    for track in sorted(tracks, key=lambda t: -len(t.members)):
        if any(id(m) in placed for m in track.members):
            continue  # one element belongs to one track only
        if track.cls == "Text" and not _regular(track, 0.2, 0.15):
            continue
        home = next((g for g in groups if _same_list(g, track, tol_share, horizontal)), None)
        (home.append(track) if home is not None else groups.append([track]))
        placed.update(id(m) for m in track.members)
    return [
        g
        for g in groups
        if (len(g) > 1 or g[0].cls != "Text" or _regular(g[0])) and (len(g) > 1 or len(g[0].members) >= min_items)
    ]


def _pairs(short: list[_Track], placed: set[int], tol_share: float, horizontal: bool) -> list[list[_Track]]:
    """Lists of two items: two rows alike in at least PAIR_TRACKS parts of at least two kinds, each
    part one period from its copy (the rows of a list whose third item is off screen)."""
    candidates, seen = [], set()
    for track in short:
        members = frozenset(id(m) for m in track.members)
        key = (members, round(track.period))
        if len(track.members) == 2 and key not in seen and not members & placed:
            seen.add(key)
            candidates.append(track)
    groups: list[list[_Track]] = []
    for track in sorted(candidates, key=lambda t: -t.size[1]):
        mine = {id(m) for m in track.members}
        home = next(
            (
                g
                for g in groups
                if _same_list(g, track, tol_share, horizontal)
                and _same_rows(g, track)
                and not any(id(m) in mine for t in g for m in t.members)
            ),
            None,
        )
        (home.append(track) if home is not None else groups.append([track]))
    pairs, used = [], set()
    for group in sorted(groups, key=len, reverse=True):  # the likeliest first; an element is in one only
        group = [t for t in group if not any(id(m) in used for m in t.members)]
        if len(group) >= PAIR_TRACKS and len({kind(t.cls) for t in group}) >= 2:
            pairs.append(group)
            used.update(id(m) for t in group for m in t.members)
    return pairs


def _same_rows(group: list[_Track], track: _Track) -> bool:
    """The track's two members lie in the group's two rows, one after the other (and pictures
    beside the group's pictures, not across from them, are a further row of a grid)."""
    (c0, c1) = track.cross

    def further_row(t: _Track) -> bool:
        return (
            kind(t.cls) == kind(track.cls)
            and (t.cross[1] <= c0 or c1 <= t.cross[0])
            and _close(t.size[1], track.size[1])
            and all(abs(a.pos - b.pos) <= 0.1 * t.period for a, b in zip(t.members, track.members))
        )

    if track.cls in VOTING_CLASSES + BLOCK_CLASSES and any(further_row(t) for t in group):
        return False
    rows = [Box.union_all(t.members[k].box for t in group) for k in (0, 1)]
    first, second = (m.box for m in track.members)
    return (
        first.y0 < rows[0].y1
        and rows[0].y0 < first.y1
        and second.y0 < rows[1].y1
        and rows[1].y0 < second.y1
        and max(rows[0].y1, first.y1) <= min(rows[1].y0, second.y0)
    )


def _extended(track: _Track, free: list[_Item], reach: float) -> None:
    """A list's first or last item cut by the edge of its view: the part of this track it shows,
    aligned with the track, one period before its first member (bottoms aligned) or after its last
    (tops aligned), no bigger than the others."""
    w, h = track.size
    known = {id(m) for m in track.members}
    tol = 0.12 * track.period + reach

    def fits(item: _Item) -> bool:
        b, ref = item.box, track.members[0].box
        return (
            id(item) not in known
            and kind(item.element.cls) == kind(track.cls)
            and b.height <= (1 + SAME_SIZE) * h
            and b.width <= (1 + SAME_SIZE) * w
            and (abs(b.x0 - ref.x0) <= reach or abs(b.x1 - ref.x1) <= reach)
        )

    first, last = track.members[0].box, track.members[-1].box
    before = [i for i in free if fits(i) and abs(i.box.y1 - (first.y1 - track.period)) <= tol]
    after = [i for i in free if fits(i) and abs(i.box.y0 - (last.y0 + track.period)) <= tol]
    if before:
        track.members.insert(0, min(before, key=lambda i: abs(i.box.y1 - (first.y1 - track.period))))
    if after:
        track.members.append(min(after, key=lambda i: abs(i.box.y0 - (last.y0 + track.period))))


def _vote(track: _Track) -> None:
    counts = Counter(m.element.cls for m in track.members if m.element.cls in VOTING_CLASSES)
    if not counts:
        return
    cls, count = counts.most_common(1)[0]
    if count >= 0.6 * len(track.members):
        for m in track.members:
            if m.element.cls in VOTING_CLASSES:
                m.element.cls = cls


def _gap(a: Box, b: Box, along_only: bool) -> float:
    """Distance between two boxes (0 when they overlap), along the list or in the plane."""
    dy = max(0.0, a.y0 - b.y1, b.y0 - a.y1)
    if along_only:
        return dy
    dx = max(0.0, a.x0 - b.x1, b.x0 - a.x1)
    return (dx * dx + dy * dy) ** 0.5


def _grouped(
    seeds: list[_Item], tracked: list[_Item], items: list[_Item], grid: bool, horizontal: bool
) -> list[list[_Item]]:
    """Each seed with its elements: first the other tracks' members, then whatever else lies in
    the list's extent, each joining the nearest seed (along the list; in the plane for a grid)."""
    groups = [[s] for s in seeds]
    bands = [s.box for s in seeds]

    def join(item: _Item) -> None:
        k = min(range(len(seeds)), key=lambda i: (_gap(bands[i], item.box, not grid), abs(seeds[i].pos - item.pos)))
        groups[k].append(item)
        bands[k] = bands[k].union(item.box)

    seeded = Box.union_all(s.box for s in seeds)
    for item in tracked:  # a grid's cells hold what lies among them, a list's rows all its tracks
        if not grid or seeded.contains(item.box.center):
            join(item)
    members = [m for g in groups for m in g]
    extent = Box.union_all(m.box for m in members)
    lead = 0.25 * median(s.box.height for s in seeds)
    lead_across = 0.25 * median(s.box.width for s in seeds)
    tallest = max(Box.union_all(m.box for m in g).height for g in groups)
    across = grid or horizontal
    cards = [s.box for s in seeds if s.element.cls in BLOCK_CLASSES]
    known = {id(m) for m in members}
    for item in items:
        box = item.box
        if id(item) in known or box.height > 1.5 * tallest:
            continue
        if len(cards) == len(seeds) and not any(c.ioa(box) >= 0.8 for c in cards):
            continue  # the items are cards: what is not in one is not in the list
        if box.y0 < extent.y0 - lead or box.center.y > extent.y1:
            continue
        if across and not (extent.x0 - lead_across <= box.center.x <= extent.x1 + lead_across):
            continue
        join(item)
    return groups


def _tiled(bands: list[Box]) -> list[Box]:
    """Items of a list span its width and meet halfway across the gaps between them."""
    order = sorted(range(len(bands)), key=lambda i: bands[i].y0)
    x0, x1 = min(b.x0 for b in bands), max(b.x1 for b in bands)
    gaps = [max(0.0, bands[b].y0 - bands[a].y1) for a, b in zip(order, order[1:])]
    edge = median(gaps) / 2 if gaps else 0.0
    boxes: list[Box] = [bands[0]] * len(bands)
    for k, i in enumerate(order):
        top = bands[i].y0 - (gaps[k - 1] / 2 if k > 0 else edge)
        bottom = bands[i].y1 + (gaps[k] / 2 if k < len(gaps) else edge)
        boxes[i] = Box(x0, top, x1, bottom)
    return boxes


@dataclass
class _Found:
    items: list[Box]  # in list coordinates
    members: list[_Item]
    blocks: list[Element]  # widgets that turned out to be the items (cards, grid cells)
    exact: bool = False  # the items are these boxes (cells, cards), not rows to widen


def _spill(copies: list[_Track], others: list[_Track]) -> bool:
    """What lies beside the copies reaches across the middle between two of them: a row holding a
    leading and a trailing icon, not a grid of icons."""
    centres = sorted((t.cross[0] + t.cross[1]) / 2 for t in copies)
    middles = [(a + b) / 2 for a, b in zip(centres, centres[1:])]
    return any(m.box.x0 < x < m.box.x1 for t in others for m in t.members for x in middles)


def _with_missed_rows(seeds: list[_Item], others: list[_Track], period: float) -> list[_Item]:
    """Repair: a row whose seed the detector missed (or named otherwise) but whose other tracks
    are there is a row; its member of the longest such track seeds it."""
    seeds = list(seeds)
    for track in sorted(others, key=lambda t: -len(t.members)):

        def nearest(m: _Item) -> float:
            return min((m.pos - s.pos for s in seeds), key=abs)  # noqa: B023 (used in this iteration)

        offsets = [o for o in map(nearest, track.members) if abs(o) <= 0.4 * period]
        if not offsets:
            continue
        offset = median(offsets)
        seeds += [m for m in track.members if abs(nearest(m) - offset) > 0.5 * period]
    return sorted(seeds, key=lambda m: (m.pos, m.box.x0))


def _cut_ends(groups: list[list[_Item]], items: list[_Item], period: float, reach: float) -> None:
    """Rows of a list cut by the edge of its view (a bar, the keyboard) after its last row or before
    its first: a part lining up with the same part of the row next to it (a title under the titles)
    within half a period is one more row."""
    known = {id(m) for g in groups for m in g}
    free = [i for i in items if id(i) not in known]
    for end in (len(groups) - 1, 0):
        row = groups[end]
        band = Box.union_all(m.box for m in row)

        def partner(item: _Item) -> bool:
            return any(
                kind(m.element.cls) == kind(item.element.cls)
                and abs(m.box.x0 - item.box.x0) <= reach
                and item.box.height <= (1 + SAME_SIZE) * m.box.height
                for m in row  # noqa: B023 (used in this iteration)
            )

        if end:
            near = [i for i in free if band.y1 <= i.box.y0 <= band.y1 + 0.5 * period and partner(i)]
        else:
            near = [i for i in free if band.y0 - 0.5 * period <= i.box.y1 <= band.y0 and partner(i)]
        if near:
            cut = min(near, key=lambda i: abs(i.pos - band.center.y))
            (groups.append([cut]) if end else groups.insert(0, [cut]))
            free.remove(cut)


def _cut_row(groups: list[list[_Item]], items: list[_Item], reach: float) -> list[_Item]:
    """Under a row of items (across the screen), a second row cut by the edge of the view: a copy
    of each item's picture or card right under it, as wide and no taller, makes a grid (the
    cells show only their tops). Coordinates are the list's: across the screen runs along y."""
    known = {id(m) for g in groups for m in g}
    below = []
    for group in groups:
        seed = group[0].box
        if kind(group[0].element.cls) not in (kind("Image"), kind(BLOCK)):
            return []
        cell = next(
            (
                i
                for i in items
                if id(i) not in known
                and kind(i.element.cls) == kind(group[0].element.cls)
                and abs(i.box.y0 - seed.y0) <= reach
                and abs(i.box.y1 - seed.y1) <= reach
                and seed.x1 <= i.box.x0 <= seed.x1 + 0.5 * seed.width
                and i.box.width <= (1 + SAME_SIZE) * seed.width
            ),
            None,
        )
        if cell is None:
            return []
        below.append(cell)
    return below


def _layout(group: list[_Track], items: list[_Item], horizontal: bool, unit: float, reach: float) -> _Found:
    in_tracks = {id(m) for t in group for m in t.members}
    for track in group:
        _extended(track, [i for i in items if id(i) not in in_tracks], reach)
        in_tracks.update(id(m) for m in track.members)
        _vote(track)

    def gridded(track: _Track) -> bool:  # a column of pictures or cards with a copy beside it
        return track.cls != "Text" and any(o is not track and _copies(track, o) for o in group)

    anchor = max(group, key=lambda t: (gridded(t), len(t.members), t.size[1]))
    copies = [t for t in group if t is anchor or _copies(anchor, t)]
    others = [t for t in group if not any(t is c for c in copies)]
    if len(copies) > 1 and _spill(copies, others):
        copies, others = [anchor], [t for t in group if t is not anchor]
    grid = len(copies) > 1
    seeds = sorted((m for t in copies for m in t.members), key=lambda m: (m.pos, m.box.x0))
    if not grid:
        seeds = _with_missed_rows(seeds, others, anchor.period)
    known = {id(m) for m in seeds}
    tracked = [m for t in others for m in t.members if id(m) not in known]
    below = _cut_row([[m] for m in seeds], items, reach) if horizontal and not grid else []
    cut = {id(b) for b in below}
    groups = _grouped(seeds, tracked, [i for i in items if id(i) not in cut], grid, horizontal)
    if not grid:
        _cut_ends(groups, items, anchor.period, reach)
    members = [m for g in groups for m in g]
    cards = anchor.cls in BLOCK_CLASSES and all(
        len(g) > 1
        and g[0].box.area >= 0.8 * Box.union_all(m.box for m in g).area
        and g[0].element.box.height > BUTTON_HEIGHT * unit
        for g in groups
    )  # chips stay buttons
    if cards and (grid or anchor.cls == BLOCK):  # the blocks are the items; what they hold stands inside
        return _Found([g[0].box for g in groups], members, [g[0].element for g in groups], exact=True)
    if not grid:
        rows = _tiled([Box.union_all(m.box for m in g) for g in groups])
        members += below
        return _Found(rows + [b.box for b in below], members, [])
    return _Found([Box.union_all(m.box for m in g) for g in groups], members, [], exact=True)


def find_lists(
    elements: list[Element], size: tuple[int, int], direction: str, eps: float, min_items: int, tol_share: float
) -> tuple[list[Element], set[int], list[Element]]:
    """(List elements holding their ListItems as children, ids() of the members, absorbed blocks)."""
    unit = float(min(size))
    flip = direction == "horizontal"
    items = [_Item(e, _transposed(e.box) if flip else e.box) for e in elements]
    _find_holders(items)
    tracks = [
        t
        for column in _columns(items, unit, eps, min_items)
        for t in _tracks(column, unit, min_items, tol_share, flip)
        if _alike(t)
    ]
    if min_items > GRID_TRACK:  # short columns count only as the columns of a grid
        short = [
            t
            for column in _columns(items, unit, eps, GRID_TRACK)
            for t in _tracks(column, unit, GRID_TRACK, tol_share, flip, both=True)
            if len(t.members) < min_items and _alike(t)
        ]
        tracks += _grid_columns(short, tol_share, items)
    else:
        short = []
    groups = sorted(_lists(tracks, tol_share, flip, min_items), key=lambda g: -sum(len(t.members) for t in g))
    lists, members, blocks = [], set(), []
    taken: set[int] = set()

    def lay_out(group: list[_Track]) -> None:
        free = [i for i in items if id(i) not in taken]
        found = _layout(group, free, flip, unit, eps * unit)
        taken.update(id(m) for m in found.members)
        if flip:
            boxes = [_transposed(b) for b in found.items]
        elif found.exact:
            boxes = found.items
        else:  # rows of a vertical list span the screen, as list views do
            boxes = [Box(0.0, b.y0, float(size[0]), b.y1) for b in found.items]
        children = [Element(0, "ListItem", box, source="dbscan") for box in boxes]
        lists.append(Element(0, "List", Box.union_all(boxes), source="dbscan", children=children))
        members.update(id(m.element) for m in found.members)
        blocks.extend(found.blocks)

    for group in groups:
        group = [t for t in group if not any(id(m) in taken for m in t.members)]  # a list took them
        if group and (len(group) > 1 or len(group[0].members) >= min_items):
            lay_out(group)
    for group in _pairs(short, taken, tol_share, flip):  # what the longer lists left
        lay_out(group)
    return lists, members, blocks


def _without_laid_on_icons(candidates: list[Element]) -> list[Element]:
    """An icon laid on a picture (a product photo's heart) belongs to the picture's item: the
    pictures make the list, the icons on them make none of their own."""
    pictures = [e.box for e in candidates if e.cls == "Image"]
    return [
        e
        for e in candidates
        if e.cls != "Icon" or not any(p.area > 4 * e.box.area and p.ioa(e.box) >= 0.95 for p in pictures)
    ]


class DbscanClusterer:
    def __init__(
        self,
        eps: float = 0.02,
        min_items: int = 3,
        period_tolerance: float = 0.12,
        directions: list[str] = ("vertical", "horizontal"),
    ):
        unknown = [d for d in directions if d not in DIRECTIONS]
        if unknown:
            raise PluginError(f"clusterer 'dbscan': unknown direction {unknown[0]!r}; use vertical, horizontal")
        if min_items < 2:
            raise PluginError(f"clusterer 'dbscan': min_items must be at least 2, got {min_items}")
        self.eps, self.min_items, self.tol = eps, min_items, period_tolerance
        self.directions = list(directions)

    def group(self, elements: list[Element], size: tuple[int, int]) -> list[Element]:
        candidates = _without_laid_on_icons([e for e in elements if e.cls in LIST_MEMBER_CLASSES])
        containers: list[Element] = []
        absorbed: set[int] = set()
        for direction in self.directions:
            lists, members, blocks = find_lists(candidates, size, direction, self.eps, self.min_items, self.tol)
            containers.extend(lists)
            absorbed.update(id(b) for b in blocks)
            candidates = [e for e in candidates if id(e) not in members]
        containers.extend(lone_items(candidates, size))
        flat = [c for lst in containers for c in (lst, *lst.children)]
        for container in flat:
            container.children = []
        return [e for e in elements if id(e) not in absorbed] + flat


class NoClusterer:
    def group(self, elements: list[Element], size: tuple[int, int]) -> list[Element]:
        return elements


@hookimpl
def register_clusterers(register):
    register("dbscan", DbscanClusterer)
    register("none", NoClusterer)
