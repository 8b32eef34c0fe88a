# PP-OCR on onnxruntime, offline. det_side: longer side of the picture text detection sees
# (640 keeps accuracy on 1080x2340 screens at a third of the cost of 1280); threads 0 = all cores.
defaults:
  - /schema/ocr/rapidocr@_here_
