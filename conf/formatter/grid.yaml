# AppAgent's baseline: a numbered grid over the screenshot; the reply names a cell.
defaults:
  - /schema/formatter/grid@_here_
