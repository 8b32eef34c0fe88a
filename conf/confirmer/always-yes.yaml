# Say yes to every guarded action (benchmarks on the simulated phone).
defaults:
  - /schema/confirmer/always-yes@_here_
