# Leaves icons unlabelled.
name: none
