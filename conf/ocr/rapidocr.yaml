# PP-OCR on onnxruntime, offline. det_side: longer side of the picture text detection sees
# (640 keeps accuracy on 1080x2340 screens at a third of the cost of 1280); threads 0 = all cores.
name: rapidocr
det_side: 640
text_score: 0.5
box_thresh: 0.5
unclip_ratio: 1.6
threads: 0
line_gap: 0.6
paragraphs: true
cache_size: 4096
