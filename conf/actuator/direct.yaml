name: direct
snap_to_interactive: true
tap_hold_s: 0.08
long_press_s: 0.8
swipe_s: 0.4
scroll_fraction: 0.5
