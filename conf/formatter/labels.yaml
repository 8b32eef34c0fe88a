# Numbered element boxes drawn on the screenshot, with a legend of their texts.
defaults:
  - /schema/formatter/labels@_here_
