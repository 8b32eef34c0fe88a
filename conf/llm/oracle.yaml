# Evaluation only: follows the task's reference solution, choosing the perceived element that
# covers the ground-truth target (the ceiling that perception and execution allow). Needs task.id.
defaults:
  - /schema/llm/oracle@_here_
