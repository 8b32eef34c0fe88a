# @package _global_
# Ablation: icon_labeller.name — one -m sweep (run with any +llm=...).
bench:
  name: ablation_icon_labels
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      icon_labeller.name: classifier,none
