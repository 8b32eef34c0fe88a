# Answers from a list (llm.replies=[...]), then `then` forever: for tests and demos.
defaults:
  - /schema/llm/scripted@_here_
