"""Icon labeller `vlm`: a multimodal model through litellm names a screen's icons. The icons not
seen before are cut out, numbered in one picture and sent in one request; the reply names each by
its number ("unknown" leaves it unlabelled). Labels are kept per crop (a hash of its pixels), so an
icon seen on an earlier screen costs nothing. A reply that does not parse leaves its icons unlabelled
with a warning; a failed request does too, so that perception goes on without labels."""

from __future__ import annotations

import hashlib
import logging
from collections import OrderedDict

import numpy as np

from periguru.elements import Element
from periguru.errors import PeriguruError
from periguru.screen import Screen
from periguru.stages import Prompt

from .api_keys import read_api_key
from .backend import LitellmLlm
from .icon_replies import parse_icon_labels
from .icon_sheet import icon_crop, icon_sheet

LOG = logging.getLogger("periguru.icon_labeller.vlm")
SYSTEM = "You name the icons of a phone app's screen for someone who cannot see them."
ASK = (
    "The picture shows {count} icons cut out of one phone screen, each in a cell under its number. "
    "For every number, say in one to three lower-case words what tapping that icon means to a user "
    '(e.g. "search", "settings", "shopping cart", "back", "more options"), or "unknown" when you are '
    'not sure. Answer with one JSON object and nothing else: {{"1": "...", "2": "..."}}.'
)


def crop_key(crop: np.ndarray) -> str:
    data = np.ascontiguousarray(crop)
    return hashlib.sha1(repr(data.shape).encode() + data.tobytes()).hexdigest()


class VlmIconLabeller:
    """`model`: any litellm model string that reads images (gpt-4o, anthropic/claude-sonnet-4-5,
    gemini/gemini-2.5-flash, openai/NAME with api_base for a local server)."""

    def __init__(
        self,
        model: str = "gpt-4o",
        api_base: str = "",
        api_key_env: str = "",
        max_icons: int = 64,
        image_detail: str = "high",
        timeout_s: float = 60.0,
        retries: int = 2,
        max_tokens: int = 1024,
        cache_size: int = 4096,
        extra: dict | None = None,
    ):
        if not model:
            raise PeriguruError("icon_labeller 'vlm' needs a model that reads images, e.g. icon_labeller.model=gpt-4o")
        if max_icons < 1 or cache_size < 0:
            raise PeriguruError("icon_labeller.max_icons must be at least 1 and icon_labeller.cache_size at least 0")
        read_api_key(model, api_base, api_key_env, "icon_labeller.api_key_env")  # fails now, naming the variable
        self.llm = LitellmLlm(
            model=model,
            api_base=api_base,
            api_key_env=api_key_env,
            mode="text",
            use_image=True,
            image_max_side=0,
            image_detail=image_detail,
            max_tokens=max_tokens,
            timeout_s=timeout_s,
            retries=retries,
            extra=extra,
        )
        self.max_icons, self.cache_size = max_icons, cache_size
        self.cache: OrderedDict[str, str] = OrderedDict()
        self.requests = 0

    def label(self, image: np.ndarray, elements: list[Element]) -> list[Element]:
        icons = [e for root in elements for e in root.walk() if e.cls == "Icon"]
        crops = {id(e): icon_crop(image, e.box) for e in icons}
        icons = [e for e in icons if crops[id(e)].size]  # a box outside the picture shows nothing to name
        keys = {id(e): crop_key(crops[id(e)]) for e in icons}
        unseen: dict[str, np.ndarray] = {}
        for e in icons:
            if keys[id(e)] not in self.cache:
                unseen.setdefault(keys[id(e)], crops[id(e)])
        pending = list(unseen.items())
        for start in range(0, len(pending), self.max_icons):
            self._ask(pending[start : start + self.max_icons])
        for e in icons:
            label = self.cache.get(keys[id(e)], "")
            if label:
                e.label = label
        return elements

    @staticmethod
    def prompt_for(crops: list[np.ndarray]) -> Prompt:
        """The request for these icons: the question and one picture of them all, numbered."""
        sheet = icon_sheet(crops)
        return Prompt(
            system=SYSTEM,
            text=ASK.format(count=len(crops)),
            task="name the icons",
            screen=Screen.of_image(sheet),
            image=sheet,
        )

    def _ask(self, batch: list[tuple[str, np.ndarray]]) -> None:
        prompt = self.prompt_for([crop for _, crop in batch])
        self.requests += 1
        try:
            reply = self.llm.decide(prompt)
        except PeriguruError as error:
            LOG.warning("icon_labeller 'vlm': %s; %d icons stay unlabelled", error, len(batch))
            return
        labels = parse_icon_labels(reply.text, len(batch))
        if labels is None:
            LOG.warning(
                "icon_labeller 'vlm': %s's reply names no numbered icon, %d icons stay unlabelled: %r",
                self.llm.model,
                len(batch),
                reply.text[:200],
            )
            return
        for number, (key, _) in enumerate(batch, start=1):
            if number in labels:
                self._remember(key, labels[number])

    def _remember(self, key: str, label: str) -> None:
        if not self.cache_size:
            return
        self.cache[key] = label
        self.cache.move_to_end(key)
        while len(self.cache) > self.cache_size:
            self.cache.popitem(last=False)
