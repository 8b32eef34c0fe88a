"""Word pools for generated screens: realistic names, titles, labels and icon meanings."""
from __future__ import annotations

FIRST = ["Laura", "Mateo", "Aisha", "Kenji", "Sofia", "Liam", "Priya", "Jonas", "Chloe", "Omar", "Elena",
         "Noah", "Mei", "Lucas", "Fatima", "Ethan", "Hana", "Diego", "Zara", "Felix", "Amara", "Oscar",
         "Ines", "Ravi", "Nora", "Samuel", "Yara", "Victor", "Leila", "Hugo"]
LAST = ["Chen", "Garcia", "Khan", "Sato", "Rossi", "Murphy", "Patel", "Berg", "Dubois", "Haddad", "Novak",
        "Williams", "Lin", "Silva", "Zahra", "Brown", "Kim", "Lopez", "Ahmed", "Weber", "Okafor", "Nilsson",
        "Costa", "Shah", "Larsen", "Adeyemi", "Fischer", "Moreau", "Ito", "Keller"]

# Each kind of list: what one item is called, and how to make an item's texts from (rng, person).
SUBJECTS = ["Quarterly report draft", "Dinner on Friday?", "Your flight to Lisbon", "Invoice #4821",
            "Team offsite agenda", "Re: apartment viewing", "Photos from the weekend", "Password reset",
            "Book club: next pick", "Lunch tomorrow", "Contract for review", "Welcome aboard!",
            "Your order has shipped", "Meeting notes", "Concert tickets", "Garden party invite"]
SONGS = ["Midnight Drive", "Paper Lanterns", "Slow Tide", "Golden Hour", "City of Glass", "Northern Lights",
         "Coffee at Dawn", "Electric Heart", "Silver Rain", "Wild Orchard", "Neon Summer", "Blue Harbor",
         "Open Road", "Falling Leaves", "Quiet Storm", "Desert Rose"]
ARTISTS = ["The Lumens", "Ada Park", "Velvet Echo", "Marco Reyes", "Nightjar", "Lia Moon", "Static Bloom",
           "June & the Keys", "Kofi Mensah", "Harbor Lights"]
FILES = ["budget_2024.xlsx", "holiday-photos.zip", "thesis_final_v3.pdf", "meeting-notes.docx",
         "passport_scan.jpg", "invoice_4821.pdf", "recipes.txt", "slides_q3.pptx", "contract_signed.pdf",
         "floor_plan.png", "playlist.m3u", "tax_return_2023.pdf", "resume.pdf", "birthday_video.mp4"]
PLACES = ["Blue Bottle Coffee", "Central Library", "Riverside Park", "Nonna's Trattoria", "City Museum of Art",
          "Harbor Fish Market", "Sunrise Yoga Studio", "Green Leaf Pharmacy", "Old Town Bakery",
          "Northside Climbing Gym", "Lotus Thai Kitchen", "Grand Cinema", "Maple Street Dentist",
          "Corner Bookshop", "Westfield Mall", "Seaside Hostel"]
ARTICLES = ["How to sleep better in 5 steps", "The best hiking trails near you", "Inside the new metro line",
            "Ten recipes for busy weeknights", "Why batteries are getting cheaper", "A guide to houseplants",
            "What the election means for rent", "Learning a language at 40", "The future of electric planes",
            "Budget travel in Japan", "The science of habits", "Saving for your first home",
            "A beginner's guide to chess", "Coffee: light or dark roast?"]
RECIPES = ["Lemon garlic salmon", "Mushroom risotto", "Chickpea curry", "Classic pancakes", "Greek salad",
           "Beef tacos", "Tomato basil soup", "Pad thai", "Banana bread", "Shakshuka", "Veggie lasagna",
           "Miso ramen", "Apple crumble", "Falafel wraps"]
PRODUCTS = [("Wireless Mouse", "product:box-mouse", 24.99), ("Running Shoes", "product:shoe-run", 79.00),
            ("Steel Water Bottle", "product:bottle-steel", 18.50), ("Desk Lamp", "product:lamp-desk", 34.90),
            ("Leather Wallet", "product:bag-wallet", 45.00), ("Ceramic Mug", "product:mug-blue", 12.00),
            ("Smart Watch", "product:watch-smart", 149.00), ("Laptop Stand", "product:laptop-stand", 39.99),
            ("Wool Scarf", "product:shirt-scarf", 29.00), ("Bluetooth Speaker", "product:box-speaker", 59.00),
            ("Reading Chair", "product:chair-reading", 219.00), ("Backpack 20L", "product:bag-pack", 64.50),
            ("Phone Case", "product:phone-case", 14.99), ("Cotton T-Shirt", "product:shirt-tee", 16.00),
            ("Novel: The Long Tide", "product:book-tide", 11.99), ("Gift Box", "product:box-gift", 22.00)]
PHOTOS = ["Beach day", "Mountain sunrise", "Birthday cake", "City at night", "Forest walk", "Old harbour",
          "Snowy street", "Market stalls", "Lake cabin", "Road trip", "Garden flowers", "Museum hall"]
APPS = ["Calendar", "Camera", "Clock", "Maps", "Music", "Notes", "Photos", "Weather", "Wallet", "Files",
        "Podcasts", "Translate", "Fitness", "Recorder", "Calculator", "Contacts"]

SETTINGS = ["Wi-Fi", "Bluetooth", "Airplane mode", "Dark theme", "Auto-update apps", "Location",
            "Vibrate on ring", "Data saver", "Autoplay videos", "Show previews", "Sync contacts",
            "Do not disturb", "Battery saver", "NFC", "Auto-rotate screen", "Hotspot", "Show battery percentage",
            "Read receipts", "Two-step verification", "Background refresh", "Email notifications",
            "Push notifications", "Save login info", "High quality uploads", "Offline mode"]
CHECKS = ["Remember me", "I agree to the terms", "Send me the newsletter", "Keep me signed in",
          "Use as default address", "Gift wrap this order", "Include attachments", "Show password",
          "Notify me of replies", "Make this public"]
FIELDS = [("Email", "email"), ("Password", "password"), ("Full name", "name"), ("Phone number", "phone"),
          ("City", "city"), ("Promo code", "promo"), ("Username", "username"), ("Street address", "street"),
          ("Postcode", "postcode"), ("Message", "message"), ("Title", "title"), ("Card number", "card")]
FIELD_VALUES = {"email": ["sam.lee@example.com", "nora@mail.net", "kenji.s@example.org"],
                "password": ["Sunflower42", "blue-River7", "Maple2024"],
                "name": ["Sam Lee", "Nora Larsen", "Omar Haddad"], "phone": ["5550142", "07700900123"],
                "city": ["Lisbon", "Nairobi", "Osaka", "Toronto"], "promo": ["SAVE10", "WELCOME5"],
                "username": ["samlee", "nora_l", "kenji88"], "street": ["12 Harbour Street", "7 Elm Road"],
                "postcode": ["90210", "SW1A 1AA", "10115"], "message": ["See you soon", "Thanks a lot"],
                "title": ["Weekly plan", "Shopping list"], "card": ["4242424242424242"]}
BUTTONS = [("Sign in", "signed in"), ("Create account", "created the account"), ("Save", "saved"),
           ("Send", "sent the form"), ("Continue", "continued"), ("Submit", "submitted the form"),
           ("Apply", "applied"), ("Confirm", "confirmed"), ("Subscribe", "subscribed"), ("Book now", "booked")]
TAB_SETS = [["All", "Unread", "Flagged"], ["Songs", "Albums", "Artists", "Playlists"], ["Day", "Week", "Month"],
            ["Photos", "Albums", "Shared"], ["Overview", "Reviews", "Details"], ["Recent", "Popular", "Saved"],
            ["Chats", "Status", "Calls"], ["Inbox", "Sent", "Drafts", "Spam"]]
CHIP_SETS = [["Nearby", "Open now", "Top rated", "Cheap"], ["Vegetarian", "Quick", "Desserts", "Healthy"],
             ["Any time", "Past week", "Past month"], ["New", "Used", "Free shipping"],
             ["Rock", "Jazz", "Pop", "Classical"], ["Beginner", "Intermediate", "Advanced"]]
NAV_SETS = [[("home", "Home"), ("search", "Search"), ("library_music", "Library"), ("person", "Profile")],
            [("explore", "Explore"), ("bookmark_border", "Saved"), ("notifications_none", "Updates")],
            [("home", "Home"), ("shopping_cart", "Cart"), ("favorite_border", "Favourites"), ("person", "Account")],
            [("map", "Map"), ("directions", "Directions"), ("star_border", "Saved"), ("settings", "Settings")],
            [("chat", "Chats"), ("call", "Calls"), ("group", "People"), ("settings", "Settings")],
            [("today", "Today"), ("fitness_center", "Workouts"), ("insights", "Progress"), ("person", "Me")]]
MENU_OPTIONS = [("Share", "share"), ("Report", "report"), ("Copy link", "copy"), ("Mute", "mute"),
                ("Block", "block"), ("Rename", "rename"), ("Move to folder", "move"), ("Print", "print"),
                ("Add to favourites", "favourite"), ("Download", "download")]

# Icon buttons without text: (icon, content description, what the user asks for).
ACTIONS = [("search", "Search", "Open search"), ("share", "Share", "Share this page"),
           ("filter_list", "Filter", "Open the filters"), ("sort", "Sort", "Change the sort order"),
           ("refresh", "Refresh", "Reload the page"), ("delete", "Delete", "Delete this"),
           ("edit", "Edit", "Start editing"), ("favorite_border", "Favourite", "Add this to your favourites"),
           ("notifications_none", "Notifications", "Check your notifications"),
           ("shopping_cart", "Cart", "Open the shopping cart"), ("settings", "Settings", "Open the settings"),
           ("help_outline", "Help", "Get help"), ("info_outline", "Info", "Show more information"),
           ("bookmark_border", "Bookmark", "Bookmark this page"), ("qr_code_scanner", "Scan", "Scan a QR code"),
           ("mic", "Voice search", "Search by voice"), ("camera_alt", "Camera", "Take a photo"),
           ("call", "Call", "Make a phone call"), ("videocam", "Video call", "Start a video call"),
           ("print", "Print", "Print this page"), ("download", "Download", "Download this"),
           ("cast", "Cast", "Cast to your TV"), ("attach_file", "Attach", "Attach a file"),
           ("calendar_today", "Calendar", "Open the calendar"), ("place", "Location", "Show the location"),
           ("translate", "Translate", "Translate this page"), ("mail_outline", "Email", "Write an email"),
           ("archive", "Archive", "Archive this"), ("lock_outline", "Lock", "Lock this")]
MEDIA = [("skip_previous", "Previous", "Go back to the previous track"), ("play_arrow", "Play", "Start playing"),
         ("skip_next", "Next", "Skip to the next track"), ("shuffle", "Shuffle", "Turn on shuffle"),
         ("repeat", "Repeat", "Repeat the playlist"), ("favorite_border", "Like", "Like this track"),
         ("queue_music", "Queue", "Show the play queue")]
FABS = [("add", "Add", "Add a new item"), ("edit", "Compose", "Write something new"),
        ("photo_camera", "Camera", "Take a new photo"), ("navigation", "Start", "Start navigation"),
        ("chat", "New chat", "Start a new chat"), ("person_add", "Add contact", "Add a new contact")]
TITLES = ["Inbox", "Library", "Nearby", "Files", "Music", "Photos", "Shop", "Recipes", "Reading list",
          "Contacts", "Settings", "Account", "Sign in", "Checkout", "Notifications", "Downloads", "Explore",
          "Trips", "Wallet", "Podcasts"]
COLORS = ["#1A73E8", "#D81B60", "#00897B", "#F4511E", "#6D4C41", "#3949AB", "#7CB342", "#8E24AA",
          "#0097A7", "#C0CA33", "#546E7A", "#E53935", "#FB8C00", "#5E35B1", "#43A047", "#00ACC1"]
ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"]

LIST_TITLES = {"mail": ("Inbox", "Mail", "Primary"), "contact": ("Contacts", "People", "Favourites"),
               "song": ("Music", "Library", "Playlist", "Liked songs"), "file": ("Files", "Downloads", "Documents"),
               "place": ("Nearby", "Places", "Explore"), "article": ("Reading list", "News", "For you", "Library"),
               "recipe": ("Recipes", "Cookbook", "Dinner ideas")}
GRID_TITLES = {"product": ("Shop", "Deals", "Store", "New arrivals"), "photo": ("Photos", "Gallery", "Albums"),
               "app": ("Apps", "Home", "All apps")}
HEADLINES = ["Welcome back", "Your weekly summary", "Good morning", "Recommended for you", "New this week",
             "Up to 40% off today", "Picked for you", "Your activity", "Popular right now", "Getting started"]
