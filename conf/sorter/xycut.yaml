# Recursive XY-cut reading order; children nest at intersection over child >= nest_ioa.
name: xycut
nest_ioa: 0.8
