id: headlines
name: Headlines
domain: news
package: com.headlines.magazine
color: "#1B3A57"
start: home
data:
  stories:
    - {id: h01, section: world, top: true, title: "Ceasefire talks resume in Geneva as envoys arrive", source: The Courier, author: Amira Haddad, minutes: 6, time: 1h ago, image: "photo:geneva-lake", summary: "Diplomats from both sides met for the first time in three months."}
    - {id: h02, section: science, top: true, title: "Coral reefs show surprising recovery after record heat", source: Field Notes, author: Tomas Reyes, minutes: 8, time: 2h ago, image: "photo:coral-reef", summary: "Divers found new growth on reefs that bleached two summers ago."}
    - {id: h03, section: business, top: true, title: "Chipmaker shares jump 12% on strong data-centre demand", source: Capital Review, author: Priya Natarajan, minutes: 4, time: 3h ago, image: "photo:server-hall", summary: "Quarterly revenue beat forecasts for the fifth time in a row."}
    - {id: h04, section: tech, top: true, title: "The quiet return of the flip phone", source: Circuit, author: Jonas Berg, minutes: 7, time: 3h ago, image: "photo:flip-phone", summary: "Why a generation raised on smartphones is buying devices that do less."}
    - {id: h05, section: culture, top: true, title: "A 400-year-old shipwreck opens to museum visitors", source: The Courier, author: Elena Rossi, minutes: 5, time: 4h ago, image: "photo:old-harbour", summary: "The oak hull was raised from the harbour mud in 2019."}
    - {id: h06, section: world, top: true, title: "Wildfire smoke drifts across three states, closing schools", source: Wire Report, author: Farhan Ahmed, minutes: 3, time: 5h ago, image: "photo:hazy-hills", summary: "Air quality alerts stay in place until the wind turns on Friday."}
    - {id: h07, section: science, top: true, title: "Iceland's Reykjanes volcano erupts for the ninth time", source: Field Notes, author: Grace Liu, minutes: 6, time: 6h ago, image: "photo:lava-field", summary: "The fissure opened at night, far from the evacuated fishing town of Grindavik."}
    - {id: h08, section: business, top: true, title: "Why your grocery bill stopped falling", source: Capital Review, author: Marcus Webb, minutes: 9, time: 7h ago, image: "photo:market-stall", summary: "Food prices levelled off, but shipping and wages keep them high."}
    - {id: h09, section: tech, top: true, title: "City buses in Oslo go fully electric", source: Circuit, author: Ingrid Dahl, minutes: 4, time: 8h ago, image: "photo:city-bus", summary: "The last diesel bus made its final trip on Sunday night."}
    - {id: h10, section: culture, top: true, title: "The jazz club that never closed, even in the blackout", source: Weekend, author: Calvin Brooks, minutes: 11, time: 9h ago, image: "photo:night-street", summary: "Sixty years of music in a basement on Harlow Street."}
    - {id: h11, section: world, top: false, title: "Island nation votes to move its capital inland", source: Wire Report, author: Leilani Kahale, minutes: 5, time: 10h ago, image: "photo:island-coast", summary: "Rising seas forced a decision that took a decade to make."}
    - {id: h12, section: business, top: false, title: "Small bakeries band together to buy flour in bulk", source: Capital Review, author: Sofia Marin, minutes: 4, time: 11h ago, image: "photo:bakery", summary: "A co-op of 40 shops cut its costs by a fifth."}
    - {id: h13, section: tech, top: false, title: "Password managers, compared: which one should you trust?", source: Circuit, author: Daniel Kim, minutes: 12, time: 12h ago, image: "photo:keyboard-desk", summary: "We tested seven apps for security, price and ease of use."}
    - {id: h14, section: science, top: false, title: "Deep-sea mining: what we know about the ocean floor", source: Field Notes, author: Hannah Olsen, minutes: 10, time: 1d ago, image: "photo:deep-ocean", summary: "Scientists warn that the seabed recovers over centuries, not years."}
    - {id: h15, section: culture, top: false, title: "Review: a quiet, devastating novel about two sisters", source: Weekend, author: Noor Aziz, minutes: 6, time: 1d ago, image: "photo:book-shelf", summary: "The debut that booksellers cannot stop recommending."}
    - {id: h16, section: science, top: false, title: "Your sleep tracker might be wrong, study says", source: Field Notes, author: Oliver Grant, minutes: 5, time: 1d ago, image: "photo:bedroom-night", summary: "Wrist devices overestimated deep sleep by up to 40 minutes."}
    - {id: h17, section: world, top: false, title: "Alpine village bans cars from its old town", source: The Courier, author: Lukas Meier, minutes: 4, time: 2d ago, image: "photo:alpine-village", summary: "Residents voted 61% in favour after a summer trial."}
    - {id: h18, section: tech, top: false, title: "Can a heat pump keep you warm at minus 25?", source: Circuit, author: Mei Tanaka, minutes: 14, time: 2d ago, image: "photo:snowy-house", summary: "Engineers in Finland tested six heat pumps through the coldest week of the winter."}
  leads: {top: h02, world: h01, business: h03, tech: h04, science: h07, culture: h05}
state:
  section: top
  current: null
  saved: []
  read: []
  hidden: []
  muted: []
  query: ""
  comment_draft: ""
  comments:
    - {id: c1, story: h02, author: Marta S., text: "Finally some good news about the reefs."}
    - {id: c2, story: h02, author: reefdiver88, text: "I dived there last spring, the colours are coming back."}
    - {id: c3, story: h04, author: Kenji, text: "I switched last year and I read more books now."}
  text_size: Medium
  alerts_breaking: true
  daily_briefing: true
  autoplay_video: false
  offline_reading: false
  followed: [science, tech]
modals:
  story_menu:
    style: menu
    title: "{item.title}"
    options:
      - {icon: "{'bookmark' if item.id in saved else 'bookmark_border'}", label: "{'Remove from saved' if item.id in saved else 'Save for later'}", on_tap: [{toggle_in: {saved: "{item.id}"}}]}
      - {icon: share, label: Share, on_tap: [{open: share_sheet}]}
      - {icon: visibility_off, label: Hide this story, on_tap: [{append: {hidden: "{item.id}"}}, {toast: Story hidden}]}
      - {icon: block, label: "Mute {item.source}", on_tap: [{open: confirm_mute}]}
  lead_menu:
    style: menu
    title: "{current.title}"
    options:
      - {icon: "{'bookmark' if current.id in saved else 'bookmark_border'}", label: "{'Remove from saved' if current.id in saved else 'Save for later'}", on_tap: [{toggle_in: {saved: "{current.id}"}}]}
      - {icon: share, label: Share, on_tap: [{open: share_sheet}]}
      - {icon: visibility_off, label: Hide this story, on_tap: [{append: {hidden: "{current.id}"}}, {toast: Story hidden}]}
  confirm_mute:
    style: dialog
    title: "Mute {item.source}?"
    text: "You won't see stories from {item.source} in your feed. You can undo this in Settings."
    buttons:
      - {label: Cancel}
      - {label: Mute, on_tap: [{append: {muted: "{item.source}"}}, {toast: "{item.source} muted"}]}
  share_sheet:
    style: sheet
    title: Share story
    options:
      - {icon: content_copy, label: Copy link, on_tap: [{toast: Link copied}]}
      - {icon: chat, label: Messages, on_tap: [{toast: Shared to Messages}]}
      - {icon: mail, label: Email, on_tap: [{toast: Shared by email}]}
  text_size_dialog:
    style: dialog
    title: Text size
    options:
      - {label: Small, on_tap: [{set: {text_size: "'Small'"}}]}
      - {label: Medium, on_tap: [{set: {text_size: "'Medium'"}}]}
      - {label: Large, on_tap: [{set: {text_size: "'Large'"}}]}
      - {label: Extra large, on_tap: [{set: {text_size: "'Extra large'"}}]}
    buttons:
      - {label: Cancel}
screens:
  home:
    title: Front page
    toolbar:
      title: Headlines
      subtitle: "{'Today' if section == 'top' else section.title()} · Thursday 14 March"
      style: large
      nav: menu
      actions:
        - {icon: search, desc: Search, id: search_button, on_tap: [{set: {query: "''"}}, {go: search}]}
        - {icon: account_circle, desc: Account, on_tap: [{toast: "Signed in as Sam"}]}
    drawer:
      header: {title: Headlines, subtitle: "Good morning, Sam", avatar: "avatar:sam-reader"}
      items:
        - {icon: home, label: Front page, selected: "screen == 'home'", on_tap: []}
        - {icon: bookmark, label: Saved stories, id: drawer_saved, on_tap: [{go: saved}]}
        - {icon: rss_feed, label: Following, id: drawer_following, on_tap: [{go: following}]}
        - {icon: settings, label: Settings, id: drawer_settings, on_tap: [{go: settings}]}
        - {icon: help_outline, label: Help and feedback, on_tap: [{toast: "Help is not available offline"}]}
    body:
      - type: chips
        id: sections
        var: section
        items:
          - {label: Top, value: top}
          - {label: World, value: world}
          - {label: Business, value: business}
          - {label: Tech, value: tech}
          - {label: Science, value: science}
          - {label: Culture, value: culture}
      - type: card
        id: lead_story
        visible: "find(stories, leads[section]).source not in muted and leads[section] not in hidden"
        on_tap: [{set: {current: "find(stories, leads[section])"}}, {if: "leads[section] not in read", then: [{append: {read: "{leads[section]}"}}]}, {go: article}]
        on_long_press: [{set: {current: "find(stories, leads[section])"}}, {open: lead_menu}]
        children:
          - {type: image, image: "{find(stories, leads[section]).image}", height: 150}
          - {type: text, text: "{upper(find(stories, leads[section]).section)} · {find(stories, leads[section]).source}", style: overline, color: primary}
          - {type: text, text: "{find(stories, leads[section]).title}", style: headline}
          - {type: text, text: "{find(stories, leads[section]).summary}", style: body, color: muted, max_lines: 2}
      - {type: text, text: Latest, style: title}
      - type: list
        id: stories
        items: stories
        filter: "item.id != leads[section] and (item.top if section == 'top' else item.section == section) and item.id not in hidden and item.source not in muted"
        style: plain
        divider: true
        empty: No more stories in this section
        item:
          title: "{item.title}"
          subtitle: "{item.source} · {item.minutes} min read · {item.time}"
          trailing: {icon: "{'bookmark' if item.id in saved else 'bookmark_border'}", desc: "{'Saved' if item.id in saved else 'Save'}", on_tap: [{toggle_in: {saved: "{item.id}"}}]}
        on_tap: [{set: {current: item}}, {if: "item.id not in read", then: [{append: {read: "{item.id}"}}]}, {go: article}]
        on_long_press: [{open: story_menu}]
  article:
    title: Story
    toolbar:
      title: "{current.source}"
      nav: back
      actions:
        - {icon: "{'bookmark' if current.id in saved else 'bookmark_border'}", desc: "{'Saved' if current.id in saved else 'Save'}", id: save_story, on_tap: [{toggle_in: {saved: "{current.id}"}}]}
        - {icon: format_size, desc: Text size, on_tap: [{open: text_size_dialog}]}
        - {icon: share, desc: Share, on_tap: [{open: share_sheet}]}
    body:
      - {type: image, image: "{current.image}", height: 220}
      - {type: text, text: "{upper(current.section)}", style: overline, color: primary}
      - {type: text, text: "{current.title}", style: headline}
      - {type: text, text: "By {current.author} · {current.minutes} min read · {current.time}", style: caption, color: muted}
      - {type: text, text: "{current.summary}", style: subtitle}
      - {type: text, text: "The full story continues below. Our correspondents spoke with residents, officials and independent experts, and checked every figure against public records. Updates will follow as the situation develops.", style: body}
      - type: row
        justify: between
        children:
          - {type: text, text: "{len([c for c in comments if c.story == current.id])} comments", style: label, color: muted}
          - {type: text_button, id: open_comments, label: Read comments, icon: chat_bubble_outline, on_tap: [{set: {comment_draft: "''"}}, {go: comments}]}
  comments:
    title: Comments
    toolbar: {title: Comments, subtitle: "{current.title}", nav: back}
    body:
      - type: row
        children:
          - {type: text_field, id: comment_field, var: comment_draft, hint: Add a comment, style: outlined, flex: 1}
          - {type: icon, icon: send, desc: Post comment, id: post_comment, color: primary, on_tap: [{if: "comment_draft.strip() != ''", then: [{set: {comments: "{comments + [{'id': 'c' + str(len(comments) + 1), 'story': current.id, 'author': 'You', 'text': comment_draft.strip()}]}", comment_draft: "''"}}, {toast: Comment posted}]}]}
      - type: list
        id: comment_list
        items: "[c for c in comments if c.story == current.id]"
        empty: No comments yet. Be the first.
        item: {avatar: "avatar:{item.author}", title: "{item.author}", subtitle: "{item.text}"}
  search:
    title: Search
    toolbar: {title: Search, nav: back}
    body:
      - {type: text_field, id: search_field, var: query, hint: Search stories, style: search, icon: search}
      - type: list
        id: results
        items: stories
        filter: "query.strip() != '' and contains(item.title + ' ' + item.summary + ' ' + item.source, query.strip())"
        style: media
        empty: "{'Type to search all stories' if query.strip() == '' else 'No stories match'}"
        item: {image: "{item.image}", title: "{item.title}", subtitle: "{item.source} · {item.time}"}
        on_tap: [{set: {current: item}}, {if: "item.id not in read", then: [{append: {read: "{item.id}"}}]}, {go: article}]
  saved:
    title: Saved stories
    toolbar: {title: Saved stories, nav: back}
    body:
      - type: list
        id: saved_list
        items: "[s for s in stories if s.id in saved]"
        style: media
        empty: Stories you save appear here
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.source}"
          trailing: {icon: delete, desc: Remove, on_tap: [{remove: {saved: "{item.id}"}}]}
        on_tap: [{set: {current: item}}, {if: "item.id not in read", then: [{append: {read: "{item.id}"}}]}, {go: article}]
  following:
    title: Following
    toolbar: {title: Topics you follow, nav: back}
    body:
      - {type: text, text: "Stories from these topics are shown first.", style: caption, color: muted}
      - {type: checkbox, id: follow_world, label: World news, checked: "'world' in followed", on_tap: [{toggle_in: {followed: "'world'"}}]}
      - {type: checkbox, id: follow_business, label: Business and markets, checked: "'business' in followed", on_tap: [{toggle_in: {followed: "'business'"}}]}
      - {type: checkbox, id: follow_tech, label: Technology, checked: "'tech' in followed", on_tap: [{toggle_in: {followed: "'tech'"}}]}
      - {type: checkbox, id: follow_science, label: Science and environment, checked: "'science' in followed", on_tap: [{toggle_in: {followed: "'science'"}}]}
      - {type: checkbox, id: follow_culture, label: Culture and books, checked: "'culture' in followed", on_tap: [{toggle_in: {followed: "'culture'"}}]}
      - {type: checkbox, id: follow_sport, label: Sport, checked: "'sport' in followed", on_tap: [{toggle_in: {followed: "'sport'"}}]}
  settings:
    title: Settings
    toolbar: {title: Settings, nav: back}
    body:
      - {type: text, text: Notifications, style: overline, color: primary}
      - {type: switch, id: alerts_breaking, label: Breaking news alerts, var: alerts_breaking}
      - {type: switch, id: daily_briefing, label: Morning briefing at 7:00, var: daily_briefing}
      - {type: divider}
      - {type: text, text: Reading, style: overline, color: primary}
      - {type: text_button, id: text_size, label: "Text size: {text_size}", icon: format_size, on_tap: [{open: text_size_dialog}]}
      - {type: switch, id: autoplay_video, label: Autoplay videos, var: autoplay_video}
      - {type: switch, id: offline_reading, label: Download stories for offline reading, var: offline_reading}
      - {type: divider}
      - {type: text, text: "{'Muted sources: ' + str(len(muted)) if muted else 'No muted sources'}", style: caption, color: muted}
