id: lingo
name: Lingo
domain: learning
package: app.lingo.languages
color: "#43A047"
start: home
data:
  lessons:
    - {id: l1, unit: 1, title: Greetings, icon: waving_hand, words: 8}
    - {id: l2, unit: 1, title: Introductions, icon: badge, words: 10}
    - {id: l3, unit: 1, title: Numbers 1-20, icon: pin, words: 20}
    - {id: l4, unit: 2, title: Food & drink, icon: restaurant, words: 12}
    - {id: l5, unit: 2, title: At the café, icon: local_cafe, words: 9}
    - {id: l6, unit: 2, title: Family, icon: family_restroom, words: 11}
    - {id: l7, unit: 3, title: Getting around, icon: directions_bus, words: 14}
    - {id: l8, unit: 3, title: At the hotel, icon: hotel, words: 10}
    - {id: l9, unit: 3, title: Weather, icon: wb_sunny, words: 9}
  questions:
    - {id: q1, lesson: l4, prompt: "How do you say \"the apple\"?", options: [{id: a, text: el pan}, {id: b, text: la manzana}, {id: c, text: el queso}, {id: d, text: la leche}], answer: b}
    - {id: q2, lesson: l4, prompt: "What does \"el agua\" mean?", options: [{id: a, text: the wine}, {id: b, text: the juice}, {id: c, text: the water}, {id: d, text: the coffee}], answer: c}
    - {id: q3, lesson: l5, prompt: "How do you order \"a coffee with milk\"?", options: [{id: a, text: un café con leche}, {id: b, text: un té solo}, {id: c, text: una cerveza}, {id: d, text: un zumo}], answer: a}
    - {id: q4, lesson: l5, prompt: "What does \"la cuenta, por favor\" mean?", options: [{id: a, text: the menu, please}, {id: b, text: the bill, please}, {id: c, text: a table, please}, {id: d, text: the toilet, please}], answer: b}
    - {id: q5, lesson: l1, prompt: "How do you say \"good morning\"?", options: [{id: a, text: buenas noches}, {id: b, text: hasta luego}, {id: c, text: buenos días}, {id: d, text: adiós}], answer: c}
    - {id: q6, lesson: l1, prompt: "What does \"gracias\" mean?", options: [{id: a, text: please}, {id: b, text: thank you}, {id: c, text: sorry}, {id: d, text: hello}], answer: b}
    - {id: q7, lesson: l2, prompt: "How do you say \"my name is\"?", options: [{id: a, text: me llamo}, {id: b, text: tengo}, {id: c, text: soy de}, {id: d, text: vivo en}], answer: a}
    - {id: q8, lesson: l3, prompt: "What number is \"quince\"?", options: [{id: a, text: "5"}, {id: b, text: "50"}, {id: c, text: "15"}, {id: d, text: "14"}], answer: c}
  words:
    - {id: w01, es: hola, en: hello, topic: Greetings}
    - {id: w02, es: buenos días, en: good morning, topic: Greetings}
    - {id: w03, es: gracias, en: thank you, topic: Greetings}
    - {id: w04, es: la manzana, en: the apple, topic: Food}
    - {id: w05, es: el pan, en: the bread, topic: Food}
    - {id: w06, es: el queso, en: the cheese, topic: Food}
    - {id: w07, es: el agua, en: the water, topic: Food}
    - {id: w08, es: la leche, en: the milk, topic: Food}
    - {id: w09, es: el perro, en: the dog, topic: Animals}
    - {id: w10, es: el gato, en: the cat, topic: Animals}
    - {id: w11, es: la biblioteca, en: the library, topic: Places}
    - {id: w12, es: la estación, en: the station, topic: Places}
    - {id: w13, es: el hermano, en: the brother, topic: Family}
    - {id: w14, es: la abuela, en: the grandmother, topic: Family}
    - {id: w15, es: mañana, en: tomorrow, topic: Time}
    - {id: w16, es: el billete, en: the ticket, topic: Travel}
    - {id: w17, es: la playa, en: the beach, topic: Places}
    - {id: w18, es: lluvia, en: rain, topic: Weather}
  courses:
    - {id: es, name: Spanish}
    - {id: fr, name: French}
    - {id: de, name: German}
    - {id: it, name: Italian}
    - {id: ja, name: Japanese}
state:
  course: es
  completed: [l1, l2, l3]
  current: null
  quiz: []
  qi: 0
  picked: null
  score: 0
  results: []
  starred: []
  word_query: ""
  daily_goal: 10
  xp: 1340
  streak: 12
  sound_effects: true
  reminders: true
  listening: true
modals:
  streak:
    style: dialog
    title: "{streak} day streak!"
    text: "You've practised every day since the 3rd. Do a lesson today to keep your streak alive."
    buttons:
      - {label: Got it}
  goal_dialog:
    style: dialog
    title: Daily goal
    text: How much do you want to practise each day?
    options:
      - {label: "Casual · 5 min a day", on_tap: [{set: {daily_goal: 5}}]}
      - {label: "Regular · 10 min a day", on_tap: [{set: {daily_goal: 10}}]}
      - {label: "Serious · 15 min a day", on_tap: [{set: {daily_goal: 15}}]}
      - {label: "Intense · 20 min a day", on_tap: [{set: {daily_goal: 20}}]}
    buttons:
      - {label: Cancel}
  course_dialog:
    style: sheet
    title: Choose a course
    options:
      - {label: Spanish, icon: translate, on_tap: [{set: {course: "'es'"}}, {toast: Switched to Spanish}]}
      - {label: French, icon: translate, on_tap: [{set: {course: "'fr'"}}, {toast: Switched to French}]}
      - {label: German, icon: translate, on_tap: [{set: {course: "'de'"}}, {toast: Switched to German}]}
      - {label: Italian, icon: translate, on_tap: [{set: {course: "'it'"}}, {toast: Switched to Italian}]}
      - {label: Japanese, icon: translate, on_tap: [{set: {course: "'ja'"}}, {toast: Switched to Japanese}]}
  quit_lesson:
    style: dialog
    title: Quit the lesson?
    text: You will lose your progress in this lesson.
    buttons:
      - {label: Keep learning}
      - {label: Quit, style: danger, on_tap: [back]}
  locked:
    style: dialog
    title: "{item.title} is locked"
    text: Finish the lessons before it to unlock it.
    buttons:
      - {label: OK}
screens:
  home:
    title: Learn
    toolbar:
      title: "{find(courses, course).name}"
      subtitle: "{xp} XP"
      actions:
        - {icon: local_fire_department, desc: Streak, id: streak_button, badge: "{streak}", on_tap: [{open: streak}]}
        - {icon: emoji_events, desc: Leaderboard, on_tap: [{toast: "You are 4th in the Sapphire league"}]}
    body:
      - {type: text, text: "Daily goal: {daily_goal} min · Unit {max([x.unit for x in lessons if x.id in completed] + [1])}", style: caption, color: muted}
      - type: list
        id: lessons
        items: lessons
        divider: true
        item:
          icon: "{'check_circle' if item.id in completed else item.icon if item.id == [x.id for x in lessons if x.id not in completed][0] else 'lock'}"
          title: "{item.title}"
          subtitle: "Unit {item.unit} · {item.words} words · {'done' if item.id in completed else 'start' if item.id == [x.id for x in lessons if x.id not in completed][0] else 'locked'}"
        on_tap:
          - if: "item.id in completed or item.id == [x.id for x in lessons if x.id not in completed][0]"
            then: [{set: {current: item, quiz: "[q for q in questions if q.lesson == item.id]", qi: 0, picked: null, score: 0}}, {go: lesson}]
            else: [{open: locked}]
    bottom_nav: &nav
      items:
        - {icon: school, label: Learn, screen: home}
        - {icon: style, label: Words, screen: words}
        - {icon: person, label: Profile, screen: profile}
  lesson:
    title: Lesson
    toolbar:
      title: "{current.title}"
      subtitle: "Question {qi + 1} of {len(quiz)}"
      nav: {icon: close, desc: Quit lesson, on_tap: [{open: quit_lesson}]}
    body:
      - {type: page_indicator, count: "len(quiz)", var: qi}
      - {type: text, text: "{quiz[qi].prompt if quiz else 'No questions yet'}", style: headline}
      - type: list
        id: options
        items: "quiz[qi].options if quiz else []"
        item:
          icon: "{'radio_button_checked' if picked == item.id else 'radio_button_unchecked'}"
          title: "{item.text}"
        on_tap: [{set: {picked: "item.id"}}]
      - type: button
        id: check
        label: Check
        full_width: true
        enabled: "picked != None"
        on_tap:
          - if: "picked == quiz[qi].answer"
            then: [{increment: {score: 1}}, {toast: "Correct!"}]
            else: [{toast: "Not quite. The answer was: {[o.text for o in quiz[qi].options if o.id == quiz[qi].answer][0]}"}]
          - {append: {results: "{quiz[qi].id + (':right' if picked == quiz[qi].answer else ':wrong')}"}}
          - if: "qi + 1 < len(quiz)"
            then: [{increment: {qi: 1}}, {set: {picked: null}}]
            else: [{if: "current.id not in completed", then: [{append: {completed: "{current.id}"}}]}, {increment: {xp: "10 * score"}}, {replace: lesson_done}]
  lesson_done:
    title: Lesson complete
    toolbar: {title: Lesson complete, nav: {icon: close, desc: Close, on_tap: [home]}}
    body:
      - {type: icon, icon: emoji_events, size: 80, color: primary}
      - {type: text, text: "You got {score} of {len(quiz)} right!", style: headline, align: center}
      - {type: text, text: "+{10 * score} XP", style: title, align: center, color: primary}
      - {type: button, id: continue, label: Continue, full_width: true, on_tap: [home]}
  words:
    title: Words
    toolbar: {title: "Your words ({len(words)})"}
    body:
      - {type: text_field, id: word_search, var: word_query, hint: Search in Spanish or English, style: search, icon: search}
      - type: list
        id: word_list
        items: words
        filter: "contains(item.es + ' ' + item.en, word_query.strip())"
        divider: true
        empty: No words match
        item:
          title: "{item.es}"
          subtitle: "{item.en} · {item.topic}"
          trailing: {icon: "{'star' if item.id in starred else 'star_border'}", desc: "{'Unstar' if item.id in starred else 'Star'}", on_tap: [{toggle_in: {starred: "{item.id}"}}]}
        on_tap: [{toast: "{item.es}: {item.en}"}]
    bottom_nav: *nav
  profile:
    title: Profile
    toolbar: {title: Profile}
    body:
      - type: row
        children:
          - {type: image, image: "avatar:sam-learner", width: 64, height: 64, shape: circle}
          - type: column
            flex: 1
            children:
              - {type: text, text: Sam Rivera, style: title}
              - {type: text, text: "Joined March 2024 · {streak} day streak · {xp} XP", style: caption, color: muted}
      - {type: divider}
      - {type: text_button, id: daily_goal, label: "Daily goal: {daily_goal} min", icon: flag, on_tap: [{open: goal_dialog}]}
      - {type: text_button, id: course_button, label: "Course: {find(courses, course).name}", icon: translate, on_tap: [{open: course_dialog}]}
      - {type: divider}
      - {type: switch, id: sound_effects, label: Sound effects, var: sound_effects}
      - {type: switch, id: reminders, label: Practice reminders, var: reminders}
      - {type: switch, id: listening, label: Listening exercises, var: listening}
    bottom_nav: *nav
