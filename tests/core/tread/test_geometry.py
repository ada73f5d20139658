"""Deskew and auto crop on rotated photo-like and print-like images with a known rotation and margin."""

import numpy as np
import pytest
from skimage.transform import rotate

from core.errors import TreadexError
from core.tread.geometry import auto_crop_box, check_crop, deskew, estimate_rotation
from core.tread.image import image_to_grey
from core.tread.pipeline import prepare_image

from .realistic_cases import image, truth


def grey_of(kind, rotation_deg, margin_px=20):
    found = image(kind, rotation_deg, margin_px=margin_px)
    grey = found.pixels.astype(np.float32) / 255
    return 1 - grey if kind == "print" else grey


class TestRotation:
    @pytest.mark.parametrize("kind", ["photo", "print"])
    @pytest.mark.parametrize("rotation_deg", [1.0, 2.5, 5.0, -1.5, -4.0])
    def test_rotation_within_half_a_degree(self, kind, rotation_deg):
        assert abs(estimate_rotation(grey_of(kind, rotation_deg)) - rotation_deg) <= 0.5

    def test_straight_image_needs_no_turn(self):
        contact, _ = truth()
        assert abs(estimate_rotation(contact.astype(np.float32))) <= 0.05

    def test_image_without_edges(self):
        assert estimate_rotation(np.full((30, 40), 0.5, dtype=np.float32)) == 0.0

    def test_deskew_turns_the_grooves_back_to_the_columns(self):
        grey = grey_of("photo", 4.0)
        turned, opaque = deskew(grey, np.ones(grey.shape, dtype=bool), estimate_rotation(grey))
        assert abs(estimate_rotation(turned)) <= 0.2 and opaque.all()
        assert turned.shape[0] > grey.shape[0] - 5  # grown to hold the whole image

    def test_transparent_pixels_turn_with_the_image(self):
        grey = np.ones((40, 60), dtype=np.float32)
        opaque = np.ones(grey.shape, dtype=bool)
        opaque[:, :10] = False
        turned, seen = deskew(grey, opaque, 3.0)
        assert seen.shape == turned.shape and 0.1 < 1 - seen.mean() < 0.25


class TestCrop:
    @pytest.mark.parametrize("kind", ["photo", "print"])
    def test_box_is_the_tread_band(self, kind):
        box = auto_crop_box(grey_of(kind, 0.0, margin_px=20))
        rows, cols = truth()[0].shape
        assert np.abs(np.subtract(box, (20, 20 + rows, 20, 20 + cols))).max() <= 2

    def test_tread_to_the_edges_keeps_the_image(self):
        contact, _ = truth()
        assert auto_crop_box(contact.astype(np.float32)) == (0, contact.shape[0], 0, contact.shape[1])

    def test_prepare_reports_rotation_and_box(self):
        found = image("print", 3.0)
        prepared = prepare_image(image_to_grey(found.pixels), invert=True, deskew=True, crop="auto")
        assert abs(prepared.rotation_deg - 3.0) <= 0.5
        r0, r1, c0, c1 = prepared.crop_box
        assert prepared.image.shape == (r1 - r0, c1 - c0)
        assert abs((c1 - c0) - truth()[0].shape[1]) <= 6

    def test_unknown_crop(self):
        with pytest.raises(TreadexError, match="crop: 'tight' is not one of none, auto"):
            check_crop("tight")


def test_rotation_sign_follows_skimage():
    bars = np.tile(np.repeat([1.0, 0.0, 1.0], 12), (300, 4)).astype(np.float32)
    assert estimate_rotation(rotate(bars, 2.0, order=1, mode="edge")) == pytest.approx(2.0, abs=0.3)
    assert estimate_rotation(rotate(bars, -2.0, order=1, mode="edge")) == pytest.approx(-2.0, abs=0.3)
