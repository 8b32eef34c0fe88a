name: json
indent: 0
with_boxes: false
