"""The prompt, laid out as the paper does: task, screen, (screenshot), history with feedback,
(example), then the answer format Observation / Thought / Action / Function."""

from __future__ import annotations

from collections.abc import Sequence

from .actions import format_action
from .episode import Step
from .screen import Screen
from .stages import Example, Prompt, PromptParts

SYSTEM = (
    "You are PeriGuru, an assistant that operates a smartphone for a person who cannot easily do it "
    "themselves. You see the phone's screen as a structured description and decide the single next "
    "action that brings the user's task closer to done. A robot arm performs the action on the real "
    "phone; it can only touch what is on the screen."
)

DEFAULT_TARGETS = "id is the number of an element on the screen"

FUNCTIONS = """Available functions:
- Tap(id): tap an element.
- Long_press(id): press an element for a second.
- Text("words"): type on the on-screen keyboard (tap a text field first so that the keyboard is open).
- Scroll("up" | "down" | "left" | "right"): scroll the screen; "down" shows what is below.
- Back(): go back to the previous screen.
- Finish(): the task is complete."""

ANSWER_FORMAT = """Answer in exactly this format:
Observation: <what the screen shows, in one or two sentences>
Thought: <what has been done so far and what must happen next>
Action: <the next action in plain words>
Function: <exactly one function call>"""


def describe_step(step: Step, with_feedback: bool = True) -> str:
    call = format_action(step.action) if step.action is not None else "(no valid function call)"
    if not with_feedback:
        return f"{step.index + 1}. {call}"
    feedback = step.outcome.feedback or ("done" if step.outcome.ok else "failed")
    return f"{step.index + 1}. {call} -> {feedback}"


def describe_example(example: Example) -> str:
    steps = "\n".join(f"{i + 1}. {s}" for i, s in enumerate(example.steps))
    app = f" (app: {example.app})" if example.app else ""
    return f"Task: {example.instruction}{app}\nSteps:\n{steps}"


def build_prompt(
    task: str,
    screen: Screen,
    parts: PromptParts,
    history: list[Step],
    example: Example | None = None,
    use_image: bool = False,
    feedback: bool = True,
    screens: Sequence[Screen] = (),
) -> Prompt:
    """The prompt's text from the formatter's parts, and beside it the structure it was made from:
    `screens` are the screens the steps of `history` were decided on, one per step."""
    sections = [f"Task: {task}", f"Screen:\n{parts.screen_text}"]
    image = parts.image if use_image else None
    if image is not None:
        sections.append("Screenshot: attached.")
    if history:
        sections.append(
            "Previous actions"
            + (" and what happened" if feedback else "")
            + ":\n"
            + "\n".join(describe_step(s, feedback) for s in history)
        )
    else:
        sections.append("Previous actions: none yet.")
    if example is not None:
        sections.append("A similar task solved before:\n" + describe_example(example))
    functions = FUNCTIONS + "\n" + (parts.legend or f"Here {DEFAULT_TARGETS}.")
    sections.append(functions)
    sections.append(ANSWER_FORMAT)
    return Prompt(
        system=SYSTEM,
        text="\n\n".join(sections),
        task=task,
        screen=screen,
        image=image,
        history=list(history),
        example=example,
        targets=parts.targets,
        screens=list(screens),
    )
