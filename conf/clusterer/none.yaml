# No list grouping.
name: none
