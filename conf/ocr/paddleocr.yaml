# PaddleOCR itself: needs network access once to fetch its models.
defaults:
  - /schema/ocr/paddleocr@_here_
