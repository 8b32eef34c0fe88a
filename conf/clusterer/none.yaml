# No list grouping.
defaults:
  - /schema/clusterer/none@_here_
