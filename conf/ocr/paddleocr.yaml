# PaddleOCR itself: needs network access once to fetch its models.
name: paddleocr
language: en
text_score: 0.5
line_gap: 0.6
paragraphs: true
