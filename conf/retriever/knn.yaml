# The nearest solved task (TF-IDF over instructions, cosine, scikit-learn) goes into the prompt.
# cases: YAML case files, comma-separated (empty: the built-in database); include_task_suites: add
# the simulated phone's solved tasks (leave-one-out by instruction).
defaults:
  - /schema/retriever/knn@_here_
