# @package _global_
# Ablation: detector.name — one -m sweep (run with any +llm=...).
bench:
  name: ablation_detector
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      detector.name: uied,yolov5
