app: lingo
tasks:
  - id: lingo.start_food
    instruction: Start the Food & drink lesson
    kind: single
    tags: [list]
    success: "screen == 'lesson' and current.id == 'l4'"
    solution:
      - tap: {list: lessons, has_text: Food & drink}
  - id: lingo.check_streak
    instruction: Check how long your streak is
    kind: single
    tags: [icon, popup]
    success: "modal == 'streak'"
    solution:
      - tap: {desc: Streak}
  - id: lingo.star_apple
    instruction: Star the word "la manzana"
    kind: single
    tags: [icon, list]
    start: words
    success: "'w04' in starred"
    solution:
      - tap: {desc: Star, within: {list: word_list, has_text: la manzana}}
  - id: lingo.food_lesson
    instruction: Complete the Food & drink lesson, answering every question correctly
    kind: multi
    tags: [list]
    success: "'l4' in completed and 'q1:right' in results and 'q2:right' in results"
    solution:
      - tap: {list: lessons, has_text: Food & drink}
      - tap: {list: options, has_text: la manzana}
      - tap: {id: check}
      - tap: {list: options, has_text: the water}
      - tap: {id: check}
  - id: lingo.goal_15
    instruction: Set your daily goal to 15 minutes
    kind: multi
    tags: [popup]
    success: "daily_goal == 15"
    solution:
      - tap: {text: Profile}
      - tap: {id: daily_goal}
      - tap: {text_contains: 15 min}
  - id: lingo.search_library
    instruction: Search your words for "library" and star the result
    kind: multi
    suite: extra
    tags: [text, icon]
    success: "'w11' in starred and contains(word_query, 'library')"
    solution:
      - tap: {text: Words}
      - tap: {id: word_search}
      - text: library
      - tap: {desc: Star, within: {list: word_list, index: 0}}
