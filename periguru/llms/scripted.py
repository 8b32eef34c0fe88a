"""Backend `scripted`: answers with the replies listed in its config, in order, then Finish().

For demos, tutorials and tests of the loop itself: it shows what the agent does with any reply
(a good one, a garbled one, a wrong id) without an LLM.
"""

from __future__ import annotations

from .. import hookimpl
from ..stages import Prompt, Reply


class ScriptedLlm:
    def __init__(self, replies: list[str] = (), then: str = "Function: Finish()"):
        self.replies = list(replies)
        self.then = then
        self.turn = 0

    def start(self, task: str) -> None:
        """Each episode plays the replies from the first."""
        self.turn = 0

    def decide(self, prompt: Prompt) -> Reply:
        text = self.replies[self.turn] if self.turn < len(self.replies) else self.then
        self.turn += 1
        return Reply(text=text, backend="scripted")


@hookimpl
def register_llms(register):
    register("scripted", ScriptedLlm)
