id: bazaar
name: Bazaar
domain: shopping
package: market.bazaar.shop
color: "#E65100"
start: home
data:
  categories:
    - {id: electronics, name: Electronics, icon: devices}
    - {id: home, name: Home & Kitchen, icon: kitchen}
    - {id: fashion, name: Fashion, icon: checkroom}
    - {id: sports, name: Sports, icon: sports_soccer}
    - {id: toys, name: Toys & Games, icon: toys}
    - {id: books, name: Books, icon: menu_book}
  products:
    - {id: b01, cat: electronics, name: "Wireless Earbuds Pro", price: 59.99, label: "$59.99", rating: 4.5, reviews: 2314, ship_free: true, seller: SoundWave, image: "product:phone-earbuds"}
    - {id: b02, cat: electronics, name: "Over-Ear Headphones, Noise Cancelling", price: 129.00, label: "$129.00", rating: 4.7, reviews: 8120, ship_free: true, seller: SoundWave, image: "product:box-headphones"}
    - {id: b03, cat: electronics, name: "Kids' Headphones, Volume Limited", price: 19.50, label: "$19.50", rating: 4.2, reviews: 640, ship_free: false, seller: LittleTech, image: "product:box-kids-headphones"}
    - {id: b04, cat: electronics, name: "USB-C Fast Charger 30W", price: 24.99, label: "$24.99", rating: 4.6, reviews: 5102, ship_free: true, seller: VoltHub, image: "product:box-charger"}
    - {id: b05, cat: electronics, name: "AA Rechargeable Batteries, 4-pack", price: 12.49, label: "$12.49", rating: 4.4, reviews: 3377, ship_free: false, seller: VoltHub, image: "product:box-batteries"}
    - {id: b06, cat: electronics, name: "Smartwatch with GPS", price: 179.00, label: "$179.00", rating: 4.3, reviews: 1290, ship_free: true, seller: Tickr, image: "product:watch-black"}
    - {id: b07, cat: electronics, name: "Bluetooth Speaker, Waterproof", price: 45.00, label: "$45.00", rating: 4.5, reviews: 2750, ship_free: true, seller: SoundWave, image: "product:bottle-speaker"}
    - {id: b08, cat: electronics, name: "Clear Phone Case", price: 9.99, label: "$9.99", rating: 4.1, reviews: 980, ship_free: false, seller: CaseCo, image: "product:phone-case"}
    - {id: h01, cat: home, name: "Ceramic Pour-Over Coffee Set", price: 34.00, label: "$34.00", rating: 4.8, reviews: 712, ship_free: true, seller: Kiln & Co, image: "product:mug-white"}
    - {id: h02, cat: home, name: "Cast Iron Skillet 26 cm", price: 39.90, label: "$39.90", rating: 4.7, reviews: 4410, ship_free: false, seller: Forge, image: "product:box-skillet"}
    - {id: h03, cat: home, name: "Linen Table Lamp", price: 49.00, label: "$49.00", rating: 4.4, reviews: 233, ship_free: true, seller: Lumen, image: "product:lamp-linen"}
    - {id: h04, cat: home, name: "Insulated Water Bottle 750 ml", price: 22.00, label: "$22.00", rating: 4.6, reviews: 6021, ship_free: true, seller: Hydra, image: "product:bottle-steel"}
    - {id: h05, cat: home, name: "Oak Bookshelf Chair", price: 149.00, label: "$149.00", rating: 4.0, reviews: 88, ship_free: false, seller: Nordwood, image: "product:chair-oak"}
    - {id: f01, cat: fashion, name: "Trail Running Shoes", price: 89.95, label: "$89.95", rating: 4.6, reviews: 1530, ship_free: true, seller: Stride, image: "product:shoe-trail"}
    - {id: f02, cat: fashion, name: "Organic Cotton T-Shirt", price: 18.00, label: "$18.00", rating: 4.3, reviews: 2200, ship_free: false, seller: Loom, image: "product:shirt-green"}
    - {id: f03, cat: fashion, name: "Canvas Tote Bag", price: 15.50, label: "$15.50", rating: 4.5, reviews: 940, ship_free: true, seller: Loom, image: "product:bag-canvas"}
    - {id: s01, cat: sports, name: "Yoga Mat, Non-Slip", price: 27.99, label: "$27.99", rating: 4.5, reviews: 3104, ship_free: true, seller: Flex, image: "product:box-yoga-mat"}
    - {id: s02, cat: sports, name: "Adjustable Dumbbells 2 x 10 kg", price: 99.00, label: "$99.00", rating: 4.4, reviews: 870, ship_free: false, seller: IronWorks, image: "product:box-dumbbells"}
    - {id: t01, cat: toys, name: "Wooden Train Set, 50 pieces", price: 42.00, label: "$42.00", rating: 4.9, reviews: 1120, ship_free: true, seller: Tinker, image: "product:box-train"}
    - {id: t02, cat: toys, name: "1000-Piece Puzzle: Night Sky", price: 16.99, label: "$16.99", rating: 4.7, reviews: 605, ship_free: false, seller: Tinker, image: "product:box-puzzle"}
    - {id: k01, cat: books, name: "The Salt Road (paperback)", price: 14.99, label: "$14.99", rating: 4.6, reviews: 3012, ship_free: false, seller: Pageturner, image: "product:book-salt"}
    - {id: k02, cat: books, name: "Cooking for Two: 100 Recipes", price: 24.00, label: "$24.00", rating: 4.5, reviews: 441, ship_free: true, seller: Pageturner, image: "product:book-cooking"}
  deals: [h01, b02, f01, t01, b07, h04]
state:
  cart:
    - {id: b08, qty: 1}
  wishlist: []
  category: electronics
  filter: all
  current: null
  qty: 1
  query: ""
  payment: card
  orders: []
  express: false
  deal_alerts: true
modals:
  checkout:
    style: sheet
    title: "Checkout · ${round(sum([find(products, c.id).price * c.qty for c in cart]), 2)} total"
    text: "Deliver to Sam Rivera, 18 Harbour Street, Portland. {'Express delivery tomorrow' if express else 'Standard delivery in 3-5 days'}."
    body:
      - {type: switch, id: express_switch, label: "Express delivery (+$6.99)", var: express}
      - type: chips
        var: payment
        items:
          - {label: "Card •••• 4242", value: card}
          - {label: PayPal, value: paypal}
          - {label: Cash on delivery, value: cash}
    buttons:
      - {label: Cancel}
      - {label: Place order, style: filled, id: place_order, on_tap: [{set: {orders: "{orders + [{'id': 'o' + str(len(orders) + 1), 'items': cart, 'payment': payment, 'express': express}]}", cart: "[]"}}, {replace: order_done}]}
  confirm_remove:
    style: dialog
    title: Remove item?
    text: "{find(products, item.id).name} will be removed from your cart."
    buttons:
      - {label: Keep it}
      - {label: Remove, style: danger, on_tap: [{set: {cart: "[c for c in cart if c.id != item.id]"}}, {toast: Item removed}]}
screens:
  home:
    title: Home
    toolbar:
      title: Bazaar
      actions:
        - {icon: search, desc: Search, id: search_button, on_tap: [{set: {query: "''"}}, {go: search}]}
        - {icon: shopping_cart, desc: Cart, id: cart_button, badge: "{sum([c.qty for c in cart]) if cart else ''}", on_tap: [{go: cart}]}
    body:
      - {type: image, image: "pattern:summer-sale", height: 120, shape: rounded, desc: "Summer sale: up to 40% off"}
      - {type: text, text: Shop by category, style: title}
      - type: grid
        id: categories
        columns: 3
        items: categories
        item: {icon: "{item.icon}", title: "{item.name}"}
        on_tap: [{set: {category: "item.id", filter: "'all'"}}, {go: category}]
      - {type: text, text: Deals of the day, style: title}
      - type: list
        id: deals
        items: "[find(products, d) for d in deals]"
        style: media
        item:
          image: "{item.image}"
          title: "{item.name}"
          subtitle: "{item.label} · {item.rating} stars ({item.reviews})"
          meta: "{'Free shipping' if item.ship_free else ''}"
          trailing: {icon: "{'favorite' if item.id in wishlist else 'favorite_border'}", desc: "{'Remove from wishlist' if item.id in wishlist else 'Add to wishlist'}", on_tap: [{toggle_in: {wishlist: "{item.id}"}}]}
        on_tap: [{set: {current: item, qty: 1}}, {go: product}]
    bottom_nav: &nav
      items:
        - {icon: storefront, label: Home, screen: home}
        - {icon: favorite_border, label: Wishlist, screen: wishlist}
        - {icon: receipt_long, label: Orders, screen: orders}
        - {icon: person_outline, label: Account, screen: account}
  category:
    title: Category
    toolbar:
      title: "{find(categories, category).name}"
      nav: back
      actions:
        - {icon: shopping_cart, desc: Cart, badge: "{sum([c.qty for c in cart]) if cart else ''}", on_tap: [{go: cart}]}
    body:
      - {type: chips, id: filters, var: filter, items: [{label: All, value: all}, {label: Free shipping, value: free}, {label: Under $30, value: under30}, {label: "Rated 4.5+", value: top}]}
      - type: grid
        id: products
        columns: 2
        items: "[p for p in products if p.cat == category]"
        filter: "filter == 'all' or (filter == 'free' and item.ship_free) or (filter == 'under30' and item.price < 30) or (filter == 'top' and item.rating >= 4.5)"
        empty: No products match this filter
        item: {image: "{item.image}", title: "{item.name}", subtitle: "{item.label}"}
        on_tap: [{set: {current: item, qty: 1}}, {go: product}]
  search:
    title: Search
    toolbar: {title: Search, nav: back}
    body:
      - {type: text_field, id: search_field, var: query, hint: Search Bazaar, style: search, icon: search}
      - type: list
        id: results
        items: "[p for p in products if query.strip() != '' and contains(p.name + ' ' + p.seller, query.strip())]"
        style: media
        empty: "{'Search for products, brands and more' if query.strip() == '' else 'No results'}"
        item: {image: "{item.image}", title: "{item.name}", subtitle: "{item.label} · {item.rating} stars"}
        on_tap: [{set: {current: item, qty: 1}}, {go: product}]
  product:
    title: Product
    toolbar:
      title: "{find(categories, current.cat).name}"
      nav: back
      actions:
        - {icon: "{'favorite' if current.id in wishlist else 'favorite_border'}", desc: "{'Remove from wishlist' if current.id in wishlist else 'Add to wishlist'}", id: wish_button, on_tap: [{toggle_in: {wishlist: "{current.id}"}}]}
        - {icon: shopping_cart, desc: Cart, badge: "{sum([c.qty for c in cart]) if cart else ''}", on_tap: [{go: cart}]}
    body:
      - {type: image, image: "{current.image}", height: 260}
      - {type: text, text: "{current.name}", style: title}
      - {type: text, text: "{current.rating} stars · {current.reviews} ratings · sold by {current.seller}", style: caption, color: muted}
      - {type: text, text: "{current.label}", style: headline, color: primary}
      - {type: text, text: "{'FREE delivery' if current.ship_free else 'Delivery $4.99'}", style: caption}
      - type: row
        children:
          - {type: text, text: Quantity}
          - {type: icon, id: qty_minus, icon: remove_circle_outline, desc: Decrease quantity, on_tap: [{if: "qty > 1", then: [{increment: {qty: -1}}]}]}
          - {type: text, id: qty_value, text: "{qty}", bold: true}
          - {type: icon, id: qty_plus, icon: add_circle_outline, desc: Increase quantity, on_tap: [{if: "qty < 10", then: [{increment: {qty: 1}}]}]}
      - type: button
        id: add_to_cart
        label: Add to cart
        icon: add_shopping_cart
        full_width: true
        on_tap:
          - if: "find(cart, current.id)"
            then: [{update: {var: cart, where: "row.id == current.id", set: {qty: "row.qty + qty"}}}]
            else: [{set: {cart: "{cart + [{'id': current.id, 'qty': qty}]}"}}]
          - {toast: "Added to cart"}
      - {type: button, id: buy_now, label: Buy now, style: outlined, full_width: true, on_tap: [{if: "not find(cart, current.id)", then: [{set: {cart: "{cart + [{'id': current.id, 'qty': qty}]}"}}]}, {go: cart}]}
  cart:
    title: Cart
    toolbar: {title: "Cart ({sum([c.qty for c in cart])})", nav: back}
    body:
      - type: list
        id: cart_items
        items: cart
        style: media
        empty: Your cart is empty
        item:
          image: "{find(products, item.id).image}"
          title: "{find(products, item.id).name}"
          subtitle: "Qty {item.qty} · ${round(find(products, item.id).price * item.qty, 2)}"
          trailing: {icon: delete_outline, desc: Remove, on_tap: [{open: confirm_remove}]}
      - {type: text, text: "Subtotal: ${round(sum([find(products, c.id).price * c.qty for c in cart]), 2)}", style: title, visible: "len(cart) > 0"}
      - {type: button, id: checkout, label: Proceed to checkout, full_width: true, enabled: "len(cart) > 0", on_tap: [{open: checkout}]}
  order_done:
    title: Order placed
    toolbar: {title: Order placed, nav: {icon: close, desc: Close, on_tap: [home]}}
    body:
      - {type: icon, icon: check_circle, size: 72, color: primary}
      - {type: text, text: "Thank you! Your order is confirmed.", style: headline, align: center}
      - {type: text, text: "Order {orders[-1].id if orders else ''} · paid by {payment}", align: center, color: muted}
      - {type: button, label: Continue shopping, full_width: true, on_tap: [home]}
  wishlist:
    title: Wishlist
    toolbar: {title: Wishlist}
    body:
      - type: list
        id: wishlist_items
        items: "[p for p in products if p.id in wishlist]"
        style: media
        empty: Tap the heart on a product to save it here
        item: {image: "{item.image}", title: "{item.name}", subtitle: "{item.label}"}
        on_tap: [{set: {current: item, qty: 1}}, {go: product}]
    bottom_nav: *nav
  orders:
    title: Orders
    toolbar: {title: Your orders}
    body:
      - type: list
        id: order_list
        items: orders
        empty: No orders yet
        item: {icon: local_shipping, title: "Order {item.id}", subtitle: "{len(item['items'])} items · {item.payment}"}
    bottom_nav: *nav
  account:
    title: Account
    toolbar: {title: "Hello, Sam"}
    body:
      - {type: switch, id: deal_alerts, label: Deal alerts, var: deal_alerts}
      - {type: text_button, label: Addresses, icon: home, on_tap: [{toast: "18 Harbour Street, Portland"}]}
      - {type: text_button, label: Payment methods, icon: credit_card, on_tap: [{toast: "Card •••• 4242"}]}
    bottom_nav: *nav
