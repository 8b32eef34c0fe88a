app: flashcards
tasks:
  - id: flashcards.open_third
    instruction: Open the third deck
    kind: single
    tags: [list, ordinal]
    success: "screen == 'deck' and current.id == 'd5'"
    solution:
      - tap: {list: decks, index: 2}
  - id: flashcards.new_deck
    instruction: Start creating a new deck
    kind: single
    tags: [icon, popup]
    success: "modal == 'new_deck'"
    solution:
      - tap: {desc: New deck}
  - id: flashcards.spanish_options
    instruction: Show the options for the Spanish verbs deck
    kind: single
    tags: [long_press, popup]
    success: "modal == 'deck_menu'"
    solution:
      - long_press: {list: decks, has_text: Spanish verbs}
  - id: flashcards.open_settings
    instruction: Open the app settings
    kind: single
    tags: [icon]
    success: "screen == 'settings'"
    solution:
      - tap: {desc: Settings}
  - id: flashcards.create_birds
    instruction: Create a new deck called "Birds"
    kind: multi
    tags: [icon, text, popup]
    success: "any(lower(d.name) == 'birds' for d in decks)"
    solution:
      - tap: {desc: New deck}
      - tap: {id: new_deck_name}
      - text: Birds
      - tap: {id: create_deck}
  - id: flashcards.study_japanese
    instruction: Study the Japanese phrases deck and mark every card Easy
    kind: multi
    tags: [list]
    success: "'k20:easy' in reviews and 'k21:easy' in reviews"
    solution:
      - tap: {list: decks, has_text: Japanese phrases}
      - tap: {id: study_now}
      - tap: {id: show_answer}
      - tap: {id: grade_easy}
      - tap: {id: show_answer}
      - tap: {id: grade_easy}
  - id: flashcards.delete_history
    instruction: Delete the History dates deck
    kind: multi
    tags: [long_press, popup]
    success: "find(decks, 'd5') == None"
    solution:
      - long_press: {list: decks, has_text: History dates}
      - tap: {text: Delete deck}
      - tap: {text: Delete}
