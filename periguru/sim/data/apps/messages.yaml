id: messages
name: Messages
domain: social
package: chat.messages.app
color: "#00897B"
start: home
data:
  contacts:
    - {id: k01, name: Aaron Mitchell, phone: "+1 415 555 0101"}
    - {id: k02, name: Amelia Brooks, phone: "+1 415 555 0187"}
    - {id: k03, name: Ben Carter, phone: "+1 628 555 0134"}
    - {id: k04, name: Chloe Dubois, phone: "+33 6 12 34 56 78"}
    - {id: k05, name: Daniel Reyes, phone: "+1 415 555 0199"}
    - {id: k06, name: Diego Fernandez, phone: "+34 612 345 678"}
    - {id: k07, name: Emma Larsen, phone: "+45 20 12 34 56"}
    - {id: k08, name: Fatima Zahra, phone: "+212 612 345678"}
    - {id: k09, name: Grandma, phone: "+1 707 555 0142"}
    - {id: k10, name: Hiro Tanaka, phone: "+81 90 1234 5678"}
    - {id: k11, name: Isabel Costa, phone: "+351 912 345 678"}
    - {id: k12, name: Jack Thompson, phone: "+44 7700 900123"}
    - {id: k13, name: Karen Wu, phone: "+1 650 555 0166"}
    - {id: k14, name: Liam O'Connor, phone: "+353 85 123 4567"}
    - {id: k15, name: Mom, phone: "+1 707 555 0110"}
    - {id: k16, name: Nadia Petrova, phone: "+359 88 123 4567"}
    - {id: k17, name: Olivia Chen, phone: "+1 408 555 0123"}
    - {id: k18, name: Priya Sharma, phone: "+91 98765 43210"}
    - {id: k19, name: Quentin Blake, phone: "+44 7700 900456"}
    - {id: k20, name: Rosa Martinez, phone: "+52 55 1234 5678"}
state:
  chats:
    - {id: k05, name: Daniel Reyes, last: "Are we still on for 7?", time: "9:41", unread: 2}
    - {id: k15, name: Mom, last: "Call me when you land", time: "9:12", unread: 1}
    - {id: g1, name: Climbing crew, last: "Jack: Who's bringing the rope?", time: "8:55", unread: 5}
    - {id: k18, name: Priya Sharma, last: "Thanks for the notes!", time: Yesterday, unread: 0}
    - {id: k09, name: Grandma, last: "I made too many cookies again", time: Yesterday, unread: 0}
    - {id: x1, name: "+1 888 555 0100", last: "Your parcel is waiting. Click here to pay the fee", time: Mon, unread: 1}
    - {id: k04, name: Chloe Dubois, last: "Photo", time: Mon, unread: 0}
    - {id: k12, name: Jack Thompson, last: "See you at the gym", time: Sun, unread: 0}
    - {id: k10, name: Hiro Tanaka, last: "The train leaves at 8:05", time: Sat, unread: 0}
  msgs:
    - {id: m1, chat: k05, mine: false, text: "Hey! Dinner tonight?", time: "9:30"}
    - {id: m2, chat: k05, mine: true, text: "Sure, the ramen place?", time: "9:35"}
    - {id: m3, chat: k05, mine: false, text: "Are we still on for 7?", time: "9:41"}
    - {id: m4, chat: k15, mine: false, text: "Have a safe flight sweetie", time: "7:02"}
    - {id: m5, chat: k15, mine: false, text: "Call me when you land", time: "9:12"}
    - {id: m6, chat: g1, mine: false, text: "Emma: Saturday at the quarry?", time: "8:40"}
    - {id: m7, chat: g1, mine: false, text: "Jack: Who's bringing the rope?", time: "8:55"}
    - {id: m8, chat: k18, mine: true, text: "Here are my notes from the lecture", time: Yesterday}
    - {id: m9, chat: k18, mine: false, text: "Thanks for the notes!", time: Yesterday}
    - {id: m10, chat: k09, mine: false, text: "I made too many cookies again", time: Yesterday}
    - {id: m11, chat: x1, mine: false, text: "Your parcel is waiting. Click here to pay the fee", time: Mon}
  current: null
  draft: ""
  pinned: []
  muted: []
  archived: []
  contact_query: ""
  read_receipts: true
  previews: true
  sounds: true
modals:
  chat_menu:
    style: menu
    title: "{item.name}"
    options:
      - {icon: push_pin, label: "{'Unpin' if item.id in pinned else 'Pin'}", on_tap: [{toggle_in: {pinned: "{item.id}"}}]}
      - {icon: "{'notifications' if item.id in muted else 'notifications_off'}", label: "{'Unmute' if item.id in muted else 'Mute'}", on_tap: [{toggle_in: {muted: "{item.id}"}}]}
      - {icon: mark_chat_read, label: Mark as read, on_tap: [{update: {var: chats, where: "row.id == item.id", set: {unread: 0}}}]}
      - {icon: archive, label: Archive, on_tap: [{append: {archived: "{item.id}"}}, {toast: Chat archived}]}
      - {icon: delete, label: Delete, on_tap: [{open: confirm_delete}]}
  confirm_delete:
    style: dialog
    title: Delete this chat?
    text: "Messages with {item.name} will be removed from this phone."
    buttons:
      - {label: Cancel}
      - {label: Delete, style: danger, on_tap: [{set: {chats: "[c for c in chats if c.id != item.id]"}}, {toast: Chat deleted}]}
  overflow:
    style: menu
    options:
      - {icon: archive, label: Archived, on_tap: [{go: archived}]}
      - {icon: star_border, label: Starred messages, on_tap: [{toast: No starred messages}]}
      - {icon: settings, label: Settings, on_tap: [{go: settings}]}
screens:
  home:
    title: Chats
    toolbar:
      title: Messages
      actions:
        - {icon: done_all, desc: Mark all as read, id: read_all, on_tap: [{update: {var: chats, where: "row.unread > 0", set: {unread: 0}}}, {toast: All chats marked as read}]}
        - {icon: more_vert, desc: More options, id: overflow, on_tap: [{open: overflow}]}
    body:
      - type: list
        id: chats
        items: "[c for c in chats if c.id in pinned] + [c for c in chats if c.id not in pinned]"
        filter: "item.id not in archived"
        divider: true
        empty: No chats yet. Tap the pencil to start one.
        item:
          avatar: "avatar:{item.name}"
          title: "{item.name}"
          subtitle: "{item.last}"
          meta: "{item.time}"
          badge: "{item.unread}"
        on_tap: [{update: {var: chats, where: "row.id == item.id", set: {unread: 0}}}, {set: {current: "find(chats, item.id)", draft: "''"}}, {go: chat}]
        on_long_press: [{open: chat_menu}]
    fab: {icon: edit, desc: New chat, on_tap: [{set: {contact_query: "''"}}, {go: contacts}]}
  chat:
    title: Conversation
    toolbar:
      title: "{current.name}"
      subtitle: "{'online' if current.id in ['k05', 'k18'] else 'last seen recently'}"
      nav: back
      actions:
        - {icon: call, desc: Voice call, on_tap: [{toast: "Calling {current.name}..."}]}
        - {icon: videocam, desc: Video call, on_tap: [{toast: "Video calling {current.name}..."}]}
    body:
      - type: row
        children:
          - {type: text_field, id: message_field, var: draft, hint: Message, style: outlined, flex: 1}
          - {type: icon, id: send, icon: send, desc: Send, color: primary, on_tap: [{if: "draft.strip() != ''", then: [{set: {msgs: "{msgs + [{'id': 'm' + str(len(msgs) + 1), 'chat': current.id, 'mine': True, 'text': draft.strip(), 'time': 'now'}]}"}}, {update: {var: chats, where: "row.id == current.id", set: {last: "draft.strip()", time: "'now'"}}}, {set: {draft: "''"}}]}]}
      - type: list
        id: thread
        items: "[m for m in msgs if m.chat == current.id][::-1]"
        empty: "Say hello to {current.name}!"
        item:
          icon: "{'north_east' if item.mine else 'south_west'}"
          title: "{item.text}"
          subtitle: "{'You' if item.mine else current.name} · {item.time}"
  contacts:
    title: New chat
    toolbar: {title: Select contact, subtitle: "{len(contacts)} contacts", nav: back}
    body:
      - {type: text_field, id: contact_search, var: contact_query, hint: Search name or number, style: search, icon: search}
      - type: list
        id: contacts
        items: contacts
        filter: "contains(item.name + ' ' + item.phone, contact_query.strip())"
        empty: No contacts found
        item: {avatar: "avatar:{item.name}", title: "{item.name}", subtitle: "{item.phone}"}
        on_tap:
          - {if: "find(chats, item.id) == None", then: [{set: {chats: "[{'id': item.id, 'name': item.name, 'last': '', 'time': 'now', 'unread': 0}] + chats"}}]}
          - {set: {current: "find(chats, item.id)", draft: "''"}}
          - {replace: chat}
  archived:
    title: Archived
    toolbar: {title: Archived, nav: back}
    body:
      - type: list
        id: archived_chats
        items: "[c for c in chats if c.id in archived]"
        empty: No archived chats
        item: {avatar: "avatar:{item.name}", title: "{item.name}", subtitle: "{item.last}", meta: "{item.time}"}
        on_long_press: [{remove: {archived: "{item.id}"}}, {toast: Chat unarchived}]
        on_tap: [{set: {current: item, draft: "''"}}, {go: chat}]
  settings:
    title: Settings
    toolbar: {title: Settings, nav: back}
    body:
      - {type: text, text: Privacy, style: overline, color: primary}
      - {type: switch, id: read_receipts, label: Send read receipts, var: read_receipts}
      - {type: divider}
      - {type: text, text: Notifications, style: overline, color: primary}
      - {type: switch, id: previews, label: Show message previews, var: previews}
      - {type: switch, id: sounds, label: Notification sounds, var: sounds}
