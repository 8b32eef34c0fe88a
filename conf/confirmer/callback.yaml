# Ask a Python function: confirmer.function=package.module:function (request -> bool), e.g. a voice front-end.
defaults:
  - /schema/confirmer/callback@_here_
