# The nearest solved task (TF-IDF over instructions, cosine, scikit-learn) goes into the prompt.
name: knn
cases: ""                  # YAML case files, comma-separated; empty: the built-in database
k: 1
min_score: 0.2
same_app_bonus: 0.1
include_task_suites: false # add the simulated phone's solved tasks (leave-one-out by instruction)
exclude_same: true
