app: shop
tasks:
  - id: shop.open_cart
    instruction: Open my shopping cart
    kind: single
    tags: [icon, toolbar]
    success: "screen == 'cart'"
    solution:
      - tap: {desc: Cart}

  - id: shop.dairy_aisle
    instruction: Show only the dairy products
    kind: single
    tags: [tabs]
    success: "aisle == 'dairy'"
    solution:
      - tap: {text: Dairy}

  - id: shop.favourite_second
    instruction: Add the second product to my favourites
    kind: single
    tags: [grid, icon, ordinal]
    success: "favourites == ['apples']"
    solution:
      - tap: {desc: Add to favourites, within: {list: products, index: 1}}

  - id: shop.add_bananas
    instruction: Put bananas in the cart
    kind: multi
    suite: extra
    tags: [grid]
    success: "any(c.id == 'bananas' for c in cart)"
    solution:
      - tap: {list: products, has_text: Bananas}
      - tap: {id: add_to_cart}

  - id: shop.three_apples
    instruction: Add three bags of Gala apples to the cart
    kind: multi
    tags: [grid, icon]
    success: "any(c.id == 'apples' and c.qty == 3 for c in cart)"
    solution:
      - tap: {list: products, has_text: Gala apples}
      - tap: {desc: Increase quantity}
      - tap: {desc: Increase quantity}
      - tap: {id: add_to_cart}

  - id: shop.search_oat_milk
    instruction: Search for oat milk and add it to the cart
    kind: multi
    tags: [text, search, grid]
    success: "any(c.id == 'oat_milk' for c in cart)"
    solution:
      - tap: {id: search}
      - text: oat
      - tap: {list: products, index: 0}
      - tap: {id: add_to_cart}

  - id: shop.quick_add_first
    instruction: Without opening it, add the first product to the cart from its quick menu
    kind: multi
    suite: extra
    tags: [long_press, popup, ordinal, grid]
    success: "any(c.id == 'bananas' for c in cart) and screen == 'home'"
    solution:
      - long_press: {list: products, index: 0}
      - tap: {text: Add to cart}

  - id: shop.promo_code
    instruction: Apply the promo code SAVE10 to my cart
    kind: multi
    tags: [text]
    start: cart
    state: {cart: [{id: milk, qty: 1}, {id: sourdough, qty: 1}]}
    success: "coupon_applied"
    solution:
      - tap: {id: coupon}
      - text: SAVE10
      - tap: {id: apply_coupon}

  - id: shop.delivery_tomorrow_morning
    instruction: Pick the tomorrow morning delivery slot
    kind: multi
    suite: extra
    tags: [popup]
    start: cart
    state: {cart: [{id: eggs, qty: 1}]}
    success: "slot == 'Tomorrow 08:00-09:00'"
    solution:
      - tap: {id: choose_slot}
      - tap: {text: "Tomorrow 08:00-09:00"}

  - id: shop.remove_milk
    instruction: Remove the milk from my cart
    kind: multi
    tags: [icon, popup]
    start: cart
    state: {cart: [{id: sourdough, qty: 1}, {id: milk, qty: 2}, {id: honey, qty: 1}]}
    success: "'milk' not in ids(cart) and len(cart) == 2"
    solution:
      - tap: {desc: Remove Whole milk}
      - tap: {text: Remove}

  - id: shop.checkout_baker_street
    instruction: Check out and have the order delivered to 12 Baker Street
    kind: multi
    tags: [text]
    start: cart
    state: {cart: [{id: apples, qty: 2}, {id: yogurt, qty: 1}], slot: "Today 18:00-19:00"}
    success: "len(orders) == 2 and lower(orders[-1].address) == '12 baker street' and cart == []"
    solution:
      - tap: {id: checkout}
      - tap: {id: address}
      - text: 12 Baker Street
      - tap: {id: place_order}

  - id: shop.find_tomatoes
    instruction: Scroll down to the cherry tomatoes and open them
    kind: multi
    tags: [scroll, grid]
    success: "screen == 'product' and current.id == 'tomatoes'"
    solution:
      - scroll: down
      - scroll: {direction: down, until: {list: products, has_text: Cherry tomatoes}}
      - tap: {list: products, has_text: Cherry tomatoes}

  - id: shop.look_then_orders
    instruction: Look at the first product, then go back and open my past orders
    kind: multi
    tags: [back, navigation, ordinal]
    success: "screen == 'orders' and 'bananas' in viewed"
    solution:
      - tap: {list: products, index: 0}
      - back
      - tap: {text: Orders}

  - id: shop.bakery_promo
    instruction: Swipe the banner to the bakery offer and open it
    kind: multi
    suite: extra
    tags: [carousel, scroll]
    success: "aisle == 'bakery'"
    solution:
      - scroll: {direction: right, in: {id: promos}}
      - tap: {id: promos}

  - id: shop.reorder_last
    instruction: Reorder my last order
    kind: multi
    suite: extra
    tags: [icon, navigation]
    success: "sorted(ids(cart)) == ['bananas', 'eggs', 'milk', 'sourdough']"
    solution:
      - tap: {text: Orders}
      - tap: {desc: Reorder order 1042}
