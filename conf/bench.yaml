# periguru-bench: every task of the chosen suites under one configuration (the stages come from
# periguru.yaml). `periguru-bench experiment=table1 +llm=oracle` runs the paper's Table I sweep.
# Rerunning the same command resumes: finished tasks are skipped (delete the folder to start over).
defaults:
  - periguru
  - _self_
  - experiment: null

guard: {mode: allow}   # never ask during a benchmark; summary.json's guard_would_ask counts the risky actions

bench:
  name: default
  suites: [single, multi, generated]
  apps: []
  limit: 0
  progress: true
  # Plan SR and Execution SR from one run (periguru/bench/routes.py): `auto` runs each task through the
  # rig (Execution SR) and again through plan_stages (Plan SR) when the config has a rig (+rig=mujoco),
  # and only in software otherwise; or a list: [execution, plan], [execution], [plan].
  routes: auto
  calibrate: true   # a simulated rig (rig.ensure_calibrated) calibrates itself when its file is missing or stale
  plan_stages:
    camera: {name: screenshot}
    rectifier: {name: identity}
    actuator: {name: direct, snap_to_interactive: true}

hydra:
  run:
    dir: bench/${bench.name}/${hydra.job.override_dirname}
  sweep:
    dir: bench/${bench.name}
    subdir: ${hydra.job.override_dirname}
  job:
    chdir: false
    config:
      override_dirname:
        kv_sep: "="
        item_sep: ","
        exclude_keys: [experiment, bench.name, bench.progress, hydra.launcher.n_jobs]
  callbacks:
    sweep_report:
      _target_: periguru.bench.callback.SweepReport
