# Lines top to bottom, each left to right.
name: rows
nest_ioa: 0.8
