"""The simulated phone's themes that every benchmark scores on and no trainer or tuning ever sees."""

# Perception was tuned on light, dark, ocean, ocean-dark, and on the failures seen in forest, rose-dark,
# sand, grape, slate-dark-compact and sunset-dark-large; these themes were never looked at while
# tuning, and learned models never train on them.
HELD_OUT_THEMES = ("forest-dark", "rose", "sand-dark", "sunset", "grape-dark", "slate", "light-compact", "dark-large")
