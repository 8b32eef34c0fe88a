# Debian's tesseract program (apt-get install tesseract-ocr tesseract-ocr-eng).
name: tesseract
binary: tesseract
language: eng
page_mode: 11
min_confidence: 50.0
timeout_s: 60.0
line_gap: 0.6
paragraphs: true
