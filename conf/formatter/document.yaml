# The HTML-like document of the perceived screen (PeriGuru's own prompt).
defaults:
  - /schema/formatter/document@_here_
