id: flashcards
name: Flashcards
domain: learning
package: org.flashcards.srs
color: "#5E35B1"
start: home
data:
  cards:
    - {id: k1, deck: d1, front: France, back: Paris}
    - {id: k2, deck: d1, front: Japan, back: Tokyo}
    - {id: k3, deck: d1, front: Canada, back: Ottawa}
    - {id: k4, deck: d1, front: Australia, back: Canberra}
    - {id: k5, deck: d1, front: Brazil, back: Brasília}
    - {id: k6, deck: d1, front: Kenya, back: Nairobi}
    - {id: k7, deck: d2, front: "hablar (yo)", back: hablo}
    - {id: k8, deck: d2, front: "comer (tú)", back: comes}
    - {id: k9, deck: d2, front: "vivir (nosotros)", back: vivimos}
    - {id: k10, deck: d2, front: "ser (ellos)", back: son}
    - {id: k11, deck: d3, front: "H2O", back: Water}
    - {id: k12, deck: d3, front: NaCl, back: Sodium chloride (table salt)}
    - {id: k13, deck: d3, front: CO2, back: Carbon dioxide}
    - {id: k14, deck: d4, front: Mitochondria, back: Produces the cell's energy (ATP)}
    - {id: k15, deck: d4, front: Ribosome, back: Builds proteins}
    - {id: k16, deck: d4, front: Nucleus, back: Holds the DNA}
    - {id: k17, deck: d5, front: "1066", back: Battle of Hastings}
    - {id: k18, deck: d5, front: "1492", back: Columbus reaches the Americas}
    - {id: k19, deck: d5, front: "1789", back: Start of the French Revolution}
    - {id: k20, deck: d6, front: arigatou, back: thank you}
    - {id: k21, deck: d6, front: sumimasen, back: excuse me}
state:
  decks:
    - {id: d1, name: World capitals, due: 6, color: "art:globe-blue"}
    - {id: d2, name: Spanish verbs, due: 4, color: "art:verbs-orange"}
    - {id: d3, name: Chemistry formulas, due: 3, color: "art:flask-green"}
    - {id: d4, name: Cell biology, due: 3, color: "art:cell-pink"}
    - {id: d5, name: History dates, due: 3, color: "art:scroll-brown"}
    - {id: d6, name: Japanese phrases, due: 2, color: "art:sakura"}
  current: null
  study: []
  si: 0
  revealed: false
  reviews: []
  new_name: ""
  rename_to: ""
  new_per_day: 20
  show_timer: false
  autoplay: true
  night_reminder: true
  sort: name
modals:
  deck_menu:
    style: menu
    title: "{item.name}"
    options:
      - {icon: edit, label: Rename, on_tap: [{set: {rename_to: "item.name"}}, {open: rename_deck}]}
      - {icon: restart_alt, label: Reset progress, on_tap: [{update: {var: decks, where: "row.id == item.id", set: {due: "len([c for c in cards if c.deck == item.id])"}}}, {toast: Progress reset}]}
      - {icon: delete, label: Delete deck, on_tap: [{open: confirm_delete}]}
  confirm_delete:
    style: dialog
    title: "Delete \"{item.name}\"?"
    text: "The deck and its {len([c for c in cards if c.deck == item.id])} cards will be deleted. This cannot be undone."
    buttons:
      - {label: Cancel}
      - {label: Delete, style: danger, on_tap: [{set: {decks: "[d for d in decks if d.id != item.id]"}}, {toast: Deck deleted}]}
  rename_deck:
    style: dialog
    title: Rename deck
    body:
      - {type: text_field, id: rename_field, var: rename_to, hint: Deck name, style: outlined}
    buttons:
      - {label: Cancel}
      - {label: Save, style: filled, on_tap: [{if: "rename_to.strip() != ''", then: [{update: {var: decks, where: "row.id == item.id", set: {name: "rename_to.strip()"}}}]}]}
  new_deck:
    style: dialog
    title: New deck
    body:
      - {type: text_field, id: new_deck_name, var: new_name, hint: Deck name, style: outlined}
    buttons:
      - {label: Cancel}
      - {label: Create, style: filled, id: create_deck, on_tap: [{if: "new_name.strip() != ''", then: [{set: {decks: "decks + [{'id': 'd' + str(len(decks) + 10), 'name': new_name.strip(), 'due': 0, 'color': 'art:' + new_name.strip()}]"}}, {toast: Deck created}]}]}
  new_per_day_dialog:
    style: dialog
    title: New cards per day
    options:
      - {label: "10", on_tap: [{set: {new_per_day: 10}}]}
      - {label: "20", on_tap: [{set: {new_per_day: 20}}]}
      - {label: "30", on_tap: [{set: {new_per_day: 30}}]}
      - {label: "50", on_tap: [{set: {new_per_day: 50}}]}
    buttons:
      - {label: Cancel}
  sort_menu:
    style: menu
    title: Sort decks
    options:
      - {icon: sort_by_alpha, label: By name, on_tap: [{set: {sort: "'name'"}}]}
      - {icon: schedule, label: By cards due, on_tap: [{set: {sort: "'due'"}}]}
screens:
  home:
    title: Decks
    toolbar:
      title: Decks
      actions:
        - {icon: sort, desc: Sort decks, id: sort_button, on_tap: [{open: sort_menu}]}
        - {icon: settings, desc: Settings, id: settings_button, on_tap: [{go: settings}]}
    body:
      - {type: text, text: "{sum([d.due for d in decks])} cards due today", style: subtitle, color: muted}
      - type: list
        id: decks
        items: "[find(decks, t[-1]) for t in sorted([[x.name, x.id] if sort == 'name' else [0 - x.due, x.name, x.id] for x in decks])]"
        style: media
        divider: true
        empty: No decks. Tap + to create one.
        item:
          image: "{item.color}"
          title: "{item.name}"
          subtitle: "{item.due} due · {len([c for c in cards if c.deck == item.id])} cards"
        on_tap: [{set: {current: item}}, {go: deck}]
        on_long_press: [{open: deck_menu}]
    fab: {icon: add, desc: New deck, on_tap: [{set: {new_name: "''"}}, {open: new_deck}]}
  deck:
    title: Deck
    toolbar:
      title: "{current.name}"
      nav: back
    body:
      - {type: text, text: "{find(decks, current.id).due} cards due · {len([c for c in cards if c.deck == current.id])} in total", style: subtitle}
      - {type: button, id: study_now, label: Study now, icon: play_arrow, full_width: true, on_tap: [{set: {study: "[c for c in cards if c.deck == current.id]", si: 0, revealed: false}}, {go: study}]}
      - {type: text, text: Cards, style: title}
      - type: list
        id: cards
        items: "[c for c in cards if c.deck == current.id]"
        divider: true
        empty: This deck has no cards yet
        item: {title: "{item.front}", subtitle: "{item.back}"}
  study:
    title: Study
    toolbar:
      title: "{current.name}"
      subtitle: "Card {si + 1} of {len(study)}"
      nav: {icon: close, desc: Stop studying, on_tap: [back]}
    body:
      - {type: page_indicator, count: "len(study)", var: si}
      - type: card
        id: card_face
        children:
          - {type: text, text: "{study[si].front if study else ''}", style: headline, align: center}
          - {type: divider, visible: revealed}
          - {type: text, visible: revealed, text: "{study[si].back if study else ''}", style: title, align: center, color: primary}
      - {type: button, id: show_answer, visible: "not revealed", label: Show answer, full_width: true, on_tap: [{set: {revealed: true}}]}
      - type: row
        visible: revealed
        justify: between
        children:
          - {type: button, id: grade_again, label: Again, style: outlined, on_tap: [{append: {reviews: "{study[si].id + ':again'}"}}, {if: "si + 1 < len(study)", then: [{increment: {si: 1}}, {set: {revealed: false}}], else: [{replace: study_done}]}]}
          - {type: button, id: grade_hard, label: Hard, style: outlined, on_tap: [{append: {reviews: "{study[si].id + ':hard'}"}}, {if: "si + 1 < len(study)", then: [{increment: {si: 1}}, {set: {revealed: false}}], else: [{replace: study_done}]}]}
          - {type: button, id: grade_good, label: Good, style: tonal, on_tap: [{append: {reviews: "{study[si].id + ':good'}"}}, {update: {var: decks, where: "row.id == current.id and row.due > 0", set: {due: "row.due - 1"}}}, {if: "si + 1 < len(study)", then: [{increment: {si: 1}}, {set: {revealed: false}}], else: [{replace: study_done}]}]}
          - {type: button, id: grade_easy, label: Easy, style: tonal, on_tap: [{append: {reviews: "{study[si].id + ':easy'}"}}, {update: {var: decks, where: "row.id == current.id and row.due > 0", set: {due: "row.due - 1"}}}, {if: "si + 1 < len(study)", then: [{increment: {si: 1}}, {set: {revealed: false}}], else: [{replace: study_done}]}]}
  study_done:
    title: Done
    toolbar: {title: "{current.name}", nav: back}
    body:
      - {type: icon, icon: celebration, size: 72, color: primary}
      - {type: text, text: "Congratulations! You have finished this deck for now.", style: headline, align: center}
      - {type: button, label: Back to decks, full_width: true, on_tap: [home]}
  settings:
    title: Settings
    toolbar: {title: Settings, nav: back}
    body:
      - {type: text, text: Daily limits, style: overline, color: primary}
      - {type: text_button, id: new_per_day, label: "New cards per day: {new_per_day}", icon: tune, on_tap: [{open: new_per_day_dialog}]}
      - {type: divider}
      - {type: text, text: Review, style: overline, color: primary}
      - {type: switch, id: show_timer, label: Show answer timer, var: show_timer}
      - {type: switch, id: autoplay, label: Play audio automatically, var: autoplay}
      - {type: checkbox, id: night_reminder, label: Remind me at 8 pm if cards are due, var: night_reminder}
