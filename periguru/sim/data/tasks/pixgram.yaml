app: pixgram
tasks:
  - id: pixgram.second_story
    instruction: Watch the second story in the stories row
    kind: single
    tags: [list, ordinal]
    success: "screen == 'story' and stories[story_i].id == 's2'"
    solution:
      - tap: {list: stories, index: 1}
  - id: pixgram.activity
    instruction: See who recently liked or followed you
    kind: single
    tags: [icon]
    success: "screen == 'activity'"
    solution:
      - tap: {desc: Activity}
  - id: pixgram.like_first
    instruction: Like the first photo in your feed
    kind: single
    tags: [icon, list, ordinal]
    success: "'f1' in liked"
    solution:
      - tap: {desc: Like, within: {list: feed, index: 0}}
  - id: pixgram.comment_lake
    instruction: Comment "Stunning view!" on Noah's photo of Lake Bled
    kind: multi
    tags: [icon, text]
    success: "any(c.post == 'f1' and c.user == 'me' and contains(c.text, 'stunning view') for c in comments)"
    solution:
      - tap: {list: feed, index: 0}
      - tap: {id: comment_button}
      - tap: {id: comment_field}
      - text: Stunning view!
      - tap: {id: post_comment}
  - id: pixgram.like_fourth_own
    instruction: Open the fourth photo on your profile and like it
    kind: multi
    tags: [icon, list, ordinal]
    success: "'m4' in liked"
    solution:
      - tap: {text: Profile}
      - tap: {list: my_grid, index: 3}
      - tap: {id: like_button}
  - id: pixgram.unfollow_kai
    instruction: Unfollow the account kai.travels
    kind: multi
    tags: [scroll, long_press, popup]
    success: "'kai' not in following"
    solution:
      - scroll: down
      - long_press: {list: feed, has_text: kai.travels}
      - tap: {text: Unfollow kai.travels}
      - tap: {text: Unfollow}
