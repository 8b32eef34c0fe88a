# Classic CV widget detection (UIED-style), no weights. Sizes are shares of the screen width;
# min_step is the smallest colour jump (grey levels) that makes an edge.
name: uied
work_width: 540
min_step: 10
min_side: 0.006
merge_gap: 0.006
icon_max: 0.14
text_max_height: 0.07
field_max_height: 0.17
icon_pad: 0.1
