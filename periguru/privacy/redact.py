"""Masks what looks private in text, and blurs the same on the screenshot, before a prompt leaves.

Found: card numbers (13-19 digits that pass the Luhn check), IBANs (country, check digits, passing
the ISO 7064 mod-97 check), e-mail addresses, phone numbers (7-15 digits, written as numbers are
dialled), and one-time codes (4-8 digits next to "code", "OTP", "PIN", "verification", ...).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from ..elements import Element
from ..geometry import Box

EMAIL = re.compile(r"[A-Za-z0-9._%+-]+@[A-Za-z0-9-]+(?:\.[A-Za-z0-9-]+)*\.[A-Za-z]{2,}")
IBAN = re.compile(r"\b[A-Z]{2}\d{2}(?: ?[A-Z0-9]){11,30}\b")
CARD = re.compile(r"(?<![\d-])\d(?:[ -]?\d){12,18}(?![\d-])")
PHONE = re.compile(r"(?<![\w+])(?:\+|00)?\(?\d[\d ().-]{5,}\d(?![\w])")
CODE_WORDS = r"(?:code|otp|pin|passcode|password|verification|verify|one[- ]time|security|login|2fa|token)"
CODE_AFTER = re.compile(rf"(?i)\b{CODE_WORDS}\b[^\d\n]{{0,30}}?\b(\d{{4,8}}|\d{{3}}[ -]\d{{3}})\b")
CODE_BEFORE = re.compile(
    rf"(?i)\b(\d{{4,8}}|\d{{3}}[ -]\d{{3}})\b(?=[^\d\n]{{0,20}}\b(?:is your|is the)?\s*{CODE_WORDS}\b)"
)
DATE_OR_TIME = re.compile(r"^\d{4}-\d{2}-\d{2}$|^\d{1,2}[./-]\d{1,2}[./-]\d{2,4}$")

MASKS = {"card": "[card number]", "iban": "[IBAN]", "email": "[e-mail]", "phone": "[phone number]", "code": "[code]"}


@dataclass(frozen=True)
class Finding:
    kind: str  # card, iban, email, phone, code
    start: int
    end: int


def luhn_ok(digits: str) -> bool:
    total = 0
    for i, d in enumerate(reversed(digits)):
        n = int(d) * (2 if i % 2 else 1)
        total += n - 9 if n > 9 else n
    return total % 10 == 0


def iban_ok(text: str) -> bool:
    s = text.replace(" ", "")
    if not 15 <= len(s) <= 34:
        return False
    moved = s[4:] + s[:4]
    return int("".join(str(int(c, 36)) for c in moved)) % 97 == 1


def find_private(text: str) -> list[Finding]:
    """The private-looking spans of `text`, not overlapping, in order."""
    found: list[Finding] = []

    def add(kind: str, start: int, end: int) -> None:
        if not any(f.start < end and start < f.end for f in found):
            found.append(Finding(kind, start, end))

    for m in EMAIL.finditer(text):
        add("email", m.start(), m.end())
    for m in IBAN.finditer(text):
        if iban_ok(m.group(0)):
            add("iban", m.start(), m.end())
    for m in CARD.finditer(text):
        if luhn_ok(re.sub(r"\D", "", m.group(0))):
            add("card", m.start(), m.end())
    for m in PHONE.finditer(text):
        value = m.group(0).strip(" .-")
        digits = re.sub(r"\D", "", value)
        if (
            7 <= len(digits) <= 15
            and not DATE_OR_TIME.match(value)
            and (value[0] in "+(0" or re.search(r"[ ().-]", value) or len(digits) >= 9)
        ):
            add("phone", m.start(), m.start() + len(m.group(0).rstrip(" .-")))
    for pattern in (CODE_AFTER, CODE_BEFORE):
        for m in pattern.finditer(text):
            add("code", m.start(1), m.end(1))
    return sorted(found, key=lambda f: f.start)


def redact_text(text: str) -> tuple[str, list[Finding]]:
    findings = find_private(text)
    out, last = [], 0
    for f in findings:
        out += [text[last : f.start], MASKS[f.kind]]
        last = f.end
    out.append(text[last:])
    return "".join(out), findings


def private_boxes(elements: Iterable[Element]) -> list[Box]:
    """The boxes of the elements whose own text holds something private."""
    return [e.box for e in elements if e.text and find_private(e.text)]


def blur_boxes(image: np.ndarray, boxes: Iterable[Box], scale: tuple[float, float] = (1.0, 1.0)) -> np.ndarray:
    """A copy of `image` with each box (in the screen's pixels, times `scale`) pixelated past reading."""
    import cv2

    out = image.copy()
    height, width = out.shape[:2]
    for box in boxes:
        x0, y0 = max(0, int(box.x0 * scale[0]) - 2), max(0, int(box.y0 * scale[1]) - 2)
        x1, y1 = min(width, int(np.ceil(box.x1 * scale[0])) + 2), min(height, int(np.ceil(box.y1 * scale[1])) + 2)
        if x1 - x0 < 2 or y1 - y0 < 2:
            continue
        patch = out[y0:y1, x0:x1]
        small = cv2.resize(patch, (max(1, (x1 - x0) // 16), max(1, (y1 - y0) // 16)), interpolation=cv2.INTER_AREA)
        out[y0:y1, x0:x1] = cv2.GaussianBlur(
            cv2.resize(small, (x1 - x0, y1 - y0), interpolation=cv2.INTER_LINEAR), (0, 0), 3
        )
    return out
