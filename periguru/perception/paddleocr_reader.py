"""OCR `paddleocr`: PaddleOCR itself, for users who can fetch its models once (it downloads them
at first use, so offline it stops with a clear message; `rapidocr` runs the same models offline)."""

from __future__ import annotations

import numpy as np

from .. import hookimpl
from ..elements import Element
from ..errors import PeriguruError, PluginError
from .ocr_boxes import text_element
from .text_boxes import text_elements

OFFLINE_ADVICE = (
    "PaddleOCR downloads its models on first use and could not: run it once with network "
    "access (the models are then cached), or use ocr=rapidocr, which ships the same "
    "PP-OCR models and runs offline"
)


class PaddleOcrReader:
    def __init__(self, language: str = "en", text_score: float = 0.5, line_gap: float = 0.6, paragraphs: bool = True):
        try:
            from paddleocr import PaddleOCR
        except ImportError:
            raise PluginError(
                "ocr 'paddleocr' needs PaddleOCR, which is not installed: "
                "pip install paddleocr paddlepaddle (about 1.4 GB), or use ocr=rapidocr"
            ) from None
        try:
            self.engine = PaddleOCR(lang=language, use_textline_orientation=False)
        except Exception as exc:  # its download errors come in many types
            raise PluginError(f"ocr 'paddleocr' could not start: {exc}. {OFFLINE_ADVICE}") from None
        self.text_score, self.line_gap, self.paragraphs = text_score, line_gap, paragraphs

    def read(self, image: np.ndarray) -> list[Element]:
        try:
            pages = self.engine.predict(np.ascontiguousarray(image[:, :, ::-1]))
        except Exception as exc:
            raise PeriguruError(f"ocr 'paddleocr' failed: {exc}") from None
        words = []
        for page in pages or []:
            for points, text, score in zip(
                page.get("rec_polys", []), page.get("rec_texts", []), page.get("rec_scores", [])
            ):
                word = text_element(points, text, score, "paddleocr") if score >= self.text_score else None
                if word is not None:
                    words.append(word)
        return text_elements(image, words, self.line_gap, self.paragraphs)


@hookimpl
def register_ocrs(register):
    register("paddleocr", PaddleOcrReader)
