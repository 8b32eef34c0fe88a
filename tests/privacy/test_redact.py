"""What is masked before a prompt leaves, and what is left alone."""

import numpy as np
import pytest

from periguru.elements import Element
from periguru.geometry import Box
from periguru.privacy.redact import blur_boxes, find_private, redact_text


@pytest.mark.parametrize(
    "text, kind",
    [
        ("Card 4111 1111 1111 1111 expires 09/27", "card"),
        ("card no. 5500-0000-0000-0004", "card"),
        ("IBAN DE89 3704 0044 0532 0130 00", "iban"),
        ("to GB82WEST12345698765432 today", "iban"),
        ("write to anna.smith+news@example.co.uk", "email"),
        ("Call +1 888 555 0100 now", "phone"),
        ("Grandma (020) 7946 0958", "phone"),
        ("ring 0049 30 1234567", "phone"),
        ("Your verification code is 482913", "code"),
        ("482913 is your login code", "code"),
        ("OTP: 5521", "code"),
        ("Use code 123-456 to sign in", "code"),
    ],
)
def test_private_text_is_found(text, kind):
    assert [f.kind for f in find_private(text)] == [kind], text


@pytest.mark.parametrize(
    "text",
    [
        "Meeting at 14:30 on 2024-05-01",
        "Price $1,299.00, 3 items",
        "Chapter 12, page 3456",  # a number without a code word
        "Tap [12] then [13]",
        "4111 1111 1111 1112",  # fails the Luhn check
        "DE89 3704 0044 0532 0130 01",  # fails the IBAN check
        "Wi-Fi Bluetooth Display 100%",
    ],
)
def test_ordinary_text_is_left_alone(text):
    assert find_private(text) == [] and redact_text(text)[0] == text


def test_redaction_masks_each_kind_in_place():
    text = "Pay 4111 1111 1111 1111 to DE89370400440532013000, tell bob@mail.com or +44 20 7946 0958; code 9921"
    masked, findings = redact_text(text)
    assert masked == "Pay [card number] to [IBAN], tell [e-mail] or [phone number]; code [code]"
    assert len(findings) == 5


def test_blurring_changes_the_box_and_nothing_else():
    rng = np.random.default_rng(0)
    image = rng.integers(0, 255, (400, 200, 3), dtype=np.uint8)
    box = Element(1, "Text", Box(20, 100, 180, 140), text="4111 1111 1111 1111").box
    out = blur_boxes(image, [box])
    inside = (slice(100, 140), slice(20, 180))
    assert np.abs(out[inside].astype(int) - image[inside]).mean() > 30
    untouched = np.ones(image.shape[:2], bool)
    untouched[97:143, 17:183] = False
    assert np.array_equal(out[untouched], image[untouched])
