# Debian's tesseract program (apt-get install tesseract-ocr tesseract-ocr-eng).
defaults:
  - /schema/ocr/tesseract@_here_
