# Classic CV widget detection (UIED-style), no weights. Sizes are shares of the screen width;
# min_step is the smallest colour jump (grey levels) that makes an edge.
defaults:
  - /schema/detector/uied@_here_
