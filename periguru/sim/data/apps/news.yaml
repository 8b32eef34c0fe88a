id: news
name: Morning Post
domain: news
description: A daily news reader with topics, featured stories, saved stories, sources and comments.
color: "#B3261E"
start: home

data:
  topics:
    - {label: Top stories, value: top}
    - {label: World, value: world}
    - {label: Tech, value: tech}
    - {label: Sports, value: sports}
    - {label: Business, value: business}
    - {label: Science, value: science}
  sources:
    - {id: herald, name: The Herald, logo: "logo:herald-navy", followers: "1.2M followers"}
    - {id: wire, name: Global Wire, logo: "logo:wire-teal", followers: "860K followers"}
    - {id: bytes, name: Daily Bytes, logo: "logo:bytes-purple", followers: "420K followers"}
    - {id: pitch, name: Pitchside, logo: "logo:pitch-green", followers: "310K followers"}
    - {id: ledger, name: The Ledger, logo: "logo:ledger-gold", followers: "540K followers"}
    - {id: orbit, name: Orbit Science, logo: "logo:orbit-blue", followers: "275K followers"}
  articles:
    - {id: a1, topic: world, source: The Herald, author: Mara Ellison, time: 1h ago, minutes: 6, featured: true,
       image: "photo:summit-harbour", title: "Leaders agree on a new plan to protect ocean reserves",
       body: "After two weeks of talks, delegates from forty countries signed an agreement that sets aside new marine reserves and funds patrols against illegal fishing."}
    - {id: a2, topic: tech, source: Daily Bytes, author: Jon Park, time: 2h ago, minutes: 4, featured: true,
       image: "photo:city-lights", title: "Tiny battery startup promises phones that charge in five minutes",
       body: "The company says its new anode material survives thousands of fast charges. Independent labs have not yet confirmed the claims."}
    - {id: a3, topic: sports, source: Pitchside, author: Lena Okafor, time: 3h ago, minutes: 3, featured: true,
       image: "photo:stadium-night", title: "Late goal sends City through to the cup final",
       body: "A header in the ninety-third minute settled a tense semi-final and ended a twelve-year wait for a final."}
    - {id: a4, topic: business, source: The Ledger, author: Sam Whitaker, time: 3h ago, minutes: 5,
       image: "photo:market-hills", title: "Coffee prices climb as harvests shrink",
       body: "A dry season in the main growing regions has cut supply, and roasters warn that shoppers will pay more by spring."}
    - {id: a5, topic: science, source: Orbit Science, author: Priya Raman, time: 4h ago, minutes: 7,
       image: "photo:desert-night", title: "Rover finds layered rocks that hint at an ancient lake on Mars",
       body: "Images from the crater floor show fine layers that usually form under still water, scientists said on Tuesday."}
    - {id: a6, topic: world, source: Global Wire, author: Tomas Reyes, time: 5h ago, minutes: 4,
       image: "photo:river-valley", title: "Flood defences hold as river reaches record height",
       body: "Engineers credited new barriers built after the last major flood for keeping the old town dry."}
    - {id: a7, topic: tech, source: Daily Bytes, author: Aiko Mori, time: 5h ago, minutes: 5,
       image: "photo:glass-towers", title: "Open-source translation app now works fully offline",
       body: "The latest release ships compact language models that run on the phone, with no account needed."}
    - {id: a8, topic: sports, source: Pitchside, author: Ben Carter, time: 6h ago, minutes: 3,
       image: "photo:track-field", title: "Marathon record falls on a cool morning in Berlin",
       body: "The winner shaved eleven seconds off the previous best, helped by a flat course and light wind."}
    - {id: a9, topic: business, source: The Ledger, author: Ines Duarte, time: 7h ago, minutes: 6,
       image: "photo:port-cranes", title: "Shipping costs fall to their lowest level in three years",
       body: "Freight rates have dropped as new vessels enter service, easing pressure on importers."}
    - {id: a10, topic: science, source: Orbit Science, author: Noah Feld, time: 8h ago, minutes: 5,
       image: "photo:forest-ridge", title: "Old forests store more carbon than models predicted",
       body: "A ten-year survey of three continents found that mature trees keep adding carbon well into old age."}
    - {id: a11, topic: world, source: The Herald, author: Olga Brandt, time: 9h ago, minutes: 4,
       image: "photo:mountain-pass", title: "Mountain railway reopens after two years of repairs",
       body: "The scenic line, damaged by landslides, carried its first passengers again on Sunday morning."}
    - {id: a12, topic: tech, source: Global Wire, author: Ravi Menon, time: 10h ago, minutes: 3,
       image: "photo:city-dusk", title: "City tests traffic lights that listen for ambulances",
       body: "Sensors at twenty junctions turn the lights green when they hear a siren approaching."}
    - {id: a13, topic: sports, source: Pitchside, author: Chloe Martin, time: 11h ago, minutes: 4,
       image: "photo:lake-morning", title: "Young rower wins gold in her first world final",
       body: "The nineteen-year-old led from the start and crossed the line two seconds ahead of the field."}
    - {id: a14, topic: science, source: Orbit Science, author: Felix Grant, time: 12h ago, minutes: 6,
       image: "photo:night-coast", title: "Astronomers spot a comet that will be visible in June",
       body: "Under dark skies the comet should be seen with the naked eye for about two weeks."}
    - {id: a15, topic: business, source: The Ledger, author: Hana Kim, time: 13h ago, minutes: 5,
       image: "photo:town-square", title: "Family bakery chain opens its hundredth shop",
       body: "The chain started with one oven in a garage and now employs more than two thousand people."}
    - {id: a16, topic: world, source: Global Wire, author: Marco Bianchi, time: 14h ago, minutes: 3,
       image: "photo:old-bridge", title: "Chess prodigy, 12, becomes the youngest national champion",
       body: "She won the final round with the black pieces after a five-hour game."}

state:
  topic: top
  bookmarks: []
  hidden: []
  reported: []
  read: []
  followed: [herald]
  shared: []
  comments: []
  comment_draft: ""
  query: ""
  current: null
  featured_page: 0
  notifications: true
  autoplay: false
  breaking_alerts: true
  text_size: medium
  unread_alerts: 3

modals:
  article_menu:
    style: menu
    title: "{item.title}"
    options:
      - {icon: "{'bookmark_remove' if item.id in bookmarks else 'bookmark_add'}",
         label: "{'Remove from saved' if item.id in bookmarks else 'Save for later'}",
         on_tap: [{toggle_in: {bookmarks: "{item.id}"}}]}
      - {icon: share, label: Share, on_tap: [{open: share}]}
      - {icon: visibility_off, label: Hide this story, on_tap: [{append: {hidden: "{item.id}"}}, {toast: Story hidden}]}
      - {icon: flag, label: Report, on_tap: [{open: report}]}
  share:
    style: sheet
    title: Share story
    text: "{item.title}"
    options:
      - {icon: link, label: Copy link, on_tap: [{append: {shared: "{'article': item.id, 'via': 'link'}"}}, {toast: Link copied}]}
      - {icon: email, label: Email, on_tap: [{append: {shared: "{'article': item.id, 'via': 'email'}"}}, {toast: Opening email}]}
      - {icon: sms, label: Messages, on_tap: [{append: {shared: "{'article': item.id, 'via': 'messages'}"}}, {toast: Opening messages}]}
  report:
    title: Report this story?
    text: Tell us what is wrong and our editors will review it.
    options:
      - {label: Misleading, on_tap: [{append: {reported: "{item.id}"}}, {toast: Thanks for the report}]}
      - {label: Offensive, on_tap: [{append: {reported: "{item.id}"}}, {toast: Thanks for the report}]}
    buttons:
      - {label: Cancel}
  confirm_clear:
    title: Clear reading history?
    text: Your list of read stories will be emptied. Saved stories stay.
    buttons:
      - {label: Cancel}
      - {label: Clear, style: danger, on_tap: [{set: {read: []}}, {toast: History cleared}]}

screens:
  home:
    toolbar:
      title: Morning Post
      nav: menu
      actions:
        - {icon: search, desc: Search, id: search_button, on_tap: [{set: {query: "''"}}, {go: search}]}
        - {icon: notifications, desc: Notifications, badge: "{unread_alerts}", on_tap: [{go: alerts}]}
    tabs:
      var: topic
      items:
        - {label: Top stories, value: top}
        - {label: World, value: world}
        - {label: Tech, value: tech}
        - {label: Sports, value: sports}
        - {label: Business, value: business}
        - {label: Science, value: science}
    body:
      - type: carousel
        id: featured
        visible: "topic == 'top'"
        items: "[a for a in articles if a.featured]"
        item: {image: "{item.image}", title: "{item.title}"}
        var: featured_page
        height: 190
        on_tap: [{set: {current: item}}, {append: {read: "{item.id}"}}, {go: article}]
      - {type: text, text: "{'Latest' if topic == 'top' else [t.label for t in topics if t.value == topic][0]}", style: overline}
      - type: list
        id: articles
        items: articles
        filter: "(topic == 'top' or item.topic == topic) and item.id not in hidden"
        style: media
        empty: No stories in this topic right now
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.source}"
          meta: "{item.time} · {item.minutes} min read"
          trailing: {icon: "{'bookmark' if item.id in bookmarks else 'bookmark_border'}",
                     desc: "{'Remove bookmark' if item.id in bookmarks else 'Bookmark'}",
                     on_tap: [{toggle_in: {bookmarks: "{item.id}"}}]}
        on_tap: [{set: {current: item}}, {append: {read: "{item.id}"}}, {go: article}]
        on_long_press: [{open: article_menu}]
    bottom_nav:
      items:
        - {icon: newspaper, label: Home, screen: home}
        - {icon: bookmarks, label: Saved, screen: saved, badge: "{len(bookmarks)}"}
        - {icon: rss_feed, label: Following, screen: following}
        - {icon: settings, label: Settings, screen: settings}
    drawer:
      header: {title: Morning Post, subtitle: "Signed in as alex@example.com", avatar: "avatar:alex"}
      items:
        - {icon: home, label: Home, selected: "screen == 'home'", on_tap: [home]}
        - {icon: bookmarks, label: Saved stories, on_tap: [{go: saved}]}
        - {icon: rss_feed, label: Following, on_tap: [{go: following}]}
        - {icon: history, label: Reading history, on_tap: [{go: history}]}
        - {icon: settings, label: Settings, on_tap: [{go: settings}]}
        - {icon: help_outline, label: Help and feedback, on_tap: [{toast: Help is on its way}]}

  article:
    toolbar:
      title: "{current.source}"
      nav: back
      actions:
        - {icon: "{'bookmark' if current.id in bookmarks else 'bookmark_border'}",
           desc: "{'Remove bookmark' if current.id in bookmarks else 'Bookmark'}",
           id: bookmark_button, on_tap: [{toggle_in: {bookmarks: "{current.id}"}}]}
        - {icon: share, desc: Share, id: share_button, on_tap: [{set: {current: current}}, {open: share_current}]}
    modals:
      share_current:
        style: sheet
        title: Share story
        text: "{current.title}"
        options:
          - {icon: link, label: Copy link, on_tap: [{append: {shared: "{'article': current.id, 'via': 'link'}"}}, {toast: Link copied}]}
          - {icon: email, label: Email, on_tap: [{append: {shared: "{'article': current.id, 'via': 'email'}"}}, {toast: Opening email}]}
          - {icon: sms, label: Messages, on_tap: [{append: {shared: "{'article': current.id, 'via': 'messages'}"}}, {toast: Opening messages}]}
    body:
      - {type: image, image: "{current.image}", height: 220}
      - {type: text, text: "{current.title}", style: headline}
      - type: row
        children:
          - {type: image, image: "{([s.logo for s in sources if s.name == current.source] or ['logo:news'])[0]}", height: 32, shape: circle}
          - {type: text, text: "{current.author} · {current.time} · {current.minutes} min read", style: caption, flex: 1}
      - {type: text, text: "{current.body}", style: body}
      - type: button
        id: follow_button
        label: "{'Following ' + str(current.source) if ([s.id for s in sources if s.name == current.source] or [''])[0] in followed else 'Follow ' + str(current.source)}"
        icon: "{'check' if ([s.id for s in sources if s.name == current.source] or [''])[0] in followed else 'add'}"
        style: tonal
        on_tap: [{toggle_in: {followed: "{([s.id for s in sources if s.name == current.source] or [''])[0]}"}}]
      - {type: divider}
      - {type: text, text: "Comments ({len([c for c in comments if c.article == current.id])})", style: subtitle}
      - type: list
        id: comments
        items: "[c for c in comments if c.article == current.id]"
        empty: Be the first to comment
        item: {avatar: "avatar:alex", title: You, subtitle: "{item.text}"}
      - type: row
        children:
          - {type: text_field, id: comment_field, var: comment_draft, hint: Add a comment, flex: 1,
             on_submit: [{if: "comment_draft.strip()", then: [{append: {comments: "{'article': current.id, 'text': comment_draft.strip()}"}}, {set: {comment_draft: "''"}}]}]}
          - {type: icon, icon: send, desc: Post comment, id: post_button,
             on_tap: [{if: "comment_draft.strip()", then: [{append: {comments: "{'article': current.id, 'text': comment_draft.strip()}"}}, {set: {comment_draft: "''"}}, {toast: Comment posted}], else: [{toast: Write something first}]}]}

  search:
    toolbar: {title: Search, nav: back}
    body:
      - {type: text_field, id: search_field, var: query, hint: Search stories, style: search, icon: search}
      - type: list
        id: results
        visible: "query.strip() != ''"
        items: articles
        filter: "contains(item.title + ' ' + item.body + ' ' + item.source, query)"
        empty: "No stories match \"{query}\""
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.source} · {item.time}"
        on_tap: [{set: {current: item}}, {append: {read: "{item.id}"}}, {go: article}]
      - {type: text, visible: "query.strip() == ''", text: "Try \"Mars\", \"coffee\" or \"cup final\"", style: body, color: muted}

  saved:
    toolbar: {title: Saved stories, nav: back}
    body:
      - type: list
        id: saved
        items: "[a for a in articles if a.id in bookmarks]"
        style: media
        empty: No saved stories yet. Tap the bookmark on a story to keep it here.
        item:
          image: "{item.image}"
          title: "{item.title}"
          subtitle: "{item.source}"
          trailing: {icon: bookmark, desc: Remove bookmark, on_tap: [{remove: {bookmarks: "{item.id}"}}]}
        on_tap: [{set: {current: item}}, {append: {read: "{item.id}"}}, {go: article}]
    bottom_nav:
      items:
        - {icon: newspaper, label: Home, screen: home}
        - {icon: bookmarks, label: Saved, screen: saved, badge: "{len(bookmarks)}"}
        - {icon: rss_feed, label: Following, screen: following}
        - {icon: settings, label: Settings, screen: settings}

  following:
    toolbar: {title: Following, nav: back}
    body:
      - {type: text, text: "Sources you follow appear first in Top stories.", style: body_small, color: muted}
      - type: list
        id: sources
        items: sources
        item:
          avatar: "{item.logo}"
          title: "{item.name}"
          subtitle: "{item.followers}"
          trailing: {icon: "{'check_circle' if item.id in followed else 'add_circle_outline'}",
                     desc: "{'Unfollow ' + item.name if item.id in followed else 'Follow ' + item.name}",
                     on_tap: [{toggle_in: {followed: "{item.id}"}}]}
    bottom_nav:
      items:
        - {icon: newspaper, label: Home, screen: home}
        - {icon: bookmarks, label: Saved, screen: saved, badge: "{len(bookmarks)}"}
        - {icon: rss_feed, label: Following, screen: following}
        - {icon: settings, label: Settings, screen: settings}

  history:
    toolbar: {title: Reading history, nav: back}
    body:
      - type: list
        id: history
        items: "[a for a in articles if a.id in read]"
        empty: You have not read any stories yet
        item: {image: "{item.image}", title: "{item.title}", subtitle: "{item.source}"}
        on_tap: [{set: {current: item}}, {go: article}]

  alerts:
    toolbar: {title: Notifications, nav: back}
    body:
      - type: list
        id: alerts
        items: "articles[:3]"
        item: {icon: campaign, title: "Breaking: {item.title}", meta: "{item.time}"}
        on_tap: [{set: {current: item, unread_alerts: 0}}, {go: article}]

  settings:
    toolbar: {title: Settings, nav: back}
    body:
      - {type: text, text: Notifications, style: overline}
      - {type: switch, id: notifications, label: Push notifications, var: notifications}
      - {type: checkbox, id: breaking_alerts, label: Breaking news alerts, var: breaking_alerts}
      - {type: divider}
      - {type: text, text: Reading, style: overline}
      - {type: switch, id: autoplay, label: Autoplay videos, var: autoplay}
      - {type: text, text: Text size, style: body}
      - type: chips
        var: text_size
        items:
          - {label: Small, value: small}
          - {label: Medium, value: medium}
          - {label: Large, value: large}
      - {type: divider}
      - {type: button, id: clear_history, label: Clear reading history, style: outlined, on_tap: [{open: confirm_clear}]}
      - {type: text, text: "Morning Post 4.2.1", style: caption}
    bottom_nav:
      items:
        - {icon: newspaper, label: Home, screen: home}
        - {icon: bookmarks, label: Saved, screen: saved, badge: "{len(bookmarks)}"}
        - {icon: rss_feed, label: Following, screen: following}
        - {icon: settings, label: Settings, screen: settings}
