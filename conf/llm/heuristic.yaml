# No LLM: matches the task's words to the screen's texts and icon labels (the offline baseline).
name: heuristic
min_score: 0.4         # weakest word match it acts on
strong_score: 0.7      # a match this good wins over list positions and text fields
max_scrolls: 3         # scrolls in a row before it gives up and finishes
follow_example: true   # follow the retrieved example's general steps (needs +retriever=knn)
targets: auto          # id, point, or auto (points when the formatter is the grid)
