# No LLM: matches the task's words to the screen's texts and icon labels (the offline baseline).
# min_score: the weakest word match it acts on; strong_score: a match this good wins over list
# positions and text fields; max_scrolls: scrolls in a row before it gives up and finishes;
# follow_example: follow the retrieved example's general steps (needs +retriever=knn);
# targets: id, point, or auto (points when the formatter is the grid).
defaults:
  - /schema/llm/heuristic@_here_
