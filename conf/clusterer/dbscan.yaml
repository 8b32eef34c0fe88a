# Lists by DBSCAN over edges and sizes in shares of the screen's shorter side.
name: dbscan
eps: 0.02
min_items: 3
period_tolerance: 0.12
directions:
- vertical
- horizontal
