"""A GBNF grammar per screen: the reply must be `Thought: ...` (optional) then `Function: CALL`,
where CALL is one action of the action language over ids that exist on this screen."""

from __future__ import annotations

from periguru.actions import DIRECTIONS
from periguru.llms.task_words import quoted_texts
from periguru.stages import Prompt
from periguru.targets import GridTargets


def literal(text: str) -> str:
    """A GBNF string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def target_ids(prompt: Prompt) -> list[int]:
    """The element ids of the perceived screen, or the cell numbers when the prompt is a grid."""
    if isinstance(prompt.targets, GridTargets):
        return list(range(1, prompt.targets.cells + 1))
    return sorted({e.id for e in prompt.screen.walk() if e.cls != "Keyboard"})


def action_grammar(
    prompt: Prompt, thought_chars: int = 0, text_only_with_keyboard: bool = True, text_chars: int = 60
) -> str:
    ids = target_ids(prompt)
    calls = []
    if ids:
        calls += ["tap", "long"]
    keyboard = prompt.screen.keyboard is not None
    if keyboard or not text_only_with_keyboard:
        calls.append("text")
    calls += ["scroll", '"Back()"', '"Finish()"']
    rules = [f'root ::= {"thought " if thought_chars else ""}"Function: " call', f"call ::= {' | '.join(calls)}"]
    if thought_chars:
        rules.append(f'thought ::= "Thought: " [^\\n]{{1,{thought_chars}}} "\\n"')
    if ids:
        rules += [
            'tap ::= "Tap(" id ")"',
            'long ::= "Long_press(" id ")"',
            "id ::= " + " | ".join(literal(str(i)) for i in ids),
        ]
    if "text" in calls:
        texts = quoted_texts(prompt.task)
        words = " | ".join(literal(t) for t in texts) if texts else f'[^"\\\\\\n]{{1,{text_chars}}}'
        rules += ['text ::= "Text(\\"" words "\\")"', f"words ::= {words}"]
    rules.append('scroll ::= "Scroll(\\"" (' + " | ".join(literal(d) for d in DIRECTIONS) + ') "\\")"')
    return "\n".join(rules) + "\n"
