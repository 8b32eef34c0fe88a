app: headlines
tasks:
  - id: headlines.open_third
    instruction: Open the third story in the list
    kind: single
    tags: [list, ordinal]
    success: "screen == 'article' and current.id == 'h04'"
    solution:
      - tap: {list: stories, index: 2}
  - id: headlines.business_section
    instruction: Show the Business section
    kind: single
    tags: [tabs]
    success: "section == 'business'"
    solution:
      - tap: {text: Business}
  - id: headlines.open_menu
    instruction: Open the side menu
    kind: single
    tags: [icon, drawer]
    success: "drawer"
    solution:
      - tap: {desc: Open navigation drawer}
  - id: headlines.save_second
    instruction: Bookmark the second story in the list
    kind: single
    tags: [icon, list, ordinal]
    success: "'h03' in saved"
    solution:
      - tap: {desc: Save, within: {list: stories, index: 1}}
  - id: headlines.search_heat_pump
    instruction: Search for "heat pump" and open the first result
    kind: multi
    suite: extra
    tags: [icon, text, list, ordinal]
    success: "screen == 'article' and current.id == 'h18' and contains(query, 'heat pump')"
    solution:
      - tap: {desc: Search}
      - tap: {id: search_field}
      - text: heat pump
      - tap: {list: results, index: 0}
  - id: headlines.mute_capital_review
    instruction: Stop showing me stories from Capital Review
    kind: multi
    tags: [long_press, popup]
    success: "'Capital Review' in muted"
    solution:
      - long_press: {list: stories, has_text: "Chipmaker shares jump 12% on strong data-centre demand"}
      - tap: {text: Mute Capital Review}
      - tap: {text: Mute}
  - id: headlines.breaking_alerts_off
    instruction: Turn off breaking news alerts
    kind: multi
    suite: extra
    tags: [drawer, icon]
    success: "not alerts_breaking"
    solution:
      - tap: {desc: Open navigation drawer}
      - tap: {id: drawer_settings}
      - tap: {id: alerts_breaking}
  - id: headlines.comment_reef
    instruction: Comment "Great reporting" on the story about coral reefs
    kind: multi
    tags: [list, text]
    success: "any(c.story == 'h02' and c.author == 'You' and contains(c.text, 'great reporting') for c in comments)"
    solution:
      - tap: {id: lead_story}
      - tap: {id: open_comments}
      - tap: {id: comment_field}
      - text: Great reporting
      - tap: {id: post_comment}
  - id: headlines.ceasefire_then_buses
    instruction: Read the story about the ceasefire talks, then go back and save the Tech story about Oslo's electric buses
    kind: multi
    suite: extra
    tags: [list, back, tabs, icon]
    success: "'h01' in read and 'h09' in saved"
    solution:
      - tap: {list: stories, has_text: Ceasefire talks resume in Geneva as envoys arrive}
      - back
      - tap: {text: Tech}
      - tap: {desc: Save, within: {list: stories, index: 0}}
  - id: headlines.ceasefire_then_tech
    instruction: Read the story about the ceasefire talks, then go back and open the Tech section
    kind: multi
    tags: [list, back, tabs]
    success: "'h01' in read and screen == 'home' and section == 'tech'"
    solution:
      - tap: {list: stories, has_text: Ceasefire talks resume in Geneva as envoys arrive}
      - back
      - tap: {text: Tech}
