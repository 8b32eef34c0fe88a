id: shop
name: FreshCart
domain: shopping
description: A grocery delivery app with aisles, a cart, promo codes, delivery slots and past orders.
color: "#2E7D32"
start: home

data:
  aisles:
    - {id: fruit, name: Fruit}
    - {id: veg, name: Vegetables}
    - {id: dairy, name: Dairy & eggs}
    - {id: bakery, name: Bakery}
    - {id: drinks, name: Drinks}
    - {id: pantry, name: Pantry}
  products:
    - {id: bananas, aisle: fruit, name: Bananas, unit: "bunch of 6", price: 1.89, sale: false, image: "food:bananas",
       about: "Sweet Cavendish bananas, ripe in two to three days."}
    - {id: apples, aisle: fruit, name: Gala apples, unit: "1 kg", price: 3.20, sale: true, image: "food:apples",
       about: "Crisp and sweet apples from local orchards."}
    - {id: strawberries, aisle: fruit, name: Strawberries, unit: "400 g", price: 4.50, sale: false, image: "food:strawberries",
       about: "Picked yesterday, best eaten within two days."}
    - {id: avocados, aisle: fruit, name: Avocados, unit: "each", price: 1.25, sale: false, image: "food:avocados",
       about: "Hass avocados, ready to eat."}
    - {id: oranges, aisle: fruit, name: Navel oranges, unit: "1.5 kg", price: 3.99, sale: false, image: "food:oranges",
       about: "Seedless and juicy."}
    - {id: carrots, aisle: veg, name: Carrots, unit: "1 kg", price: 1.10, sale: false, image: "food:carrots",
       about: "Washed carrots, great for soups and snacks."}
    - {id: spinach, aisle: veg, name: Baby spinach, unit: "200 g", price: 2.30, sale: true, image: "food:spinach",
       about: "Tender leaves, washed and ready to eat."}
    - {id: tomatoes, aisle: veg, name: Cherry tomatoes, unit: "300 g", price: 2.75, sale: false, image: "food:tomatoes",
       about: "Sweet vine tomatoes."}
    - {id: potatoes, aisle: veg, name: Potatoes, unit: "2.5 kg", price: 2.99, sale: false, image: "food:potatoes",
       about: "All-rounder potatoes for mashing, roasting and baking."}
    - {id: milk, aisle: dairy, name: Whole milk, unit: "2 l", price: 1.79, sale: false, image: "product:bottle-white",
       about: "Fresh pasteurised whole milk."}
    - {id: oat_milk, aisle: dairy, name: Oat milk, unit: "1 l", price: 2.10, sale: true, image: "product:box-beige",
       about: "Barista oat drink, no added sugar."}
    - {id: yogurt, aisle: dairy, name: Greek yogurt, unit: "500 g", price: 2.60, sale: false, image: "product:mug-white",
       about: "Thick and creamy, 10% fat."}
    - {id: cheddar, aisle: dairy, name: Mature cheddar, unit: "350 g", price: 3.80, sale: false, image: "product:box-yellow",
       about: "Aged for twelve months."}
    - {id: eggs, aisle: dairy, name: Free-range eggs, unit: "12 pack", price: 3.40, sale: false, image: "product:box-brown",
       about: "Large eggs from free-range hens."}
    - {id: sourdough, aisle: bakery, name: Sourdough loaf, unit: "800 g", price: 3.50, sale: false, image: "food:sourdough",
       about: "Baked this morning with a slow-proved starter."}
    - {id: croissants, aisle: bakery, name: Butter croissants, unit: "4 pack", price: 2.95, sale: true, image: "food:croissants",
       about: "Flaky all-butter croissants."}
    - {id: orange_juice, aisle: drinks, name: Orange juice, unit: "1 l", price: 2.40, sale: false, image: "product:bottle-orange",
       about: "Freshly squeezed, not from concentrate."}
    - {id: sparkling, aisle: drinks, name: Sparkling water, unit: "6 x 500 ml", price: 3.00, sale: false, image: "product:bottle-blue",
       about: "Lightly sparkling mineral water."}
    - {id: honey, aisle: pantry, name: Wildflower honey, unit: "340 g", price: 5.20, sale: false, image: "product:box-gold",
       about: "Raw honey from local beekeepers."}
    - {id: pasta, aisle: pantry, name: Penne pasta, unit: "500 g", price: 1.30, sale: false, image: "product:box-blue",
       about: "Bronze-cut durum wheat pasta."}
    - {id: olive_oil, aisle: pantry, name: Olive oil, unit: "750 ml", price: 7.90, sale: true, image: "product:bottle-green",
       about: "Extra virgin, cold pressed."}
    - {id: cereal, aisle: pantry, name: Crunchy granola, unit: "750 g", price: 4.10, sale: false, image: "product:box-red",
       about: "Oats, almonds and honey, baked until golden."}
  promos:
    - {title: "Fresh fruit: up to 30% off", image: "food:fruit-bowl", aisle: fruit}
    - {title: "Bakery: warm from the oven", image: "food:bread-basket", aisle: bakery}
    - {title: "Dairy deals this week", image: "product:bottle-white-milk", aisle: dairy}
  slots:
    - "Today 18:00-19:00"
    - "Today 20:00-21:00"
    - "Tomorrow 08:00-09:00"
    - "Tomorrow 12:00-13:00"

state:
  aisle: all
  query: ""
  cart: []
  favourites: []
  viewed: []
  current: null
  qty: 1
  promo_page: 0
  coupon: ""
  coupon_applied: false
  slot: ""
  address: ""
  notes: ""
  leave_at_door: false
  substitutions: true
  eco_bags: false
  offers: true
  signed_in: true
  orders:
    - {number: "1042", date: "Last Tuesday", total: 18.64, address: "4 Elm Road", items: [{id: milk, qty: 2}, {id: sourdough, qty: 1}, {id: bananas, qty: 1}, {id: eggs, qty: 1}]}

modals:
  quick_menu:
    style: menu
    title: "{item.name}"
    options:
      - {icon: add_shopping_cart, label: Add to cart,
         on_tap: [{if: "item.id in ids(cart)", then: [{update: {var: cart, where: "row.id == item.id", set: {qty: "row.qty + 1"}}}],
                   else: [{append: {cart: "{'id': item.id, 'qty': 1}"}}]}, {toast: "{item.name} added to cart"}]}
      - {icon: "{'favorite' if item.id in favourites else 'favorite_border'}",
         label: "{'Remove from favourites' if item.id in favourites else 'Add to favourites'}",
         on_tap: [{toggle_in: {favourites: "{item.id}"}}]}
      - {icon: info_outline, label: View details, on_tap: [{set: {current: item, qty: 1}}, {append: {viewed: "{item.id}"}}, {go: product}]}
  confirm_remove:
    title: "Remove {find(products, item.id).name}?"
    text: It will be taken out of your cart.
    buttons:
      - {label: Keep}
      - {label: Remove, style: danger, on_tap: [{set: {cart: "[c for c in cart if c.id != item.id]"}}, {toast: Removed from cart}]}
  slots:
    style: sheet
    title: Choose a delivery time
    text: Slots are one hour long. Delivery is free over $25.
    options:
      - {icon: schedule, label: "Today 18:00-19:00", on_tap: [{set: {slot: "'Today 18:00-19:00'"}}]}
      - {icon: schedule, label: "Today 20:00-21:00", on_tap: [{set: {slot: "'Today 20:00-21:00'"}}]}
      - {icon: wb_sunny, label: "Tomorrow 08:00-09:00", on_tap: [{set: {slot: "'Tomorrow 08:00-09:00'"}}]}
      - {icon: wb_sunny, label: "Tomorrow 12:00-13:00", on_tap: [{set: {slot: "'Tomorrow 12:00-13:00'"}}]}
  sign_out:
    title: Sign out of FreshCart?
    text: Your cart will be kept on this phone.
    buttons:
      - {label: Cancel}
      - {label: Sign out, style: danger, on_tap: [{set: {signed_in: false}}, {toast: Signed out}]}

screens:
  home:
    toolbar:
      title: FreshCart
      subtitle: "Delivering to Home · 30 min"
      actions:
        - {icon: shopping_cart, desc: Cart, id: cart_button, badge: "{sum(c.qty for c in cart)}", on_tap: [{go: cart}]}
    body:
      - {type: text_field, id: search, var: query, hint: Search groceries, style: search, icon: search}
      - type: carousel
        id: promos
        visible: "query.strip() == ''"
        items: promos
        item: {image: "{item.image}", title: "{item.title}"}
        var: promo_page
        height: 170
        on_tap: [{set: {aisle: "item.aisle"}}]
      - type: chips
        var: aisle
        items:
          - {label: All, value: all}
          - {label: Fruit, value: fruit}
          - {label: Vegetables, value: veg}
          - {label: Dairy, value: dairy}
          - {label: Bakery, value: bakery}
          - {label: Drinks, value: drinks}
          - {label: Pantry, value: pantry}
      - type: grid
        id: products
        columns: 2
        items: products
        filter: "(aisle == 'all' or item.aisle == aisle) and contains(item.name + ' ' + item.aisle, query)"
        empty: "Nothing found for \"{query}\""
        item:
          image: "{item.image}"
          title: "{item.name}"
          subtitle: "${fmt(item.price, '.2f')} · {item.unit}"
          badge: "{'Sale' if item.sale else ''}"
          trailing: {icon: "{'favorite' if item.id in favourites else 'favorite_border'}",
                     desc: "{'Remove from favourites' if item.id in favourites else 'Add to favourites'}",
                     on_tap: [{toggle_in: {favourites: "{item.id}"}}]}
        on_tap: [{set: {current: item, qty: 1}}, {append: {viewed: "{item.id}"}}, {go: product}]
        on_long_press: [{open: quick_menu}]
    bottom_nav: &tabs
      items:
        - {icon: storefront, label: Shop, screen: home}
        - {icon: favorite, label: Favourites, screen: favourites, badge: "{len(favourites)}"}
        - {icon: receipt_long, label: Orders, screen: orders}
        - {icon: person, label: Account, screen: account}

  product:
    toolbar:
      title: "{([a.name for a in aisles if a.id == current.aisle] or ['Product'])[0]}"
      nav: back
      actions:
        - {icon: "{'favorite' if current.id in favourites else 'favorite_border'}",
           desc: "{'Remove from favourites' if current.id in favourites else 'Add to favourites'}",
           on_tap: [{toggle_in: {favourites: "{current.id}"}}]}
        - {icon: shopping_cart, desc: Cart, badge: "{sum(c.qty for c in cart)}", on_tap: [{go: cart}]}
    body:
      - {type: image, image: "{current.image}", height: 250}
      - {type: text, text: "{current.name}", style: headline}
      - {type: text, text: "{current.unit}", style: body_small, color: muted}
      - {type: text, text: "${fmt(current.price, '.2f')}", style: title, color: primary}
      - type: row
        children:
          - {type: icon, icon: remove_circle_outline, desc: Decrease quantity, id: decrease, on_tap: [{set: {qty: "max(1, qty - 1)"}}]}
          - {type: text, id: quantity, text: "{qty}", style: title}
          - {type: icon, icon: add_circle_outline, desc: Increase quantity, id: increase, on_tap: [{set: {qty: "min(20, qty + 1)"}}]}
          - {type: text, text: "in your cart: {sum(c.qty for c in cart if c.id == current.id)}", style: caption, flex: 1}
      - type: button
        id: add_to_cart
        label: "Add to cart · ${fmt((current.price or 0) * qty, '.2f')}"
        icon: add_shopping_cart
        full_width: true
        on_tap:
          - if: "current.id in ids(cart)"
            then: [{update: {var: cart, where: "row.id == current.id", set: {qty: "row.qty + qty"}}}]
            else: [{append: {cart: "{'id': current.id, 'qty': qty}"}}]
          - {toast: "Added {qty} × {current.name}"}
      - {type: divider}
      - {type: text, text: About this item, style: subtitle}
      - {type: text, text: "{current.about}", style: body}

  cart:
    toolbar: {title: Your cart, nav: back}
    body:
      - type: list
        id: cart
        items: cart
        empty: Your cart is empty
        item:
          image: "{find(products, item.id).image}"
          title: "{find(products, item.id).name}"
          subtitle: "{item.qty} × ${fmt(find(products, item.id).price, '.2f')}"
          trailing: {icon: delete_outline, desc: "Remove {find(products, item.id).name}", on_tap: [{open: confirm_remove}]}
      - {type: text, visible: "len(cart) > 0", text: "Subtotal ${fmt(sum(find(products, c.id).price * c.qty for c in cart), '.2f')}", style: subtitle}
      - type: row
        visible: "len(cart) > 0"
        children:
          - {type: text_field, id: coupon, var: coupon, hint: Promo code, flex: 1}
          - {type: button, id: apply_coupon, label: Apply, style: outlined,
             on_tap: [{if: "coupon.strip().upper() == 'SAVE10'", then: [{set: {coupon_applied: true}}, {toast: "Promo applied: 10% off"}],
                       else: [{set: {coupon_applied: false}}, {toast: That code is not valid}]}]}
      - {type: text, visible: coupon_applied, text: "Promo SAVE10: -${fmt(0.1 * sum(find(products, c.id).price * c.qty for c in cart), '.2f')}", color: primary}
      - {type: button, id: choose_slot, visible: "len(cart) > 0", label: "{slot or 'Choose delivery time'}", icon: schedule, style: tonal, full_width: true, on_tap: [{open: slots}]}
      - {type: button, id: checkout, visible: "len(cart) > 0", label: Checkout, full_width: true, enabled: "slot != ''", on_tap: [{go: checkout}]}
      - {type: text, visible: "len(cart) > 0 and slot == ''", text: Choose a delivery time to check out, style: caption}

  checkout:
    toolbar: {title: Checkout, nav: back}
    body:
      - {type: text, text: Delivery address, style: overline}
      - {type: text_field, id: address, var: address, hint: Street and number, icon: home}
      - {type: text_field, id: notes, var: notes, hint: Note for the driver (optional), icon: edit_note}
      - {type: checkbox, id: leave_at_door, label: Leave at the door, var: leave_at_door}
      - {type: switch, id: substitutions, label: Allow substitutions, var: substitutions}
      - {type: text, text: "{slot} · {sum(c.qty for c in cart)} items", style: body_small}
      - type: button
        id: place_order
        label: Place order
        full_width: true
        enabled: "address.strip() != ''"
        on_tap:
          - append: {orders: "{'number': str(1043 + len(orders) - 1), 'date': 'Today', 'total': round(sum(find(products, c.id).price * c.qty for c in cart) * (0.9 if coupon_applied else 1.0), 2), 'address': address.strip(), 'items': cart, 'slot': slot}"}
          - {set: {cart: "[]", coupon: "''", coupon_applied: false}}
          - {replace: placed}

  placed:
    toolbar: {title: Order placed, style: center}
    body:
      - {type: spacer, height: 40}
      - {type: icon, icon: check_circle, size: 72, color: primary}
      - {type: text, text: Thank you!, style: headline, align: center}
      - {type: text, text: "Order #{orders[-1].number if orders else ''} will arrive {orders[-1].slot if orders else ''} at {orders[-1].address if orders else ''}.", style: body, align: center}
      - {type: button, id: keep_shopping, label: Keep shopping, full_width: true, on_tap: [home]}

  favourites:
    toolbar: {title: Favourites}
    body:
      - type: grid
        id: favourites
        items: "[p for p in products if p.id in favourites]"
        empty: Tap the heart on a product to keep it here
        item:
          image: "{item.image}"
          title: "{item.name}"
          subtitle: "${fmt(item.price, '.2f')}"
          trailing: {icon: favorite, desc: Remove from favourites, on_tap: [{remove: {favourites: "{item.id}"}}]}
        on_tap: [{set: {current: item, qty: 1}}, {append: {viewed: "{item.id}"}}, {go: product}]
    bottom_nav: *tabs

  orders:
    toolbar: {title: Your orders}
    body:
      - type: list
        id: orders
        items: "orders[::-1]"
        empty: No orders yet
        item:
          icon: receipt_long
          title: "Order #{item.number} · {item.date}"
          subtitle: "{sum(i.qty for i in item.items)} items · ${fmt(item.total, '.2f')} · {item.address}"
          trailing: {icon: replay, desc: "Reorder order {item.number}", on_tap: [{set: {cart: "cart + item['items']"}}, {toast: Items added to your cart}]}
    bottom_nav: *tabs

  account:
    toolbar: {title: Account}
    body:
      - type: row
        children:
          - {type: image, image: "avatar:sam", height: 56, shape: circle}
          - type: column
            flex: 1
            children:
              - {type: text, text: "{'Sam Rivera' if signed_in else 'Guest'}", style: subtitle}
              - {type: text, text: "{'sam.rivera@example.com' if signed_in else 'Not signed in'}", style: caption}
      - {type: divider}
      - {type: switch, id: offers, label: Offers and promotions, var: offers}
      - {type: checkbox, id: eco_bags, label: Deliver in reusable bags, var: eco_bags}
      - {type: divider}
      - {type: text_button, id: sign_out, label: Sign out, visible: signed_in, on_tap: [{open: sign_out}]}
    bottom_nav: *tabs
