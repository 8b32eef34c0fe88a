id: chirp
name: Chirp
domain: social
package: social.chirp.android
color: "#1D9BF0"
start: home
data:
  users:
    - {id: me, name: Sam Rivera, handle: samrivera, bio: "Coffee, trail running and bad puns.", followers: 312, follows: 180}
    - {id: maya, name: Maya Okafor, handle: astro_maya, bio: "Astrophysicist. I post pictures of the sky.", followers: 48200, follows: 610}
    - {id: leo, name: Leo Park, handle: leoruns, bio: "Running my way around every city I visit.", followers: 2150, follows: 430}
    - {id: nina, name: Nina Alvarez, handle: ninacooks, bio: "Home cook, recipe tester, garlic enthusiast.", followers: 12900, follows: 890}
    - {id: tom, name: Tom Becker, handle: tbecker_dev, bio: "Backend engineer. Opinions are my cat's.", followers: 7400, follows: 1020}
    - {id: aisha, name: Aisha Rahman, handle: aisha_reads, bio: "Librarian. One book a week since 2015.", followers: 3380, follows: 512}
    - {id: cityzoo, name: City Zoo, handle: cityzoo, bio: "Official account of the City Zoo. Open daily 9-5.", followers: 95100, follows: 120}
    - {id: crypto, name: CryptoKing, handle: cryptoking99, bio: "To the moon. Not financial advice.", followers: 880, follows: 4990}
    - {id: weather, name: Metro Weather, handle: metroweather, bio: "Forecasts and storm warnings for the metro area.", followers: 61000, follows: 45}
    - {id: jules, name: Jules Moreau, handle: julesdraws, bio: "Illustrator. Commissions open in spring.", followers: 22400, follows: 700}
  trending:
    - {id: t1, tag: "#MeteorShower", posts: 48.1K posts}
    - {id: t2, tag: "#CityMarathon", posts: 12.7K posts}
    - {id: t3, tag: "#RecipeSwap", posts: "9,320 posts"}
    - {id: t4, tag: "#WorldBookDay", posts: 31.5K posts}
  notifications:
    - {id: n1, icon: favorite, text: "Nina Alvarez liked your post", time: 5m}
    - {id: n2, icon: person_add, text: "Aisha Rahman followed you", time: 1h}
    - {id: n3, icon: repeat, text: "Leo Park reposted your post", time: 3h}
    - {id: n4, icon: chat_bubble_outline, text: "Tom Becker replied: ha, same here", time: 1d}
state:
  posts:
    - {id: p1, author: maya, text: "The Perseid meteor shower peaks tonight. Look north-east after midnight, no telescope needed.", time: 12m, likes: 1840}
    - {id: p2, author: nina, text: "Made focaccia with rosemary from the balcony. Recipe in the replies!", time: 25m, likes: 320}
    - {id: p3, author: leo, text: "Finished my first marathon in 3:58! My legs have filed a complaint.", time: 41m, likes: 912}
    - {id: p4, author: cityzoo, text: "Meet Pip, our new baby otter. He already rules the pond.", time: 1h, likes: 5230}
    - {id: p5, author: crypto, text: "BUY NOW before it is too late!!! Link in bio", time: 1h, likes: 3}
    - {id: p6, author: tom, text: "Hot take: most meetings could be a short message.", time: 2h, likes: 2760}
    - {id: p7, author: aisha, text: "Reading list for the long weekend: three mysteries and one very long history of salt.", time: 3h, likes: 145}
    - {id: p8, author: weather, text: "Heavy rain expected on Thursday afternoon. Take an umbrella.", time: 4h, likes: 410}
    - {id: p9, author: jules, text: "Sketchbook page from the train this morning.", time: 5h, likes: 1290}
    - {id: p10, author: maya, text: "Saturn's rings are tilted almost edge-on this year. Strange and beautiful.", time: 6h, likes: 2200}
  replies:
    - {id: r1, post: p2, author: nina, text: "500 g flour, 400 ml water, salt, olive oil, and patience."}
    - {id: r2, post: p3, author: tom, text: "Huge! Congratulations!"}
    - {id: r3, post: p6, author: aisha, text: "Most meetings could be a nap."}
  liked: []
  reposted: []
  bookmarked: []
  following: [leo, nina, aisha, weather]
  muted: []
  feed: foryou
  current_post: null
  current_user: null
  draft: ""
  reply_draft: ""
  query: ""
modals:
  post_menu:
    style: menu
    options:
      - {icon: repeat, label: "{'Undo repost' if item.id in reposted else 'Repost'}", on_tap: [{toggle_in: {reposted: "{item.id}"}}]}
      - {icon: bookmark_border, label: "{'Remove bookmark' if item.id in bookmarked else 'Bookmark'}", on_tap: [{toggle_in: {bookmarked: "{item.id}"}}]}
      - {icon: link, label: Copy link to post, on_tap: [{toast: Link copied}]}
      - {icon: volume_off, label: "Mute @{find(users, item.author).handle}", on_tap: [{open: confirm_mute}]}
      - {icon: flag, label: Report post, on_tap: [{toast: Thanks for letting us know}]}
  confirm_mute:
    style: dialog
    title: "Mute @{find(users, item.author).handle}?"
    text: "Their posts will no longer show up in your home timeline. They won't know you muted them."
    buttons:
      - {label: Cancel}
      - {label: Mute, on_tap: [{append: {muted: "{item.author}"}}, {toast: "@{find(users, item.author).handle} muted"}]}
screens:
  home:
    title: Home
    toolbar:
      title: chirp
      style: center
      nav: {icon: account_circle, desc: Your profile, on_tap: [{set: {current_user: "find(users, 'me')"}}, {go: profile}]}
      actions:
        - {icon: auto_awesome, desc: Highlights, on_tap: [{toast: Highlights are coming soon}]}
    tabs:
      var: feed
      items:
        - {label: For you, value: foryou}
        - {label: Following, value: following}
    body:
      - type: list
        id: feed
        items: posts
        filter: "(feed == 'foryou' or item.author in following or item.author == 'me') and item.author not in muted"
        divider: true
        empty: Nothing here yet. Follow people to fill your timeline.
        item:
          avatar: "avatar:{item.author}"
          title: "{find(users, item.author).name}  @{find(users, item.author).handle}"
          subtitle: "{item.text}"
          meta: "{item.time}"
          trailing: {icon: "{'favorite' if item.id in liked else 'favorite_border'}", desc: "{'Unlike' if item.id in liked else 'Like'}", on_tap: [{toggle_in: {liked: "{item.id}"}}]}
        on_tap: [{set: {current_post: item, reply_draft: "''"}}, {go: post}]
        on_long_press: [{open: post_menu}]
    fab: {icon: edit, desc: New post, on_tap: [{set: {draft: "''"}}, {go: compose}]}
    bottom_nav:
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: search, label: Search, screen: search}
        - {icon: notifications_none, label: Notifications, screen: notifications, badge: "{len(notifications)}"}
        - {icon: mail_outline, label: Messages, screen: inbox}
  post:
    title: Post
    toolbar: {title: Post, nav: back}
    body:
      - type: row
        children:
          - {type: image, id: post_avatar, image: "avatar:{current_post.author}", width: 48, height: 48, shape: circle, desc: "{find(users, current_post.author).name}", on_tap: [{set: {current_user: "find(users, current_post.author)"}}, {go: profile}]}
          - type: column
            flex: 1
            children:
              - {type: text, id: post_author, text: "{find(users, current_post.author).name}", bold: true, on_tap: [{set: {current_user: "find(users, current_post.author)"}}, {go: profile}]}
              - {type: text, text: "@{find(users, current_post.author).handle}", style: caption, color: muted}
      - {type: text, text: "{current_post.text}", style: subtitle}
      - {type: text, text: "{current_post.time} ago · {(current_post.likes or 0) + (1 if current_post.id in liked else 0)} likes", style: caption, color: muted}
      - {type: divider}
      - type: row
        justify: between
        children:
          - {type: icon, id: reply_icon, icon: chat_bubble_outline, desc: Reply, color: muted, on_tap: [{toast: Write your reply below}]}
          - {type: icon, id: repost_icon, icon: "{'repeat_on' if current_post.id in reposted else 'repeat'}", desc: "{'Undo repost' if current_post.id in reposted else 'Repost'}", color: muted, on_tap: [{toggle_in: {reposted: "{current_post.id}"}}]}
          - {type: icon, id: like_icon, icon: "{'favorite' if current_post.id in liked else 'favorite_border'}", desc: "{'Unlike' if current_post.id in liked else 'Like'}", color: muted, on_tap: [{toggle_in: {liked: "{current_post.id}"}}]}
          - {type: icon, id: bookmark_icon, icon: "{'bookmark' if current_post.id in bookmarked else 'bookmark_border'}", desc: Bookmark, color: muted, on_tap: [{toggle_in: {bookmarked: "{current_post.id}"}}]}
          - {type: icon, id: share_icon, icon: share, desc: Share, color: muted, on_tap: [{toast: Link copied}]}
      - {type: divider}
      - type: row
        children:
          - {type: text_field, id: reply_field, var: reply_draft, hint: Post your reply, style: outlined, flex: 1}
          - {type: icon, id: send_reply, icon: send, desc: Send reply, color: primary, on_tap: [{if: "reply_draft.strip() != ''", then: [{set: {replies: "{replies + [{'id': 'r' + str(len(replies) + 1), 'post': current_post.id, 'author': 'me', 'text': reply_draft.strip()}]}", reply_draft: "''"}}, {toast: Your reply was sent}]}]}
      - type: list
        id: replies
        items: "[r for r in replies if r.post == current_post.id]"
        empty: No replies yet
        item: {avatar: "avatar:{item.author}", title: "{find(users, item.author).name}", subtitle: "{item.text}"}
  profile:
    title: Profile
    toolbar: {title: "{current_user.name}", subtitle: "{len([p for p in posts if p.author == current_user.id])} posts", nav: back}
    body:
      - {type: image, image: "photo:banner-{current_user.id}", height: 110}
      - type: row
        children:
          - {type: image, image: "avatar:{current_user.id}", width: 64, height: 64, shape: circle}
          - type: column
            flex: 1
            children:
              - {type: text, text: "{current_user.name}", style: title}
              - {type: text, text: "@{current_user.handle}", style: caption, color: muted}
          - {type: button, id: follow_button, visible: "current_user.id != 'me'", label: "{'Following' if current_user.id in following else 'Follow'}", style: "filled", on_tap: [{toggle_in: {following: "{current_user.id}"}}]}
      - {type: text, text: "{current_user.bio}"}
      - {type: text, text: "{current_user.follows} Following · {(current_user.followers or 0) + (1 if current_user.id in following else 0)} Followers", style: caption, color: muted}
      - {type: divider}
      - type: list
        id: profile_posts
        items: "[p for p in posts if p.author == current_user.id]"
        empty: No posts yet
        item: {title: "{item.text}", meta: "{item.time}"}
        on_tap: [{set: {current_post: item, reply_draft: "''"}}, {go: post}]
  compose:
    title: New post
    toolbar:
      title: New post
      nav: {icon: close, desc: Discard, on_tap: [back]}
    body:
      - type: row
        align: top
        children:
          - {type: image, image: "avatar:me", width: 40, height: 40, shape: circle}
          - {type: text_field, id: compose_field, var: draft, hint: "What's happening?", multiline: true, style: filled, flex: 1}
      - type: row
        justify: between
        children:
          - {type: text, text: "{280 - len(draft)} characters left", style: caption, color: muted}
          - {type: button, id: post_button, label: Post, enabled: "draft.strip() != ''", on_tap: [{set: {posts: "[{'id': 'p' + str(len(posts) + 1), 'author': 'me', 'text': draft.strip(), 'time': 'now', 'likes': 0}] + posts", draft: "''"}}, back, {toast: Your post was sent}]}
  search:
    title: Search
    toolbar: {title: Search}
    body:
      - {type: text_field, id: search_field, var: query, hint: Search Chirp, style: search, icon: search}
      - {type: text, visible: "query.strip() == ''", text: Trends for you, style: title}
      - type: list
        id: trending
        visible: "query.strip() == ''"
        items: trending
        item: {title: "{item.tag}", subtitle: "{item.posts}", icon: trending_up}
        on_tap: [{set: {query: "item.tag"}}]
      - type: list
        id: people
        visible: "query.strip() != ''"
        items: users
        filter: "item.id != 'me' and contains(item.name + ' ' + item.handle, query.strip())"
        empty: No people found
        item: {avatar: "avatar:{item.id}", title: "{item.name}", subtitle: "@{item.handle}"}
        on_tap: [{set: {current_user: item}}, {go: profile}]
    bottom_nav:
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: search, label: Search, screen: search}
        - {icon: notifications_none, label: Notifications, screen: notifications, badge: "{len(notifications)}"}
        - {icon: mail_outline, label: Messages, screen: inbox}
  notifications:
    title: Notifications
    toolbar: {title: Notifications}
    body:
      - type: list
        id: notification_list
        items: notifications
        divider: true
        item: {icon: "{item.icon}", title: "{item.text}", meta: "{item.time}"}
    bottom_nav:
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: search, label: Search, screen: search}
        - {icon: notifications_none, label: Notifications, screen: notifications}
        - {icon: mail_outline, label: Messages, screen: inbox}
  inbox:
    title: Messages
    toolbar: {title: Messages}
    body:
      - {type: text, text: "Welcome to your inbox!", style: headline}
      - {type: text, text: "Drop a line, share posts and more with private conversations between you and others.", color: muted}
      - {type: button, label: Write a message, on_tap: [{toast: Direct messages are off for this account}]}
    bottom_nav:
      items:
        - {icon: home, label: Home, screen: home}
        - {icon: search, label: Search, screen: search}
        - {icon: notifications_none, label: Notifications, screen: notifications, badge: "{len(notifications)}"}
        - {icon: mail_outline, label: Messages, screen: inbox}
