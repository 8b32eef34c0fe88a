"""Generated lists and grids of records (mail, contacts, songs, files, places, articles, recipes,
products, photos, apps), with the tasks they allow: ordinal, named, trailing icon, long press, scroll."""

from __future__ import annotations

from . import content as C
from .builder import Candidate, ScreenBuilder, people


def _list_records(b: ScreenBuilder, kind: str, n: int) -> tuple[list[dict], dict, tuple]:
    """Records, the item template, and (noun, trailing icon, trailing desc, trailing verb)."""
    rng = b.rng
    times = ["9:41", "8:15", "Yesterday", "Mon", "Sun", "12 May", "3 May", "28 Apr"]
    if kind == "mail":
        names = people(b, n)
        records = [
            {"title": names[i], "subtitle": rng.choice(C.SUBJECTS), "meta": times[i % len(times)]} for i in range(n)
        ]
        return records, {"avatar": "avatar:{item.title}"}, ("email", "star_border", "Star", "Star")
    if kind == "contact":
        names = sorted(people(b, n))
        records = [{"title": nm, "subtitle": f"+1 555 01{rng.randint(10, 99)}"} for nm in names]
        return records, {"avatar": "avatar:{item.title}"}, ("contact", "call", "Call", "Call")
    if kind == "song":
        titles = b.pick(C.SONGS, n)
        records = [
            {
                "title": t,
                "subtitle": rng.choice(C.ARTISTS),
                "meta": f"{rng.randint(2, 5)}:{rng.randint(10, 59)}",
                "image": f"art:{t}",
            }
            for t in titles
        ]
        return records, {"image": "{item.image}"}, ("song", "download", "Download", "Download")
    if kind == "file":
        titles = b.pick(C.FILES, n)
        icons = {
            "pdf": "picture_as_pdf",
            "zip": "folder_zip",
            "jpg": "image",
            "png": "image",
            "mp4": "movie",
            "xlsx": "table_chart",
            "pptx": "slideshow",
            "m3u": "audio_file",
            "txt": "text_snippet",
        }
        records = [
            {
                "title": t,
                "subtitle": f"{rng.randint(1, 90) / 10} MB · {rng.choice(times)}",
                "icon": icons.get(t.rsplit(".", 1)[-1], "description"),
            }
            for t in titles
        ]
        return records, {"icon": "{item.icon}"}, ("file", "delete_outline", "Delete", "Delete")
    if kind == "place":
        titles = b.pick(C.PLACES, n)
        records = [
            {
                "title": t,
                "subtitle": f"{rng.randint(2, 40) / 10} km · Open until {rng.randint(17, 23)}:00",
                "meta": f"{rng.randint(36, 50) / 10} stars",
            }
            for t in titles
        ]
        return records, {"icon": "place"}, ("place", "directions", "Directions", "Get directions to")
    if kind == "article":
        titles = b.pick(C.ARTICLES, n)
        records = [
            {
                "title": t,
                "subtitle": f"{rng.choice(['Daily Post', 'Metro', 'The Review', 'Science Now'])}"
                f" · {rng.randint(3, 15)} min read",
                "image": f"photo:{t}",
            }
            for t in titles
        ]
        return records, {"image": "{item.image}"}, ("article", "bookmark_border", "Bookmark", "Bookmark")
    titles = b.pick(C.RECIPES, n)
    records = [
        {
            "title": t,
            "subtitle": f"{rng.randint(10, 60)} min · {rng.choice(['Easy', 'Medium', 'Hard'])}",
            "image": f"food:{t}",
        }
        for t in titles
    ]
    return records, {"image": "{item.image}"}, ("recipe", "favorite_border", "Favourite", "Save")


LIST_KINDS = ("mail", "contact", "song", "file", "place", "article", "recipe")


def list_section(b: ScreenBuilder, long: bool = False) -> None:
    rng = b.rng
    kind = rng.choice(LIST_KINDS)
    n = rng.randint(12, 16) if long else rng.randint(4, 6)
    records, leading, (noun, t_icon, t_desc, t_verb) = _list_records(b, kind, n)
    n = len(records)
    b.suggest_titles(*C.LIST_TITLES[kind])
    lid = b.name("list")
    marked = f"marked_{lid}"
    b.state[marked] = []
    for i, r in enumerate(records):
        r["id"] = f"{lid}_{i}"
    style = "media" if "image" in leading and rng.random() < 0.7 else "plain"
    item = {**leading, "title": "{item.title}", "subtitle": "{item.subtitle}"}
    has_trailing = rng.random() < 0.75
    if any("meta" in r for r in records) and not has_trailing:
        item["meta"] = "{item.meta}"
    if has_trailing:
        item["trailing"] = {"icon": t_icon, "desc": t_desc, "on_tap": [{"toggle_in": {marked: "{item.id}"}}]}
    if rng.random() < 0.5:
        b.body.append(
            {"type": "text", "text": rng.choice([f"{noun.title()}s", "Recent", "All", "Suggested"]), "style": "title"}
        )
    b.data[f"{lid}_items"] = records
    b.body.append(
        {
            "type": "list",
            "id": lid,
            "items": f"{lid}_items",
            "style": style,
            "divider": rng.random() < 0.6,
            "item": item,
            "on_tap": [{"set": {"opened": "item.id"}}],
            "on_long_press": [{"set": {"selected": "item.id"}}],
        }
    )
    visible = min(3, n - 1)
    i = rng.randint(0, visible)
    b.add(
        Candidate(
            "ordinal",
            f"Open the {C.ORDINALS[i]} {noun} in the list",
            f"opened == '{records[i]['id']}'",
            [{"tap": {"list": lid, "index": i}}],
            ["list", "ordinal"],
        )
    )
    j = rng.randint(0, visible)
    b.add(
        Candidate(
            "named",
            f'Open the {noun} "{records[j]["title"]}"',
            f"opened == '{records[j]['id']}'",
            [{"tap": {"list": lid, "has_text": records[j]["title"]}}],
            ["list"],
        )
    )
    k = rng.randint(0, visible)
    b.add(
        Candidate(
            "long_press",
            f'Select the {noun} "{records[k]["title"]}" (press and hold it)',
            f"selected == '{records[k]['id']}'",
            [{"long_press": {"list": lid, "has_text": records[k]["title"]}}],
            ["list", "long_press"],
        )
    )
    if has_trailing:
        m = rng.randint(0, visible)
        b.add(
            Candidate(
                "trailing",
                f"{t_verb} the {C.ORDINALS[m]} {noun}",
                f"'{records[m]['id']}' in {marked}",
                [{"tap": {"desc": t_desc, "within": {"list": lid, "index": m}}}],
                ["icon", "list", "ordinal"],
            )
        )
    if long:
        z = rng.randint(n - 4, n - 1)
        target = {"list": lid, "has_text": records[z]["title"]}
        b.add(
            Candidate(
                "scroll",
                f'Open the {noun} "{records[z]["title"]}"',
                f"opened == '{records[z]['id']}'",
                [{"tap": target}],
                ["list", "scroll"],
                reveal=target,
            )
        )


def grid_section(b: ScreenBuilder) -> None:
    rng = b.rng
    gid = b.name("grid")
    marked = f"marked_{gid}"
    b.state[marked] = []
    kind = rng.choice(["product", "photo", "app"])
    columns = {"product": 2, "photo": rng.choice([2, 3]), "app": rng.choice([3, 4])}[kind]
    n = columns * rng.randint(2, 3)
    if kind == "product":
        chosen = b.pick(C.PRODUCTS, n)
        records = [{"title": t, "subtitle": f"${p:.2f}", "image": img} for t, img, p in chosen]
        item = {
            "image": "{item.image}",
            "title": "{item.title}",
            "subtitle": "{item.subtitle}",
            "trailing": {
                "icon": "favorite_border",
                "desc": "Favourite",
                "on_tap": [{"toggle_in": {marked: "{item.id}"}}],
            },
        }
        noun = "product"
    elif kind == "photo":
        chosen = b.pick(C.PHOTOS, n)
        records = [{"title": t, "image": f"photo:{t}"} for t in chosen]
        item = {"image": "{item.image}", "title": "{item.title}"}
        noun = "photo"
    else:
        chosen = b.pick(C.APPS, n)
        records = [{"title": t, "image": f"logo:{t}"} for t in chosen]
        item = {"image": "{item.image}", "title": "{item.title}"}
        noun = "app"
    for i, r in enumerate(records):
        r["id"] = f"{gid}_{i}"
    b.suggest_titles(*C.GRID_TITLES[kind])
    b.data[f"{gid}_items"] = records
    b.body.append(
        {
            "type": "grid",
            "id": gid,
            "columns": columns,
            "items": f"{gid}_items",
            "item": item,
            "on_tap": [{"set": {"opened": "item.id"}}],
            "on_long_press": [{"set": {"selected": "item.id"}}],
        }
    )
    i = rng.randint(0, min(len(records) - 1, columns + 1))
    b.add(
        Candidate(
            "ordinal",
            f"Open the {C.ORDINALS[i]} {noun} in the grid",
            f"opened == '{records[i]['id']}'",
            [{"tap": {"list": gid, "index": i}}],
            ["list", "ordinal"],
        )
    )
    j = rng.randint(0, min(len(records) - 1, columns + 1))
    b.add(
        Candidate(
            "named",
            f'Open the {noun} "{records[j]["title"]}"',
            f"opened == '{records[j]['id']}'",
            [{"tap": {"list": gid, "has_text": records[j]["title"]}}],
            ["list"],
        )
    )
    if kind == "product":
        k = rng.randint(0, columns - 1)
        b.add(
            Candidate(
                "trailing",
                f"Add the {C.ORDINALS[k]} product to your favourites",
                f"'{records[k]['id']}' in {marked}",
                [{"tap": {"desc": "Favourite", "within": {"list": gid, "index": k}}}],
                ["icon", "list", "ordinal"],
            )
        )
