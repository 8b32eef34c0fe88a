id: campus
name: Campus
domain: learning
package: edu.campus.mobile
color: "#283593"
start: home
data:
  courses:
    - {id: c1, title: Python for Everybody, school: University of Michigan, teacher: Dr. Charles Severance, image: "art:python-snake", hours: 19, level: Beginner, rating: 4.8, topic: Computer science}
    - {id: c2, title: Machine Learning Foundations, school: Stanford Online, teacher: Prof. Andrea Ng-Lopez, image: "art:neural-net", hours: 33, level: Intermediate, rating: 4.9, topic: Data science}
    - {id: c3, title: The Science of Well-Being, school: Yale University, teacher: Prof. Laurie Santos, image: "art:sunrise-mind", hours: 12, level: Beginner, rating: 4.9, topic: Psychology}
    - {id: c4, title: Introduction to Astronomy, school: Duke University, teacher: Dr. Ronen Plesser, image: "art:galaxy-spiral", hours: 22, level: Beginner, rating: 4.7, topic: Physical science}
    - {id: c5, title: Financial Markets, school: Yale University, teacher: Prof. Robert Shiller, image: "art:stock-chart", hours: 30, level: Beginner, rating: 4.8, topic: Business}
    - {id: c6, title: Learning How to Learn, school: McMaster University, teacher: Dr. Barbara Oakley, image: "art:brain-gears", hours: 15, level: Beginner, rating: 4.8, topic: Personal development}
    - {id: c7, title: Graphic Design Basics, school: CalArts, teacher: Anther Kiley, image: "art:color-shapes", hours: 18, level: Beginner, rating: 4.7, topic: Arts}
    - {id: c8, title: Introduction to Philosophy, school: University of Edinburgh, teacher: Dr. Dave Ward, image: "art:thinker-bust", hours: 16, level: Beginner, rating: 4.6, topic: Humanities}
    - {id: c9, title: Data Structures and Algorithms, school: UC San Diego, teacher: Prof. Pavel Pevzner, image: "art:tree-graph", hours: 40, level: Advanced, rating: 4.6, topic: Computer science}
    - {id: c10, title: Climate Change and Energy, school: University of Copenhagen, teacher: Dr. Katherine Richardson, image: "art:wind-turbines", hours: 14, level: Beginner, rating: 4.7, topic: Physical science}
    - {id: c11, title: Spanish for Beginners, school: UC Davis, teacher: Prof. Elena Ruiz, image: "art:tapas-colors", hours: 20, level: Beginner, rating: 4.5, topic: Languages}
    - {id: c12, title: Nutrition and Health, school: Wageningen University, teacher: Dr. Sander Kersten, image: "art:green-leaves", hours: 11, level: Beginner, rating: 4.6, topic: Health}
  lectures:
    - {id: c1l1, course: c1, n: 1, title: "Why program?", minutes: 11}
    - {id: c1l2, course: c1, n: 2, title: Installing Python, minutes: 8}
    - {id: c1l3, course: c1, n: 3, title: Variables and expressions, minutes: 14}
    - {id: c1l4, course: c1, n: 4, title: Conditional execution, minutes: 16}
    - {id: c1l5, course: c1, n: 5, title: Functions, minutes: 18}
    - {id: c1l6, course: c1, n: 6, title: Loops and iteration, minutes: 21}
    - {id: c1l7, course: c1, n: 7, title: Strings, minutes: 15}
    - {id: c1l8, course: c1, n: 8, title: Files, minutes: 12}
    - {id: c2l1, course: c2, n: 1, title: "What is machine learning?", minutes: 9}
    - {id: c2l2, course: c2, n: 2, title: Linear regression, minutes: 22}
    - {id: c2l3, course: c2, n: 3, title: Gradient descent, minutes: 19}
    - {id: c2l4, course: c2, n: 4, title: Logistic regression, minutes: 17}
    - {id: c2l5, course: c2, n: 5, title: Overfitting and regularisation, minutes: 24}
    - {id: c2l6, course: c2, n: 6, title: Neural networks, minutes: 28}
    - {id: c3l1, course: c3, n: 1, title: Misconceptions about happiness, minutes: 13}
    - {id: c3l2, course: c3, n: 2, title: Why our expectations are so bad, minutes: 17}
    - {id: c3l3, course: c3, n: 3, title: Overcoming our biases, minutes: 15}
    - {id: c3l4, course: c3, n: 4, title: Rewirements to increase happiness, minutes: 20}
    - {id: c4l1, course: c4, n: 1, title: The night sky, minutes: 14}
    - {id: c4l2, course: c4, n: 2, title: Gravity and orbits, minutes: 18}
    - {id: c4l3, course: c4, n: 3, title: Light and telescopes, minutes: 16}
    - {id: c4l4, course: c4, n: 4, title: The life of stars, minutes: 21}
    - {id: c5l1, course: c5, n: 1, title: Risk and financial crises, minutes: 25}
    - {id: c5l2, course: c5, n: 2, title: Insurance, minutes: 19}
    - {id: c6l1, course: c6, n: 1, title: Focused versus diffuse thinking, minutes: 10}
    - {id: c6l2, course: c6, n: 2, title: Chunking, minutes: 12}
    - {id: c6l3, course: c6, n: 3, title: Procrastination and memory, minutes: 14}
state:
  enrolled: [c1, c2, c3, c6]
  saved_courses: [c8, c10]
  done: [c1l1, c1l2, c1l3, c2l1, c3l1, c3l2, c3l3, c3l4, c6l1, c6l2, c6l3]
  finished: [c6]
  bookmarks: []
  home_tab: progress
  course_tab: lectures
  current: null
  lecture: null
  query: ""
  topic: All
  notes: []
  note_draft: ""
  wifi_only: true
  reminders: false
  captions: true
  speed: "1x"
modals:
  enroll_dialog:
    style: dialog
    title: "Enroll in {current.title}?"
    text: "Free to audit. {current.hours} hours of video from {current.school}. You can unenroll at any time."
    buttons:
      - {label: Not now}
      - {label: Enroll for free, style: filled, id: confirm_enroll, on_tap: [{append: {enrolled: "{current.id}"}}, {toast: "You're enrolled!"}]}
  speed_dialog:
    style: menu
    title: Playback speed
    options:
      - {label: 0.75x, on_tap: [{set: {speed: "'0.75x'"}}]}
      - {label: Normal, on_tap: [{set: {speed: "'1x'"}}]}
      - {label: 1.25x, on_tap: [{set: {speed: "'1.25x'"}}]}
      - {label: 1.5x, on_tap: [{set: {speed: "'1.5x'"}}]}
      - {label: 2x, on_tap: [{set: {speed: "'2x'"}}]}
  course_menu:
    style: menu
    title: "{item.title}"
    options:
      - {icon: "{'bookmark' if item.id in saved_courses else 'bookmark_border'}", label: "{'Remove from saved' if item.id in saved_courses else 'Save for later'}", on_tap: [{toggle_in: {saved_courses: "{item.id}"}}]}
      - {icon: share, label: Share course, on_tap: [{toast: Link copied}]}
      - {icon: logout, label: Unenroll, on_tap: [{remove: {enrolled: "{item.id}"}}, {toast: "Unenrolled from {item.title}"}]}
screens:
  home:
    title: My learning
    toolbar:
      title: My learning
      style: large
      nav: menu
      actions:
        - {icon: notifications_none, desc: Notifications, on_tap: [{toast: "No new notifications"}]}
    drawer:
      header: {title: Sam Rivera, subtitle: "{len(enrolled)} courses · {len(done)} lectures done", avatar: "avatar:sam-student"}
      items:
        - {icon: school, label: My learning, on_tap: []}
        - {icon: explore, label: Explore, on_tap: [{go: explore}]}
        - {icon: bookmarks, label: Bookmarked lectures, on_tap: [{go: bookmarks}]}
        - {icon: settings, label: Settings, id: drawer_settings, on_tap: [{go: settings}]}
    tabs:
      var: home_tab
      items:
        - {label: In progress, value: progress}
        - {label: Saved, value: saved}
        - {label: Completed, value: completed}
    body:
      - type: list
        id: my_courses
        items: "[c for c in courses if (home_tab == 'progress' and c.id in enrolled and c.id not in finished) or (home_tab == 'saved' and c.id in saved_courses) or (home_tab == 'completed' and c.id in finished)]"
        style: media
        divider: true
        empty: "{'Courses you save appear here' if home_tab == 'saved' else 'Nothing here yet'}"
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.school} · {len([l for l in lectures if l.course == item.id and l.id in done])}/{len([l for l in lectures if l.course == item.id])} lectures"
        on_tap: [{set: {current: item, course_tab: "'lectures'"}}, {go: course}]
        on_long_press: [{open: course_menu}]
    bottom_nav: &nav
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: explore, label: Explore, screen: explore}
        - {icon: bookmarks, label: Bookmarks, screen: bookmarks}
  explore:
    title: Explore
    toolbar: {title: Explore}
    body:
      - {type: text_field, id: course_search, var: query, hint: "What do you want to learn?", style: search, icon: search}
      - type: chips
        var: topic
        items:
          - {label: All, value: All}
          - {label: Computer science, value: Computer science}
          - {label: Business, value: Business}
          - {label: Physical science, value: Physical science}
          - {label: Arts, value: Arts}
      - type: list
        id: catalog
        items: courses
        filter: "(topic == 'All' or item.topic == topic) and contains(item.title + ' ' + item.school + ' ' + item.topic, query.strip())"
        style: media
        divider: true
        empty: No courses match your search
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.school} · {item.level} · {item.rating} stars"
          meta: "{'Enrolled' if item.id in enrolled else str(item.hours) + ' h'}"
        on_tap: [{set: {current: item, course_tab: "'about'"}}, {go: course}]
    bottom_nav: *nav
  course:
    title: Course
    toolbar:
      title: "{current.title}"
      nav: back
      actions:
        - {icon: "{'bookmark' if current.id in saved_courses else 'bookmark_border'}", desc: "{'Remove from saved' if current.id in saved_courses else 'Save course'}", id: save_course, on_tap: [{toggle_in: {saved_courses: "{current.id}"}}]}
    tabs:
      var: course_tab
      items:
        - {label: Lectures, value: lectures}
        - {label: About, value: about}
    body:
      - {type: image, image: "{current.image}", height: 140, visible: "course_tab == 'about'"}
      - {type: text, text: "{current.school} · {current.teacher}", style: caption, color: muted}
      - {type: text, visible: "current.id in enrolled", text: "{len([l for l in lectures if l.course == current.id and l.id in done])} of {len([l for l in lectures if l.course == current.id])} lectures complete", style: label, color: primary}
      - {type: button, id: enroll, visible: "current.id not in enrolled", label: Enroll, full_width: true, on_tap: [{open: enroll_dialog}]}
      - {type: text, visible: "course_tab == 'about'", text: "{current.level} level · about {current.hours} hours · rated {current.rating} by learners. Topic: {current.topic}.", style: body}
      - type: list
        id: lectures
        visible: "course_tab == 'lectures'"
        items: "[l for l in lectures if l.course == current.id]"
        divider: true
        item:
          icon: "{'check_circle' if item.id in done else 'play_circle_outline'}"
          title: "{item.n}. {item.title}"
          subtitle: "{item.minutes} min"
          trailing: {icon: "{'bookmark' if item.id in bookmarks else 'bookmark_border'}", desc: "{'Remove bookmark' if item.id in bookmarks else 'Bookmark'}", on_tap: [{toggle_in: {bookmarks: "{item.id}"}}]}
        on_tap: [{if: "current.id in enrolled", then: [{set: {lecture: item, note_draft: "''"}}, {go: lecture}], else: [{toast: Enroll to watch the lectures}]}]
  lecture:
    title: Lecture
    toolbar:
      title: "{lecture.n}. {lecture.title}"
      subtitle: "{current.title}"
      nav: back
      actions:
        - {icon: speed, desc: Playback speed, id: speed_button, on_tap: [{open: speed_dialog}]}
        - {icon: "{'bookmark' if lecture.id in bookmarks else 'bookmark_border'}", desc: "{'Remove bookmark' if lecture.id in bookmarks else 'Bookmark'}", on_tap: [{toggle_in: {bookmarks: "{lecture.id}"}}]}
    body:
      - {type: image, id: video, image: "{current.image}", height: 200, desc: Play video, on_tap: [{toast: "Playing at {speed}"}]}
      - {type: text, text: "{lecture.minutes} min · speed {speed}", style: caption, color: muted}
      - {type: button, id: mark_complete, label: "{'Completed' if lecture.id in done else 'Mark as complete'}", icon: "{'check' if lecture.id in done else 'done_outline'}", style: tonal, full_width: true, on_tap: [{if: "lecture.id not in done", then: [{append: {done: "{lecture.id}"}}, {toast: Lecture completed}]}]}
      - {type: text, text: My notes, style: title}
      - type: row
        children:
          - {type: text_field, id: note_field, var: note_draft, hint: Write a note for this lecture, style: outlined, flex: 1}
          - {type: icon, id: save_note, icon: send, desc: Save note, color: primary, on_tap: [{if: "note_draft.strip() != ''", then: [{set: {notes: "{notes + [{'lecture': lecture.id, 'text': note_draft.strip()}]}", note_draft: "''"}}, {toast: Note saved}]}]}
      - type: list
        id: lecture_notes
        items: "[n for n in notes if n.lecture == lecture.id]"
        empty: No notes yet
        item: {icon: sticky_note_2, title: "{item.text}"}
  bookmarks:
    title: Bookmarks
    toolbar: {title: Bookmarked lectures}
    body:
      - type: list
        id: bookmark_list
        items: "[l for l in lectures if l.id in bookmarks]"
        empty: Bookmark lectures to find them quickly
        item: {icon: bookmark, title: "{item.title}", subtitle: "{find(courses, item.course).title}"}
        on_tap: [{set: {current: "find(courses, item.course)", lecture: item, note_draft: "''"}}, {go: lecture}]
    bottom_nav: *nav
  settings:
    title: Settings
    toolbar: {title: Settings, nav: back}
    body:
      - {type: switch, id: wifi_only, label: Download videos on Wi-Fi only, var: wifi_only}
      - {type: switch, id: reminders, label: Learning reminders, var: reminders}
      - {type: switch, id: captions, label: Show captions, var: captions}
