# @package _global_
# Ablation: clusterer.name — one -m sweep (run with any +llm=...).
bench:
  name: ablation_lists
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      clusterer.name: dbscan,none
