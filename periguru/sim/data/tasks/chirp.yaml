app: chirp
tasks:
  - id: chirp.like_first
    instruction: Like the first post in your timeline
    kind: single
    tags: [icon, list, ordinal]
    success: "'p1' in liked"
    solution:
      - tap: {desc: Like, within: {list: feed, index: 0}}
  - id: chirp.following_feed
    instruction: Show only posts from accounts you follow
    kind: single
    tags: [tabs]
    success: "feed == 'following'"
    solution:
      - tap: {text: Following}
  - id: chirp.open_notifications
    instruction: Check your notifications
    kind: single
    tags: [icon]
    success: "screen == 'notifications'"
    solution:
      - tap: {text: Notifications}
  - id: chirp.start_post
    instruction: Start writing a new post
    kind: single
    tags: [icon]
    success: "screen == 'compose'"
    solution:
      - tap: {desc: New post}
  - id: chirp.post_morning
    instruction: Post "Good morning everyone!"
    kind: multi
    tags: [icon, text]
    success: "any(p.author == 'me' and contains(p.text, 'good morning everyone') for p in posts)"
    solution:
      - tap: {desc: New post}
      - tap: {id: compose_field}
      - text: Good morning everyone!
      - tap: {id: post_button}
  - id: chirp.follow_maya
    instruction: Follow Maya Okafor
    kind: multi
    tags: [list]
    success: "'maya' in following"
    solution:
      - tap: {list: feed, index: 0}
      - tap: {id: post_author}
      - tap: {id: follow_button}
  - id: chirp.reply_leo
    instruction: Reply "Congrats!" to Leo Park's post about his marathon
    kind: multi
    suite: extra
    tags: [list, text]
    success: "any(r.post == 'p3' and r.author == 'me' and contains(r.text, 'congrats') for r in replies)"
    solution:
      - tap: {list: feed, has_text: "Finished my first marathon in 3:58! My legs have filed a complaint."}
      - tap: {id: reply_field}
      - text: Congrats!
      - tap: {id: send_reply}
  - id: chirp.mute_crypto
    instruction: Mute the account @cryptoking99
    kind: multi
    tags: [long_press, popup]
    success: "'crypto' in muted"
    solution:
      - long_press: {list: feed, has_text: "BUY NOW before it is too late!!! Link in bio"}
      - tap: {text: Mute @cryptoking99}
      - tap: {text: Mute}
  - id: chirp.follow_and_like_maya
    instruction: Follow Maya Okafor and like her post about Saturn's rings
    kind: multi
    suite: extra
    tags: [list, icon]
    success: "'maya' in following and 'p10' in liked"
    solution:
      - tap: {list: feed, index: 0}
      - tap: {id: post_author}
      - tap: {id: follow_button}
      - tap: {list: profile_posts, index: 1}
      - tap: {id: like_icon}
