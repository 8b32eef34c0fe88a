"""OCR `rapidocr`: PP-OCR models shipped inside the rapidocr wheel, run offline on onnxruntime.

Text detection runs on a copy whose longer side is `det_side` pixels (its cost grows with the
picture); recognition reads crops cut from the full-resolution image. Recognition dominates, so
crops already read (the same pixels: most of a screen survives a tap or a keyboard) are looked up
instead of read again. The models load once per process and configuration.
"""

from __future__ import annotations

import hashlib
import logging
import threading
from collections import OrderedDict

import numpy as np

from .. import hookimpl
from ..elements import Element
from ..errors import PluginError
from .ocr_boxes import text_element, upright
from .onnx_offline import polite_options, quiet_onnxruntime
from .text_boxes import text_elements

_ENGINES: dict[tuple, object] = {}
_LOCK = threading.Lock()


def rapidocr_engine(det_side: int, threads: int, box_thresh: float, unclip_ratio: float):
    """One engine per configuration per process, its detector and recogniser loaded."""
    key = (det_side, threads, box_thresh, unclip_ratio)
    with _LOCK:
        if key not in _ENGINES:
            quiet_onnxruntime()
            try:
                from rapidocr import RapidOCR
            except ImportError as exc:
                raise PluginError(f"ocr 'rapidocr' needs the rapidocr package: pip install rapidocr ({exc})") from exc
            logging.getLogger("RapidOCR").setLevel(logging.ERROR)
            engine = RapidOCR(
                params={
                    "Global.log_level": "error",
                    "Global.use_cls": False,
                    "Det.limit_type": "max",
                    "Det.limit_side_len": det_side,
                    "Det.box_thresh": box_thresh,
                    "Det.unclip_ratio": unclip_ratio,
                    # crops are padded to this width at least; 160 keeps short words cheap
                    "Rec.rec_img_shape": [3, 48, 160],
                    "EngineConfig.onnxruntime.intra_op_num_threads": threads if threads > 0 else -1,
                }
            )
            engine._load_det_model()
            engine._load_rec_model()
            for stage in (engine.text_det, engine.text_rec):
                stage.session.session = _polite_session(stage.session.session, threads)
            _ENGINES[key] = engine
        return _ENGINES[key]


def _polite_session(session, threads: int):
    """The same model, its threads told not to busy-wait."""
    return quiet_onnxruntime().InferenceSession(
        session._model_path, polite_options(threads), providers=session.get_providers()
    )


class _ReadCrops:
    """Crop pixels -> (text, score), least recently used first out."""

    def __init__(self, size: int):
        self.size, self.entries = size, OrderedDict()

    @staticmethod
    def key(crop: np.ndarray) -> bytes:
        return hashlib.blake2b(crop.tobytes(), digest_size=16, person=str(crop.shape).encode()[:16]).digest()

    def get(self, key: bytes):
        if key in self.entries:
            self.entries.move_to_end(key)
            return self.entries[key]
        return None

    def put(self, key: bytes, value) -> None:
        self.entries[key] = value
        if len(self.entries) > self.size:
            self.entries.popitem(last=False)


class RapidOcrReader:
    def __init__(
        self,
        det_side: int = 640,
        text_score: float = 0.5,
        box_thresh: float = 0.5,
        unclip_ratio: float = 1.6,
        threads: int = 0,
        line_gap: float = 0.6,
        paragraphs: bool = True,
        cache_size: int = 4096,
    ):
        if det_side < 32:
            raise PluginError(f"ocr 'rapidocr': det_side must be at least 32 px, got {det_side}")
        self.text_score, self.line_gap, self.paragraphs = text_score, line_gap, paragraphs
        self.engine = rapidocr_engine(det_side, threads, box_thresh, unclip_ratio)
        self.read_crops = _ReadCrops(max(0, cache_size))

    def _recognise(self, crops: list[np.ndarray]) -> list[tuple[str, float]]:
        from rapidocr.ch_ppocr_rec.typings import TextRecInput

        keys = [self.read_crops.key(c) for c in crops]
        results = [self.read_crops.get(k) for k in keys]
        todo = [i for i, r in enumerate(results) if r is None]
        if todo:
            out = self.engine.text_rec(TextRecInput(img=[crops[i] for i in todo]))
            for i, text, score in zip(todo, out.txts, out.scores):
                results[i] = (str(text), float(score))
                self.read_crops.put(keys[i], results[i])
        return results

    def read(self, image: np.ndarray) -> list[Element]:
        if image.size == 0 or min(image.shape[:2]) < 8:
            return []
        bgr = np.ascontiguousarray(image[:, :, ::-1])  # the models take OpenCV's BGR
        found = self.engine.text_det(bgr)
        if found.boxes is None or len(found.boxes) == 0:
            return []
        boxes = [box for box in found.boxes if upright(box)]  # slanted lines belong to pictures: not read
        if not boxes:
            return []
        crops = self.engine.crop_text_regions(bgr, np.asarray(boxes))
        words = [
            text_element(box, text, score, "rapidocr")
            for box, (text, score) in zip(boxes, self._recognise(crops))
            if score >= self.text_score
        ]
        return text_elements(image, [w for w in words if w is not None], self.line_gap, self.paragraphs)


@hookimpl
def register_ocrs(register):
    register("rapidocr", RapidOcrReader)
