"""A formatter that gives the LLM the screen as compact JSON: the whole plugin is this file."""

import json

from periguru import hookimpl
from periguru.stages import PromptParts


class JsonFormatter:
    def __init__(self, indent: int = 0, with_boxes: bool = False):
        self.indent = indent or None
        self.with_boxes = with_boxes

    def _element(self, element):
        data = {"id": element.id, "class": element.cls}
        if element.content:
            data["content"] = element.content
        if self.with_boxes:
            data["box"] = [round(v) for v in element.box.to_list()]
        if element.children:
            data["children"] = [self._element(child) for child in element.children]
        return data

    def render(self, screen, history):
        document = [self._element(root) for root in screen.elements]
        return PromptParts(
            screen_text=json.dumps(document, indent=self.indent),
            legend='Here id is the "id" of an element in the JSON above.',
        )


@hookimpl
def register_formatters(register):
    register("json", JsonFormatter)


@hookimpl
def config_search_paths():
    return ["pkg://periguru_json_formatter.conf"]
