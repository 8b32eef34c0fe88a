# Recursive XY-cut reading order; children nest at intersection over child >= nest_ioa.
defaults:
  - /schema/sorter/xycut@_here_
