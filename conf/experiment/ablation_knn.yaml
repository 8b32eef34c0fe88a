# @package _global_
# Ablation: retriever.name — one -m sweep (run with any +llm=...).
bench:
  name: ablation_knn
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      retriever.name: knn,none
