# The screen as compact JSON. The defaults (indent, with_boxes) are JsonFormatter's constructor's:
# this file only names the typed node PeriGuru stores for every plugin, `/schema/<stage>/<name>`.
defaults:
  - /schema/formatter/json@_here_
