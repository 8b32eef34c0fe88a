"""Retriever `knn`: the solved tasks nearest to the instruction, by TF-IDF (words and character
n-grams, so that "photos" finds "photo") and cosine distance, searched with scikit-learn."""

from __future__ import annotations

import re

import numpy as np

from .. import hookimpl
from ..errors import PeriguruError
from ..stages import Example
from .case_db import Case, built_in_path, load_cases
from .task_cases import cases_from_task_suites


def _normal(text: str) -> str:
    return re.sub(r"\s+", " ", text.casefold()).strip()


class KnnRetriever:
    """`cases`: YAML case database(s), comma-separated ("" = the built-in one, plus the solved
    tasks of the simulated phone's suites when `include_task_suites`); `k` examples at most, each
    at least `min_score` similar (cosine, 0..1); a case of the same app gains `same_app_bonus`.
    A case with the very instruction asked is never returned (no answer leaks into the prompt)."""

    def __init__(
        self,
        cases: str = "",
        k: int = 1,
        min_score: float = 0.2,
        same_app_bonus: float = 0.1,
        include_task_suites: bool = False,
        exclude_same: bool = True,
    ):
        if k < 1:
            raise PeriguruError("retriever.k must be at least 1")
        paths = [p.strip() for p in cases.split(",") if p.strip()] or [str(built_in_path())]
        self.cases: list[Case] = [case for path in paths for case in load_cases(path)]
        if include_task_suites:
            self.cases += cases_from_task_suites()
        self.k, self.min_score, self.same_app_bonus = k, min_score, same_app_bonus
        self.exclude_same = exclude_same
        from sklearn.feature_extraction.text import TfidfVectorizer  # here: only when this retriever is picked
        from sklearn.neighbors import NearestNeighbors
        from sklearn.pipeline import make_union

        self.vectorizer = make_union(
            TfidfVectorizer(analyzer="word", ngram_range=(1, 2), sublinear_tf=True, stop_words="english"),
            TfidfVectorizer(analyzer="char_wb", ngram_range=(3, 5), sublinear_tf=True),
        )
        matrix = self.vectorizer.fit_transform([_normal(c.instruction) for c in self.cases])
        self.index = NearestNeighbors(metric="cosine", algorithm="brute").fit(matrix)

    def nearest(self, task: str, app: str = "") -> list[Example]:
        if not task or not task.strip():
            return []
        query = self.vectorizer.transform([_normal(task)])
        distances, rows = self.index.kneighbors(query, n_neighbors=len(self.cases))
        scored = []
        for distance, row in zip(distances[0], rows[0]):
            case = self.cases[row]
            if self.exclude_same and _normal(case.instruction) == _normal(task):
                continue
            score = float(np.clip(1.0 - distance, 0.0, 1.0))
            if score < self.min_score:
                continue
            if app and case.app == app:
                score += self.same_app_bonus
            scored.append((score, row))
        scored.sort(key=lambda pair: (-pair[0], pair[1]))
        return [
            Example(self.cases[row].instruction, self.cases[row].app, list(self.cases[row].steps), round(score, 4))
            for score, row in scored[: self.k]
        ]


@hookimpl
def register_retrievers(register):
    register("knn", KnnRetriever)
