"""weights/TRAINING.md, written from the run's own report so that it never says more than was reached."""

from __future__ import annotations

ROWS = {
    "at_nodes": "Icon nodes, at the node's box",
    "at_detections": "`uied` boxes on a glyph",
    "not_icons": '`uied` "icons" on no glyph',
}


def _row(title: str, scores: dict) -> str:
    right = f"{scores['labelled_right']:.3f}" if scores["labelled"] else "-"
    return f"| {title} | {scores['count']} | {scores['top1']:.3f} | {scores['labelled']:.3f} | {right} |"


def _open_set_notes(report: dict) -> str:
    if "confidence" not in report:
        return ""
    tuned, counts = report["at_confidence"], report["samples"]
    rows = "\n".join(_row(ROWS[part], tuned[part]) for part in ROWS)
    tuning = tuned["tuning_family"]
    return f"""
## Saying nothing when unsure

- {counts.get("drawn_not_an_icon", 0)} of the drawn crops are glyphs of other icon families (Remix, Codicons,
  Elusive from the qtawesome package; `rejects.py`, `meanings.py`) that mean none of the glyphs above: they
  learn `""`, and those that do mean one (Remix's search-line, Codicons' settings-gear) learn that glyph.
- The labeller's confidence, {report["confidence"]}, is the least one that keeps wrong labels at or under
  {report["target_wrong"]:.0%} of the {tuning["count"]} crops of the tuning family ({report["tuning_family"]},
  drawn on training themes): there it labels {tuning["wrong_rate"]:.1%} wrong and names
  {tuning["right_rate"]:.1%} of the {tuning["answerable"]} that mean a known glyph. Font Awesome, the family
  `benchmarks/icons.py` reports, is never trained or tuned on.

At that confidence, on the held-out crops above:

| held-out crops | count | top-1 | given a label (confidence {report["confidence"]}) | right when labelled |
|---|---|---|---|---|
{rows}
"""


def training_notes(report: dict) -> str:
    best, counts = report["best"], report["samples"]
    glyphs = len(report["classes"]) - 1
    confusions = "\n".join(f"- {line}" for line in report["confusions"]) or "- none"
    rows = "\n".join(_row(ROWS[part], best[part]) for part in ROWS)
    alike = ", ".join(f"{alias} as {name}" for alias, name in report["drawn_alike"].items()) or "none"
    return f"""# The `classifier` icon labeller: how these weights were made

Retrain (torch, CPU, one thread; {report["train_minutes"]} minutes here):

    pip install -e .[train]
    {report["command"]}

## Data

- {glyphs} glyph classes, every Material Icons name the ten apps (`periguru/sim/data/apps/*.yaml`) and the
  generated screens use, plus the toolbar's back and drawer glyphs and a search field's magnifier,
  and one class `""` for boxes a detector calls icons that show none of them (labels.json, last).
  Names whose glyphs are drawn exactly alike are learnt as one: {alike}.
- {counts["drawn"]} crops drawn by the phone's painter ({counts["drawn"] // glyphs} of each glyph):
  theme colours (and some random ones) of the training themes, 18 to 100 px, sometimes on a filled
  container or under a badge, cut out by a detector-like box (the glyph's square or its ink's, shifted
  and scaled a little).
- {counts["screen_crops"]} crops from {counts["screens"]} phone screens in training themes (half the apps'
  screens, opened, scrolled, tapped into; half generated screens): every visible Icon node by its
  ground-truth glyph (`Node.icon`) at its box and at detector-like boxes, and what the `uied` detector
  calls an icon there, by the glyph it covers or as not an icon ({counts["screen_not_an_icon"]} of those).
- Input: `preprocess.icon_input`, the box plus a margin as a {report["side"]}x{report["side"]} map of colour
  distance from the border's median colour (so the polarity of the theme does not matter).

Never trained on the held-out themes (`periguru.evaluation.held_out.HELD_OUT_THEMES`).

## Reached (epoch {best["epoch"]} of {report["epochs"]}, chosen on held-out themes)

Held out: the Icon nodes of the ten apps' screens and of {counts["held_out_generated_screens"]} generated screens in the
held-out themes, and what `uied` calls icons there (on a glyph, or on none: those should stay unlabelled).

| held-out crops | count | top-1 | given a label (confidence 0.5) | right when labelled |
|---|---|---|---|---|
{rows}

Network: `train/model.py` (widths {report["widths"]}, {report["parameters"]} parameters), ONNX
{report["onnx_bytes"] // 1024} KB, seed {report["seed"]}, torch {report["torch"]}. Most common mistakes on all
held-out crops:

{confusions}
{_open_set_notes(report)}"""
