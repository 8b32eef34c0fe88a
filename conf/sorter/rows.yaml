# Lines top to bottom, each left to right.
defaults:
  - /schema/sorter/rows@_here_
