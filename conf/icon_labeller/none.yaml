# Leaves icons unlabelled.
defaults:
  - /schema/icon_labeller/none@_here_
