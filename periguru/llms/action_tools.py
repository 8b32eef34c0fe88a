"""The action language as function-calling tools, and a tool call back as an action call string.

The call string is handed to `periguru.actions.parse_action`, so one parser judges every reply,
whether the model wrote the call as text or as a tool call."""

from __future__ import annotations

import json

from ..actions import DIRECTIONS, GRID_AREAS

_TARGET = {
    "id": {"type": "integer", "description": "the id of the element (or grid cell) to touch"},
    "area": {
        "type": "string",
        "enum": list(GRID_AREAS),
        "description": "only for a numbered grid: which part of the cell",
    },
}

ACTION_TOOLS = [
    {
        "type": "function",
        "function": {
            "name": "tap",
            "description": "Tap an element of the screen.",
            "parameters": {"type": "object", "properties": _TARGET, "required": ["id"]},
        },
    },
    {
        "type": "function",
        "function": {
            "name": "long_press",
            "description": "Press an element for a while (context menus, selection).",
            "parameters": {"type": "object", "properties": _TARGET, "required": ["id"]},
        },
    },
    {
        "type": "function",
        "function": {
            "name": "text",
            "description": "Type words on the soft keyboard (a text field must be focused).",
            "parameters": {"type": "object", "properties": {"text": {"type": "string"}}, "required": ["text"]},
        },
    },
    {
        "type": "function",
        "function": {
            "name": "scroll",
            "description": 'Scroll the screen; "down" shows what lies below.',
            "parameters": {
                "type": "object",
                "properties": {"direction": {"type": "string", "enum": list(DIRECTIONS)}},
                "required": ["direction"],
            },
        },
    },
    {
        "type": "function",
        "function": {
            "name": "back",
            "description": "Go back (the system back button).",
            "parameters": {"type": "object", "properties": {}},
        },
    },
    {
        "type": "function",
        "function": {
            "name": "finish",
            "description": "The task is done.",
            "parameters": {"type": "object", "properties": {}},
        },
    },
]

_CALL_NAMES = {
    "tap": "Tap",
    "long_press": "Long_press",
    "text": "Text",
    "scroll": "Scroll",
    "back": "Back",
    "finish": "Finish",
}


def tool_call_text(name: str, arguments) -> str:
    """`tap`, '{"id": 5}' -> `Tap(5)`; bad JSON, an unknown tool or unexpected arguments give a
    call that the action parser rejects with advice, so the mistake becomes feedback."""
    call = _CALL_NAMES.get(str(name).lower(), str(name))
    if isinstance(arguments, str):
        try:
            arguments = json.loads(arguments) if arguments.strip() else {}
        except json.JSONDecodeError:
            return f"{call}({arguments})"
    if not isinstance(arguments, dict):
        arguments = {}
    expected = {"Tap": ("id", "area"), "Long_press": ("id", "area"), "Text": ("text",), "Scroll": ("direction",)}.get(
        call, ()
    )
    if set(arguments) <= set(expected):
        values = [arguments[key] for key in expected if key in arguments]
    else:
        values = [f"{key}={json.dumps(value, ensure_ascii=False)}" for key, value in arguments.items()]
        return f"{call}({', '.join(values)})"
    return f"{call}({', '.join(json.dumps(v, ensure_ascii=False) if isinstance(v, str) else str(v) for v in values)})"
