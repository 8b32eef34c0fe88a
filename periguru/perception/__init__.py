"""Perception: from a screenshot to a structured `Screen` (pipeline.Perception).

Stages (plugins): uied (detector), rapidocr_reader / tesseract_reader / paddleocr_reader (ocr),
icon_labels (icon labeller `none`), dbscan_lists (clusterers), sorters (xycut, rows).
Steps between them: chrome (system bars, toolbar, tabs), keyboard, merge, text_buttons,
hierarchy and xycut. Training the learned stages is periguru.training's, scoring against ground
truth periguru.evaluation's (benchmarks/perception.py).
"""
