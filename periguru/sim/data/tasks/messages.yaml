app: messages
tasks:
  - id: messages.open_third
    instruction: Open your third conversation
    kind: single
    tags: [list, ordinal]
    success: "screen == 'chat' and current.id == 'g1'"
    solution:
      - tap: {list: chats, index: 2}
  - id: messages.new_chat
    instruction: Start a new conversation
    kind: single
    tags: [icon]
    success: "screen == 'contacts'"
    solution:
      - tap: {desc: New chat}
  - id: messages.read_all
    instruction: Mark all your chats as read
    kind: single
    tags: [icon]
    success: "all(c.unread == 0 for c in chats)"
    solution:
      - tap: {desc: Mark all as read}
  - id: messages.grandma_options
    instruction: Show the options for your chat with Grandma
    kind: single
    tags: [long_press, popup]
    success: "modal == 'chat_menu'"
    solution:
      - long_press: {list: chats, has_text: Grandma}
  - id: messages.tell_daniel
    instruction: Tell Daniel "On my way!"
    kind: multi
    tags: [list, text]
    success: "any(m.chat == 'k05' and m.mine and contains(m.text, 'on my way') for m in msgs)"
    solution:
      - tap: {list: chats, has_text: Daniel Reyes}
      - tap: {id: message_field}
      - text: On my way!
      - tap: {id: send}
  - id: messages.delete_scam
    instruction: Delete the chat with the parcel scam message
    kind: multi
    tags: [long_press, popup]
    success: "find(chats, 'x1') == None"
    solution:
      - long_press: {list: chats, has_text: "+1 888 555 0100"}
      - tap: {text: Delete}
      - tap: {text: Delete}
  - id: messages.pin_grandma
    instruction: Pin your chat with Grandma to the top
    kind: multi
    tags: [long_press, popup]
    success: "'k09' in pinned"
    solution:
      - long_press: {list: chats, has_text: Grandma}
      - tap: {text: Pin}
  - id: messages.previews_off
    instruction: Stop showing message previews in notifications
    kind: multi
    suite: extra
    tags: [icon, popup]
    success: "not previews"
    solution:
      - tap: {desc: More options}
      - tap: {text: Settings}
      - tap: {id: previews}
  - id: messages.archive_hiro
    instruction: Archive your chat with Hiro Tanaka, then look at your archived chats
    kind: multi
    suite: extra
    tags: [long_press, popup, icon]
    success: "'k10' in archived and screen == 'archived'"
    solution:
      - long_press: {list: chats, has_text: Hiro Tanaka}
      - tap: {text: Archive}
      - tap: {desc: More options}
      - tap: {text: Archived}
