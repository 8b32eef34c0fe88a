# @package _global_
# Ablation: agent.feedback — one -m sweep (run with any +llm=...).
bench:
  name: ablation_feedback
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      agent.feedback: true,false
