"""The photo-like and print-like generator: reproducible, and degraded the way it says."""

import imageio.v3 as iio
import numpy as np
import pytest

from core.tread.library import library_dir, pattern_metadata
from patterns.generate import photo_summer, print_summer
from patterns.realistic import photo_like, print_like


def bars():
    truth = np.ones((80, 120), dtype=bool)
    truth[:, 40:50] = False
    return truth


@pytest.mark.parametrize("make", [photo_like, print_like])
def test_the_seed_reproduces_the_image(make):
    one, two = make(bars(), seed=4), make(bars(), seed=4)
    assert np.array_equal(one.pixels, two.pixels)
    assert not np.array_equal(one.pixels, make(bars(), seed=5).pixels)


@pytest.mark.parametrize("make", [photo_like, print_like])
def test_margins_and_rotation_grow_the_image(make):
    straight = make(bars(), rotation_deg=0.0, margin_px=10, jpeg_quality=None)
    assert straight.pixels.shape == (100, 140) and straight.pixels.dtype == np.uint8
    turned = make(bars(), rotation_deg=4.0, margin_px=10, jpeg_quality=None)
    assert turned.pixels.shape[0] > 100 and turned.pixels.shape[1] > 140 and turned.rotation_deg == 4.0


def test_photo_light_falls_off_to_the_right():
    found = photo_like(bars(), rotation_deg=0.0, margin_px=0, noise=0.0, jpeg_quality=None)
    contact = found.pixels[:, bars()[0]].astype(float)
    assert contact[:, :10].mean() > 1.5 * contact[:, -10:].mean()


def test_photo_shadow_darkens_the_lower_third_only():
    plain = photo_like(bars(), rotation_deg=0.0, margin_px=0, noise=0.0, jpeg_quality=None, gradient=0.0,
                       vignetting=0.0).pixels.astype(float)
    shaded = photo_like(bars(), rotation_deg=0.0, margin_px=0, noise=0.0, jpeg_quality=None, gradient=0.0,
                        vignetting=0.0, shadow=0.6).pixels.astype(float)
    rows = plain.shape[0]
    top, bottom = slice(0, rows // 2), slice(rows * 5 // 6, rows)
    assert np.abs(shaded[top] - plain[top]).max() <= 1  # an 8-bit level of the logistic's tail
    np.testing.assert_allclose(shaded[bottom].mean() / plain[bottom].mean(), 0.4, atol=0.02)


def test_print_ink_is_dark_and_blotchy():
    found = print_like(bars(), rotation_deg=0.0, margin_px=0, holes=0.0, specks=0.0, paper=0.0, jpeg_quality=None,
                       blur_px=0)
    ink, paper = found.pixels[bars()].astype(float), found.pixels[~bars()].astype(float)
    assert ink.mean() < paper.mean() - 100 and ink.std() > 5 and paper.std() < 1


def test_dotted_sipes_print_ink_across_them():
    truth = np.ones((20, 60), dtype=bool)
    truth[10:12, 5:55] = False
    sipe = ~truth
    found = print_like(truth, rotation_deg=0.0, margin_px=0, holes=0.0, specks=0.0, paper=0.0, blotch=0.0,
                       jpeg_quality=None, blur_px=0, dotted=sipe)
    across = found.pixels[10, 5:55] < 128  # ink
    assert 0.3 < across.mean() < 0.7


@pytest.mark.parametrize(("name", "make"), [("photo-summer", photo_summer), ("print-summer", print_summer)])
def test_the_library_images_are_the_generators(name, make):
    pixels, meta = make()
    assert np.array_equal(iio.imread(library_dir() / f"{name}.png"), pixels)
    stored = pattern_metadata(name)
    assert stored["truth"] == meta["truth"] and stored["method"] == "auto" and stored["crop"] == "auto"
