app: bazaar
tasks:
  - id: bazaar.open_cart
    instruction: Open your shopping cart
    kind: single
    tags: [icon]
    success: "screen == 'cart'"
    solution:
      - tap: {desc: Cart}
  - id: bazaar.browse_toys
    instruction: Browse the Toys & Games category
    kind: single
    tags: [list]
    success: "screen == 'category' and category == 'toys'"
    solution:
      - tap: {list: categories, has_text: Toys & Games}
  - id: bazaar.wish_second_deal
    instruction: Add the second deal of the day to your wishlist
    kind: single
    tags: [icon, list, ordinal]
    success: "'b02' in wishlist"
    solution:
      - tap: {desc: Add to wishlist, within: {list: deals, index: 1}}
  - id: bazaar.free_shipping
    instruction: Show only the products that ship for free
    kind: single
    tags: [tabs]
    start: category
    state: {category: electronics}
    success: "filter == 'free'"
    solution:
      - tap: {text: Free shipping}
  - id: bazaar.buy_coffee_set
    instruction: Buy the Ceramic Pour-Over Coffee Set and place the order
    kind: multi
    tags: [list, popup]
    success: "any(find(o.items, 'h01') for o in orders)"
    solution:
      - tap: {list: deals, has_text: Ceramic Pour-Over Coffee Set}
      - tap: {id: buy_now}
      - tap: {id: checkout}
      - tap: {id: place_order}
  - id: bazaar.cheapest_headphones
    instruction: Search for headphones and open the cheapest one
    kind: multi
    suite: extra
    tags: [icon, text, list]
    success: "screen == 'product' and current.id == 'b03'"
    solution:
      - tap: {desc: Search}
      - tap: {id: search_field}
      - text: headphones
      - tap: {list: results, has_text: "Kids' Headphones, Volume Limited"}
  - id: bazaar.remove_case
    instruction: Remove the phone case from your cart
    kind: multi
    tags: [icon, popup]
    success: "find(cart, 'b08') == None"
    solution:
      - tap: {desc: Cart}
      - tap: {desc: Remove, within: {list: cart_items, index: 0}}
      - tap: {text: Remove}
  - id: bazaar.two_batteries
    instruction: Put two packs of the AA rechargeable batteries in your cart
    kind: multi
    tags: [list, scroll, icon]
    success: "find(cart, 'b05') != None and find(cart, 'b05').qty == 2"
    solution:
      - tap: {list: categories, has_text: Electronics}
      - scroll: {direction: down, until: {list: products, has_text: "AA Rechargeable Batteries, 4-pack"}}
      - tap: {list: products, has_text: "AA Rechargeable Batteries, 4-pack"}
      - tap: {desc: Increase quantity}
      - tap: {id: add_to_cart}
  - id: bazaar.coffee_set_paypal
    instruction: Buy the Ceramic Pour-Over Coffee Set right away and pay with PayPal
    kind: multi
    suite: extra
    tags: [list, popup]
    success: "any(find(o.items, 'h01') and o.payment == 'paypal' for o in orders)"
    solution:
      - tap: {list: deals, has_text: Ceramic Pour-Over Coffee Set}
      - tap: {id: buy_now}
      - tap: {id: checkout}
      - tap: {text: PayPal}
      - tap: {id: place_order}
