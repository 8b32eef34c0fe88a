# No example in the prompt.
defaults:
  - /schema/retriever/none@_here_
