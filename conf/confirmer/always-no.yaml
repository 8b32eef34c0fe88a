# Say no to every guarded action.
defaults:
  - /schema/confirmer/always-no@_here_
