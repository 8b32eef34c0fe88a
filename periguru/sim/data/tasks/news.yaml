app: news
tasks:
  - id: news.open_top_story
    instruction: Open the top story in the list of latest news
    kind: single
    tags: [list, ordinal]
    success: "screen == 'article' and current.id == 'a1'"
    solution:
      - tap: {list: articles, index: 0}

  - id: news.sports_tab
    instruction: Show the sports news
    kind: single
    tags: [tabs]
    success: "topic == 'sports'"
    solution:
      - tap: {text: Sports}

  - id: news.bookmark_third
    instruction: Bookmark the third story in the list
    kind: single
    tags: [list, ordinal, icon]
    success: "bookmarks == ['a3']"
    solution:
      - tap: {desc: Bookmark, within: {list: articles, index: 2}}

  - id: news.open_notifications
    instruction: Check my notifications
    kind: single
    tags: [icon, toolbar]
    success: "screen == 'alerts'"
    solution:
      - tap: {desc: Notifications}

  - id: news.search_mars
    instruction: Search for news about Mars and open the first result
    kind: multi
    tags: [text, search, icon, list]
    success: "screen == 'article' and current.id == 'a5'"
    solution:
      - tap: {desc: Search}
      - tap: {id: search_field}
      - text: Mars
      - tap: {list: results, index: 0}

  - id: news.hide_second
    instruction: Hide the second story from the news feed
    kind: multi
    tags: [long_press, popup, ordinal, list]
    success: "hidden == ['a2']"
    solution:
      - long_press: {list: articles, index: 1}
      - tap: {text: Hide this story}

  - id: news.notifications_off
    instruction: Turn off push notifications
    kind: multi
    suite: extra
    tags: [switch, navigation]
    success: "not notifications"
    solution:
      - tap: {text: Settings}
      - tap: {id: notifications}

  - id: news.open_marathon
    instruction: Find the story about the Berlin marathon record and open it
    kind: multi
    tags: [scroll, list]
    success: "screen == 'article' and current.id == 'a8'"
    solution:
      - scroll: down
      - scroll: {direction: down, until: {list: articles, has_text: "Marathon record falls on a cool morning in Berlin"}}
      - tap: {list: articles, has_text: "Marathon record falls on a cool morning in Berlin"}

  - id: news.read_then_saved
    instruction: Read the top story, then go back and open your saved stories
    kind: multi
    tags: [back, navigation]
    success: "screen == 'saved' and 'a1' in read"
    solution:
      - tap: {list: articles, index: 0}
      - back
      - tap: {text: Saved}

  - id: news.comment_top_story
    instruction: Open the top story and post the comment "Great read"
    kind: multi
    tags: [text, icon]
    success: "any(c.article == 'a1' and lower(c.text) == 'great read' for c in comments)"
    solution:
      - tap: {list: articles, index: 0}
      - tap: {id: comment_field}
      - text: Great read
      - tap: {desc: Post comment}

  - id: news.share_by_email
    instruction: Share the second story by email
    kind: multi
    tags: [long_press, popup, ordinal]
    success: "any(s.article == 'a2' and s.via == 'email' for s in shared)"
    solution:
      - long_press: {list: articles, index: 1}
      - tap: {text: Share}
      - tap: {text: Email}

  - id: news.follow_ledger
    instruction: Use the side menu to go to the sources you follow and follow The Ledger
    kind: multi
    tags: [drawer, icon, list]
    success: "'ledger' in followed"
    solution:
      - tap: {desc: Open navigation drawer}
      - tap: {text: Following}
      - tap: {desc: Follow The Ledger}

  - id: news.second_featured
    instruction: Swipe to the second featured story and open it
    kind: multi
    suite: extra
    tags: [carousel, scroll]
    success: "screen == 'article' and current.id == 'a2'"
    solution:
      - scroll: {direction: right, in: {id: featured}}
      - tap: {id: featured}
