app: campus
tasks:
  - id: campus.saved_tab
    instruction: Show the courses you saved
    kind: single
    tags: [tabs]
    success: "home_tab == 'saved'"
    solution:
      - tap: {text: Saved}
  - id: campus.open_second
    instruction: Open the second course in your list
    kind: single
    tags: [list, ordinal]
    success: "screen == 'course' and current.id == 'c2'"
    solution:
      - tap: {list: my_courses, index: 1}
  - id: campus.bookmark_third_lecture
    instruction: Bookmark the third lecture
    kind: single
    tags: [icon, list, ordinal]
    start: course
    state:
      current: {id: c1, title: Python for Everybody, school: University of Michigan, teacher: Dr. Charles Severance, image: "art:python-snake", hours: 19, level: Beginner, rating: 4.8, topic: Computer science}
    success: "'c1l3' in bookmarks"
    solution:
      - tap: {desc: Bookmark, within: {list: lectures, index: 2}}
  - id: campus.enroll_astronomy
    instruction: Enroll in Introduction to Astronomy
    kind: multi
    tags: [list, popup]
    success: "'c4' in enrolled"
    solution:
      - tap: {text: Explore}
      - tap: {list: catalog, has_text: Introduction to Astronomy}
      - tap: {id: enroll}
      - tap: {id: confirm_enroll}
  - id: campus.complete_lecture
    instruction: Mark lecture 4 of Python for Everybody as complete
    kind: multi
    tags: [list]
    success: "'c1l4' in done"
    solution:
      - tap: {list: my_courses, has_text: Python for Everybody}
      - tap: {list: lectures, index: 3}
      - tap: {id: mark_complete}
  - id: campus.mobile_downloads
    instruction: Allow videos to download over mobile data, not only Wi-Fi
    kind: multi
    suite: extra
    tags: [drawer, icon]
    success: "not wifi_only"
    solution:
      - tap: {desc: Open navigation drawer}
      - tap: {id: drawer_settings}
      - tap: {id: wifi_only}
  - id: campus.enroll_and_bookmark
    instruction: Enroll in Introduction to Astronomy and bookmark its second lecture
    kind: multi
    suite: extra
    tags: [list, popup, tabs, icon, ordinal]
    success: "'c4' in enrolled and 'c4l2' in bookmarks"
    solution:
      - tap: {text: Explore}
      - tap: {list: catalog, has_text: Introduction to Astronomy}
      - tap: {id: enroll}
      - tap: {id: confirm_enroll}
      - tap: {text: Lectures}
      - tap: {desc: Bookmark, within: {list: lectures, index: 1}}
