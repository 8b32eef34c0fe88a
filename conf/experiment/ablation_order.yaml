# @package _global_
# Ablation: sorter.name — one -m sweep (run with any +llm=...).
bench:
  name: ablation_order
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      sorter.name: xycut,rows
