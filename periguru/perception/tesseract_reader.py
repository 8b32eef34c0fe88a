"""OCR `tesseract`: the Debian `tesseract` program (apt-get install tesseract-ocr tesseract-ocr-eng).

Called as a subprocess with TSV output, so no Python binding is needed. Slower than rapidocr
and weaker on light text over dark backgrounds; kept as an independent second opinion."""

from __future__ import annotations

import csv
import io
import shutil
import subprocess

import cv2
import numpy as np

from .. import hookimpl
from ..elements import Element
from ..errors import PeriguruError, PluginError
from ..geometry import Box
from .text_boxes import text_elements

INSTALL = "install it with: apt-get install tesseract-ocr tesseract-ocr-eng"


class TesseractReader:
    def __init__(
        self,
        binary: str = "tesseract",
        language: str = "eng",
        page_mode: int = 11,
        min_confidence: float = 50.0,
        timeout_s: float = 60.0,
        line_gap: float = 0.6,
        paragraphs: bool = True,
    ):
        path = shutil.which(binary)
        if path is None:
            raise PluginError(f"ocr 'tesseract': the program {binary!r} was not found; {INSTALL}")
        self.command = [path, "stdin", "stdout", "-l", language, "--psm", str(page_mode), "tsv"]
        self.min_confidence, self.timeout_s, self.line_gap = min_confidence, timeout_s, line_gap
        self.paragraphs = paragraphs

    def _run(self, image: np.ndarray) -> str:
        ok, png = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2GRAY))
        if not ok:
            raise PeriguruError("ocr 'tesseract': could not encode the image as PNG")
        try:
            done = subprocess.run(self.command, input=png.tobytes(), capture_output=True, timeout=self.timeout_s)
        except subprocess.TimeoutExpired:
            raise PeriguruError(f"ocr 'tesseract' took longer than {self.timeout_s:.0f} s on one image") from None
        if done.returncode != 0:
            message = done.stderr.decode(errors="replace").strip().splitlines()
            raise PeriguruError(
                f"ocr 'tesseract' failed: {message[-1] if message else 'no message'}; "
                f"is the language pack installed? {INSTALL}"
            )
        return done.stdout.decode(errors="replace")

    def read(self, image: np.ndarray) -> list[Element]:
        if image.size == 0 or min(image.shape[:2]) < 8:
            return []
        words = []
        for row in csv.DictReader(io.StringIO(self._run(image)), delimiter="\t", quoting=csv.QUOTE_NONE):
            text = (row.get("text") or "").strip()
            try:
                confidence = float(row.get("conf") or -1)
                x, y, w, h = (int(row[k]) for k in ("left", "top", "width", "height"))
            except (TypeError, ValueError):
                continue
            if not text or confidence < self.min_confidence or w <= 0 or h <= 0:
                continue
            box = Box(float(x), float(y), float(x + w), float(y + h))
            words.append(Element(0, "Text", box, text=text, score=confidence / 100, source="tesseract"))
        return text_elements(image, words, self.line_gap, self.paragraphs)


@hookimpl
def register_ocrs(register):
    register("tesseract", TesseractReader)
