"""The shipped `classifier` on a glyph family it never trained on (Font Awesome 5 Free, from the
qtawesome package): on a fixed sample it gives at most 5 % wrong labels (most of that family means
nothing it knows: "no label" is the right answer), while the glyphs it was trained on, drawn in
held-out themes, keep their names. Also the answer key, the families and the meanings the trainer
learns from."""

import importlib.util

import numpy as np
import pytest

from periguru.errors import PeriguruError
from periguru.perception.icons import WEIGHTS, IconClassifier

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("qtawesome") is None, reason="the icon families come with the [train] extra (qtawesome)"
)
HELD_OUT_WRONG_AT_MOST = 0.05


@pytest.fixture(scope="module")
def classifier():
    return IconClassifier()


@pytest.fixture(scope="module")
def glyph_names(classifier):
    return [c.glyph for c in classifier.classes]


def held_out_theme_styles():
    from periguru.evaluation.held_out import HELD_OUT_THEMES
    from periguru.sim.render.themes import parse_theme

    return [parse_theme(t) for t in HELD_OUT_THEMES]


@pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
def test_the_held_out_family_gets_at_most_5_percent_wrong_labels(classifier, glyph_names):
    from periguru.training.icons.answer_key import answer_key
    from periguru.training.icons.families import MEASURED_FAMILY, family_glyphs
    from periguru.training.icons.family_crops import family_samples
    from periguru.training.icons.open_set import open_set_scores

    key = answer_key(MEASURED_FAMILY, {g for g in glyph_names if g})
    glyphs = list(family_glyphs(MEASURED_FAMILY))
    crops = family_samples(glyphs, 1, 11, classifier.side, held_out_theme_styles())
    labels = [glyph_names[k] if k is not None else "" for k in classifier.choose(crops / 255.0)]
    scores = open_set_scores(labels, [key.accepted(g) for g in glyphs])
    wrong = [(g.name, label) for g, label in zip(glyphs, labels) if label and label not in key.accepted(g)]
    assert scores["count"] == len(glyphs) > 1100 and scores["answerable"] > 150
    assert scores["wrong_rate"] <= HELD_OUT_WRONG_AT_MOST, wrong[:20]
    assert scores["right_rate"] > 0.1  # it still names some of what it knows


@pytest.mark.skipif(not WEIGHTS.is_file(), reason="no trained model shipped")
def test_the_trained_glyphs_drawn_in_held_out_themes_keep_their_names(classifier, glyph_names):
    from periguru.training.icons.glyphs import glyph_samples

    names = [g for g in glyph_names if g]
    crops, truth = glyph_samples(names, 2, 5, classifier.side, held_out_theme_styles())
    chosen = classifier.choose(crops / 255.0)
    right = np.mean([k == t for k, t in zip(chosen, truth)])
    wrong = np.mean([k is not None and k != t for k, t in zip(chosen, truth)])
    assert right >= 0.9 and wrong <= 0.02, (right, wrong)


def test_the_answer_key_names_real_glyphs_and_labels_the_labeller_knows(glyph_names):
    from periguru.training.icons.answer_key import answer_key
    from periguru.training.icons.families import MEASURED_FAMILY, base_name, family_glyphs

    key = answer_key(MEASURED_FAMILY, {g for g in glyph_names if g})
    glyphs = family_glyphs(MEASURED_FAMILY)
    names = {g.name for g in glyphs} | {base_name(g) for g in glyphs}
    assert set(key.right) <= names
    by_name = {g.name: g for g in glyphs}
    assert key.accepted(by_name["solid/search"]) == {"search"}
    assert key.accepted(by_name["regular/heart"]) == {"favorite", "favorite_border"}
    assert key.accepted(by_name["regular/circle"]) == {"radio_button_unchecked"}
    assert key.accepted(by_name["solid/circle"]) == set()
    assert key.accepted(by_name["solid/hamburger"]) == set()  # a burger, not the menu
    with pytest.raises(PeriguruError, match="names glyphs the labeller does not know: .*favorite"):
        answer_key(MEASURED_FAMILY, {"search"})


def test_the_measured_family_is_never_learnt_from_nor_tuned_on():
    from periguru.training.icons.families import MEASURED_FAMILY, NEVER_TRAINED, REJECT_FAMILIES, TUNING_FAMILY

    assert MEASURED_FAMILY in NEVER_TRAINED
    assert not set(NEVER_TRAINED) & {*REJECT_FAMILIES, TUNING_FAMILY}


def test_other_families_glyphs_mean_a_learnt_glyph_nothing_or_stay_out():
    from periguru.training.icons.families import FamilyGlyph
    from periguru.training.icons.meanings import NO_LABEL, accepted, meaning

    def glyph(name):
        return FamilyGlyph("remix", name, "", "")

    assert meaning(glyph("search-line")) == "search"
    assert meaning(glyph("heart-fill")) == "favorite" and meaning(glyph("heart-line")) == "favorite_border"
    assert accepted(glyph("heart-line")) == {"favorite", "favorite_border"}
    assert meaning(glyph("more-2-fill")) == "more_vert" and meaning(glyph("more-fill")) == "more_horiz"
    assert meaning(glyph("rocket-line")) == NO_LABEL and accepted(glyph("rocket-line")) == set()
    assert meaning(glyph("home-5-line")) is None  # a numbered variant not listed: neither


def test_a_family_glyph_is_drawn_centred_like_a_material_glyph():
    from periguru.training.icons.families import family_glyphs
    from periguru.training.icons.family_crops import INK_SHARE, glyph_mask

    search = next(g for g in family_glyphs("fontawesome5") if g.name == "solid/search")
    mask = np.asarray(glyph_mask(search, 48)) > 127
    ys, xs = np.nonzero(mask)
    assert abs(max(xs.max() - xs.min(), ys.max() - ys.min()) + 1 - INK_SHARE * 48) <= 2
    assert abs((xs.min() + xs.max()) / 2 - 23.5) <= 1.5 and abs((ys.min() + ys.max()) / 2 - 23.5) <= 1.5


def test_an_unknown_family_is_refused_with_the_known_ones():
    from periguru.training.icons.families import family_glyphs

    with pytest.raises(PeriguruError, match="known: fontawesome5, phosphor"):
        family_glyphs("wingdings")
