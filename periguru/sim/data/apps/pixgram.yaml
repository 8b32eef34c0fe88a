id: pixgram
name: Pixgram
domain: social
package: com.pixgram.app
color: "#C13584"
start: home
data:
  users:
    - {id: me, name: sam.rivera, full: Sam Rivera, bio: "Weekend hiker · film photos · Lisbon"}
    - {id: noah, name: noah.snaps, full: Noah Williams, bio: "Lakes, lakes, lakes"}
    - {id: kai, name: kai.travels, full: Kai Nakamura, bio: "42 countries and counting"}
    - {id: lena, name: lena.bakes, full: Lena Fischer, bio: "Sourdough every Sunday"}
    - {id: omar, name: omar.frames, full: Omar Haddad, bio: "Street photography, Cairo and Berlin"}
    - {id: zoe, name: zoe.paints, full: Zoe Martin, bio: "Watercolour and ink"}
    - {id: ravi, name: ravi.runs, full: Ravi Shah, bio: "Ultra runner, coffee drinker"}
    - {id: mila, name: mila.garden, full: Mila Novak, bio: "Balcony garden, 3rd floor"}
    - {id: finn, name: finn.surfs, full: Finn O'Brien, bio: "Cold water surfer"}
  stories:
    - {id: s1, user: lena, image: "food:croissant-tray", time: 2h}
    - {id: s2, user: kai, image: "photo:kyoto-temple", time: 3h}
    - {id: s3, user: omar, image: "photo:berlin-street", time: 5h}
    - {id: s4, user: zoe, image: "art:watercolour-fox", time: 6h}
    - {id: s5, user: ravi, image: "photo:mountain-trail", time: 8h}
    - {id: s6, user: mila, image: "photo:tomato-plants", time: 9h}
    - {id: s7, user: finn, image: "photo:winter-waves", time: 11h}
  my_posts:
    - {id: m1, user: me, image: "photo:tram-lisbon", caption: "Tram 28, the classic.", likes: 54, location: Lisbon, time: 2 days ago}
    - {id: m2, user: me, image: "photo:sintra-forest", caption: "Foggy morning in Sintra.", likes: 71, location: Sintra, time: 5 days ago}
    - {id: m3, user: me, image: "food:pastel-de-nata", caption: "Breakfast of champions.", likes: 102, location: Belem, time: 1 week ago}
    - {id: m4, user: me, image: "photo:cliffs-sunset", caption: "Cabo da Roca at sunset.", likes: 88, location: Cabo da Roca, time: 2 weeks ago}
    - {id: m5, user: me, image: "photo:tiles-blue", caption: "Azulejos everywhere.", likes: 39, location: Alfama, time: 3 weeks ago}
    - {id: m6, user: me, image: "photo:river-bridge", caption: "The bridge at night.", likes: 63, location: Lisbon, time: 1 month ago}
    - {id: m7, user: me, image: "photo:beach-towels", caption: "Costa da Caparica.", likes: 47, location: Caparica, time: 1 month ago}
    - {id: m8, user: me, image: "food:grilled-sardines", caption: "Sardine season!", likes: 95, location: Lisbon, time: 2 months ago}
    - {id: m9, user: me, image: "photo:castle-walls", caption: "Castelo de Sao Jorge.", likes: 58, location: Lisbon, time: 2 months ago}
  explore:
    - {id: e1, user: finn, image: "photo:big-wave", caption: "Ireland in January.", likes: 3400, location: Lahinch, time: 1 day ago}
    - {id: e2, user: zoe, image: "art:ink-city", caption: "Ink study of the old town.", likes: 2100, location: Prague, time: 2 days ago}
    - {id: e3, user: lena, image: "food:sourdough-loaf", caption: "Crumb shot!", likes: 5800, location: Hamburg, time: 3 days ago}
    - {id: e4, user: ravi, image: "photo:desert-run", caption: "50 km done.", likes: 1200, location: Wadi Rum, time: 4 days ago}
    - {id: e5, user: omar, image: "photo:night-market", caption: "Night market lights.", likes: 4400, location: Cairo, time: 5 days ago}
    - {id: e6, user: mila, image: "photo:sunflowers", caption: "They grew taller than me.", likes: 900, location: Zagreb, time: 6 days ago}
  activity:
    - {id: a1, user: noah, text: "noah.snaps liked your photo.", time: 4m}
    - {id: a2, user: lena, text: "lena.bakes started following you.", time: 1h}
    - {id: a3, user: kai, text: "kai.travels commented: Amazing light!", time: 3h}
    - {id: a4, user: zoe, text: "zoe.paints liked your photo.", time: 1d}
state:
  posts:
    - {id: f1, user: noah, image: "photo:mountain-lake", caption: "Glassy water at Lake Bled this morning.", likes: 1204, location: Lake Bled, time: 1 hour ago}
    - {id: f2, user: lena, image: "food:cinnamon-buns", caption: "Cinnamon buns, batch number four.", likes: 388, location: Hamburg, time: 2 hours ago}
    - {id: f4, user: kai, image: "photo:rice-terraces", caption: "Rice terraces in Bali, worth the 5 am start.", likes: 2711, location: Ubud, time: 5 hours ago}
    - {id: f3, user: omar, image: "photo:old-tram", caption: "Yellow tram, grey day.", likes: 950, location: Berlin, time: 3 hours ago}
    - {id: f5, user: zoe, image: "art:watercolour-harbour", caption: "Harbour at dusk, 20 minute study.", likes: 640, location: Porto, time: 8 hours ago}
    - {id: f6, user: mila, image: "photo:tomato-harvest", caption: "First tomatoes of the year!", likes: 211, location: Zagreb, time: 1 day ago}
  liked: []
  saved: []
  following: [noah, kai, lena, omar, zoe, mila, ravi, finn]
  hidden: []
  comments:
    - {id: c1, post: f1, user: kai, text: "Unreal colours!"}
    - {id: c2, post: f1, user: zoe, text: "I want to paint this."}
    - {id: c3, post: f2, user: mila, text: "Recipe please"}
  viewed: []
  story_i: 0
  story_reply: ""
  current: null
  comment_draft: ""
  query: ""
  private_account: false
  show_activity: true
modals:
  post_menu:
    style: sheet
    options:
      - {icon: "{'bookmark' if item.id in saved else 'bookmark_border'}", label: "{'Remove from saved' if item.id in saved else 'Save'}", on_tap: [{toggle_in: {saved: "{item.id}"}}]}
      - {icon: visibility_off, label: Hide, on_tap: [{append: {hidden: "{item.id}"}}, {toast: Post hidden}]}
      - {icon: person_remove, label: "Unfollow {find(users, item.user).name}", on_tap: [{open: confirm_unfollow}]}
      - {icon: info_outline, label: About this account, on_tap: [{toast: "{find(users, item.user).full} joined in 2019"}]}
      - {icon: report_gmailerrorred, label: Report, on_tap: [{toast: Thanks for reporting}]}
  confirm_unfollow:
    style: dialog
    title: "Unfollow {find(users, item.user).name}?"
    text: "You'll stop seeing their posts in your feed."
    buttons:
      - {label: Cancel}
      - {label: Unfollow, style: danger, on_tap: [{remove: {following: "{item.user}"}}, {toast: "Unfollowed {find(users, item.user).name}"}]}
screens:
  home:
    title: Feed
    toolbar:
      title: pixgram
      actions:
        - {icon: favorite_border, desc: Activity, id: activity_button, on_tap: [{go: activity}]}
        - {icon: send, desc: Direct messages, on_tap: [{toast: No new messages}]}
    body:
      - type: list
        id: stories
        orientation: horizontal
        items: stories
        item: {avatar: "avatar:{item.user}", title: "{find(users, item.user).name}"}
        on_tap: [{set: {story_i: index, story_reply: "''"}}, {append: {viewed: "{item.id}"}}, {go: story}]
      - type: list
        id: feed
        style: card
        items: posts
        filter: "item.user in following and item.id not in hidden"
        empty: "Follow people to see their photos here."
        item:
          image: "{item.image}"
          title: "{find(users, item.user).name}"
          subtitle: "{item.caption}"
          meta: "{item.likes + (1 if item.id in liked else 0)} likes"
          trailing: {icon: "{'favorite' if item.id in liked else 'favorite_border'}", desc: "{'Unlike' if item.id in liked else 'Like'}", on_tap: [{toggle_in: {liked: "{item.id}"}}]}
        on_tap: [{set: {current: item}}, {go: post}]
        on_long_press: [{open: post_menu}]
    bottom_nav: &nav
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: search, label: Explore, screen: explore}
        - {icon: add_box, label: Create, on_tap: [{toast: The camera is not available}]}
        - {icon: movie, label: Reels, on_tap: [{toast: Reels are loading}]}
        - {icon: account_circle, label: Profile, screen: profile}
  story:
    title: Story
    toolbar:
      title: "{find(users, stories[story_i].user).name}"
      subtitle: "{stories[story_i].time}"
      nav: {icon: close, desc: Close story, on_tap: [back]}
      actions:
        - {icon: more_horiz, desc: More, on_tap: [{toast: "Story by {find(users, stories[story_i].user).full}"}]}
    body:
      - {type: page_indicator, count: "len(stories)", var: story_i}
      - {type: image, id: story_image, image: "{stories[story_i].image}", height: 480, shape: rounded, desc: Next story, on_tap: [{if: "story_i + 1 < len(stories)", then: [{increment: {story_i: 1}}, {append: {viewed: "{stories[story_i].id}"}}], else: [back]}]}
      - type: row
        children:
          - {type: text_field, id: story_reply, var: story_reply, hint: Send message, style: outlined, flex: 1}
          - {type: icon, icon: send, desc: Send, id: send_story_reply, on_tap: [{if: "story_reply.strip() != ''", then: [{set: {story_reply: "''"}}, {toast: Message sent}]}]}
  post:
    title: Post
    toolbar:
      title: "{find(users, current.user).name}"
      subtitle: "{current.location}"
      nav: back
      actions:
        - {icon: more_vert, desc: More options, on_tap: [{toast: "Posted {current.time}"}]}
    body:
      - {type: image, id: post_image, image: "{current.image}", height: 340}
      - type: row
        children:
          - {type: icon, id: like_button, icon: "{'favorite' if current.id in liked else 'favorite_border'}", desc: "{'Unlike' if current.id in liked else 'Like'}", on_tap: [{toggle_in: {liked: "{current.id}"}}]}
          - {type: icon, id: comment_button, icon: chat_bubble_outline, desc: Comment, on_tap: [{set: {comment_draft: "''"}}, {go: comments}]}
          - {type: icon, id: share_button, icon: send, desc: Share, on_tap: [{toast: Link copied}]}
          - {type: spacer, height: 1, flex: 1}
          - {type: icon, id: save_button, icon: "{'bookmark' if current.id in saved else 'bookmark_border'}", desc: "{'Remove from saved' if current.id in saved else 'Save'}", on_tap: [{toggle_in: {saved: "{current.id}"}}]}
      - {type: text, text: "{(current.likes or 0) + (1 if current.id in liked else 0)} likes", bold: true}
      - {type: text, text: "{find(users, current.user).name}  {current.caption}"}
      - {type: text_button, id: view_comments, label: "View all {len([c for c in comments if c.post == current.id])} comments", on_tap: [{set: {comment_draft: "''"}}, {go: comments}]}
      - {type: text, text: "{current.time}", style: caption, color: muted}
  comments:
    title: Comments
    toolbar: {title: Comments, nav: back}
    body:
      - type: row
        children:
          - {type: image, image: "avatar:me", width: 36, height: 36, shape: circle}
          - {type: text_field, id: comment_field, var: comment_draft, hint: "Add a comment...", style: filled, flex: 1}
          - {type: text_button, id: post_comment, label: Post, enabled: "comment_draft.strip() != ''", on_tap: [{set: {comments: "{comments + [{'id': 'c' + str(len(comments) + 1), 'post': current.id, 'user': 'me', 'text': comment_draft.strip()}]}", comment_draft: "''"}}]}
      - {type: divider}
      - type: list
        id: comment_list
        items: "[c for c in comments if c.post == current.id]"
        empty: No comments yet. Start the conversation.
        item: {avatar: "avatar:{item.user}", title: "{find(users, item.user).name}", subtitle: "{item.text}"}
  explore:
    title: Explore
    body:
      - {type: text_field, id: search_field, var: query, hint: Search, style: search, icon: search}
      - type: list
        id: accounts
        visible: "query.strip() != ''"
        items: users
        filter: "item.id != 'me' and contains(item.name + ' ' + item.full, query.strip())"
        empty: No accounts found
        item: {avatar: "avatar:{item.id}", title: "{item.name}", subtitle: "{item.full}"}
        on_tap: [{toast: "{item.full}: {item.bio}"}]
      - type: grid
        id: explore_grid
        visible: "query.strip() == ''"
        columns: 3
        items: explore
        item: {image: "{item.image}"}
        on_tap: [{set: {current: item}}, {go: post}]
    bottom_nav: *nav
  profile:
    title: Profile
    toolbar:
      title: sam.rivera
      actions:
        - {icon: menu, desc: Settings and activity, id: profile_menu, on_tap: [{go: settings}]}
    body:
      - type: row
        children:
          - {type: image, image: "avatar:me", width: 80, height: 80, shape: circle}
          - {type: text, text: "{len(my_posts)}\nposts", align: center, flex: 1}
          - {type: text, text: "214\nfollowers", align: center, flex: 1}
          - {type: text, text: "{len(following)}\nfollowing", align: center, flex: 1}
      - {type: text, text: Sam Rivera, bold: true}
      - {type: text, text: "Weekend hiker · film photos · Lisbon"}
      - {type: button, label: Edit profile, style: outlined, full_width: true, on_tap: [{toast: Editing is not available}]}
      - type: grid
        id: my_grid
        columns: 3
        items: my_posts
        item: {image: "{item.image}"}
        on_tap: [{set: {current: item}}, {go: post}]
    bottom_nav: *nav
  activity:
    title: Activity
    toolbar: {title: Activity, nav: back}
    body:
      - type: list
        id: activity_list
        items: activity
        item: {avatar: "avatar:{item.user}", title: "{item.text}", meta: "{item.time}"}
  settings:
    title: Settings
    toolbar: {title: Settings and activity, nav: back}
    body:
      - {type: switch, id: private_account, label: Private account, var: private_account}
      - {type: switch, id: show_activity, label: Show activity status, var: show_activity}
      - {type: text_button, label: Saved, icon: bookmark_border, on_tap: [{go: saved}]}
      - {type: text_button, label: Log out, on_tap: [{toast: You can't log out of the demo}]}
  saved:
    title: Saved
    toolbar: {title: Saved, nav: back}
    body:
      - type: grid
        id: saved_grid
        columns: 3
        items: "[p for p in posts + my_posts + explore if p.id in saved]"
        empty: Save photos and videos to see them here.
        item: {image: "{item.image}"}
        on_tap: [{set: {current: item}}, {go: post}]
