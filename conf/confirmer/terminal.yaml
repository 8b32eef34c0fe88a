# Ask at the terminal before an action that may not be undone; with no terminal, deny.
defaults:
  - /schema/confirmer/terminal@_here_
