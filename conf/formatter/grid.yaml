name: grid
columns: 6
