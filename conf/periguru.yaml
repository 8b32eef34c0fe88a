# PeriGuru's embedded defaults: everything runs offline on the simulated phone.
# Pick another implementation of a stage with `+STAGE=NAME` (its group file, e.g. +llm=gpt-4o) or
# `STAGE.name=NAME`; `periguru plugins` lists what is installed. A plugin's defaults live in its
# constructor: `periguru +detector=yolov5 --cfg job` shows them, and the group files set only what
# their preset changes.
defaults:
  - schema@agent: agent   # periguru.agent.AgentSettings: max_steps, max_failures, use_image, feedback, keep_screens
  - schema@guard: guard   # periguru.guard.settings.GuardSettings: mode (ask|deny|allow|dry-run), simulated, words
  - _self_

task:
  id: news.open_top_story
  instruction: null
phone:
  theme: null      # null: the task's own theme, else light
  width: 1080
  height: 2340
  seed: 0
seed: 0

# Every reply is kept on disk under a hash of (backend, model, prompt, image), so that a run can be
# replayed for free with llm.name=replay (offline backends in `skip` are not cached). Empty dir: $PERIGURU_REPLY_CACHE, else ~/.cache/periguru/replies.
llm_cache:
  enabled: true
  dir: ""
  skip: [replay, scripted, heuristic, oracle]   # offline backends answer afresh: a cached reply could be stale

camera: {name: screenshot}
rectifier: {name: identity}
detector: {name: uied}
ocr: {name: rapidocr}
icon_labeller: {name: classifier}
clusterer: {name: dbscan}
sorter: {name: xycut}
formatter: {name: document}
retriever: {name: none}
llm: {name: heuristic}
actuator: {name: direct}
confirmer: {name: terminal}   # who says yes to an action that may not be undone (guard.mode=ask)

# privacy.redact: mask card numbers, IBANs, phone numbers, e-mail addresses and one-time codes in the
# prompt, and blur them on its picture, before the LLM backend gets it (do this with a remote model).
privacy:
  redact: false

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
