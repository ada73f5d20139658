"""The tread stage's named steps, called one by one, on images whose answer is known by construction."""

import numpy as np
import pytest

from core.errors import TreadexError
from core.tread.corrections import Stroke
from core.tread.image import image_to_grey
from core.tread.pipeline import (
    analyse_tread_image,
    correct_contact,
    describe_grooves,
    find_contact,
    lay_out_band,
    make_pattern,
    prepare_image,
    to_element_grid,
)

from .test_pipeline import ribs_image

PIXEL = (0.5e-3, 0.5e-3)  # ribs_image: 100 x 80 px over 50 x 40 mm


def test_the_steps_in_order_are_the_pipeline():
    image = prepare_image(image_to_grey(ribs_image())).image
    found = correct_contact(find_contact(image, PIXEL), PIXEL, ())
    regions = describe_grooves(found, PIXEL)
    band = lay_out_band(image.shape, PIXEL, (1e-3, 1e-3))
    T, IT, size = to_element_grid(regions.pixel_t(), found.contact, PIXEL, band)
    by_hand = make_pattern(T, IT, size, band.layout, regions)
    whole = analyse_tread_image(image_to_grey(ribs_image()), width=40e-3).pattern
    assert np.array_equal(by_hand.T, whole.T) and np.array_equal(by_hand.IT, whole.IT)
    assert by_hand.annotations == whole.annotations and by_hand.pitch_lengths == whole.pitch_lengths


def test_contact_of_two_5_mm_grooves_and_their_regions():
    found = find_contact(image_to_grey(ribs_image()), PIXEL)
    assert found.method == "otsu" and found.contact.mean() == pytest.approx(0.75)
    regions = describe_grooves(found, PIXEL)
    assert [round(r.width_m * 1e3, 6) for r in regions.regions] == [5.0, 5.0]


def test_a_depth_map_carries_its_levels_and_refuses_strokes():
    heights = np.ones((40, 40))
    heights[:, 10:20] = 0.5  # a rib at half the tread depth
    image = image_to_grey(np.rint(heights * 65535).astype(np.uint16))
    found = find_contact(image, PIXEL, depth_map=True)
    assert found.method == "depth-map" and set(np.unique(found.level_codes)) == {10, 20}
    assert [r.rib_height_ratio for r in describe_grooves(found, PIXEL).regions] == [0.5]
    with pytest.raises(TreadexError, match="^strokes: brush corrections apply to image mode"):
        correct_contact(found, PIXEL, (Stroke("paint", 1e-3, ((1e-3, 1e-3),)),))


def test_a_stroke_that_erases_all_contact_is_refused():
    found = find_contact(image_to_grey(ribs_image()), PIXEL)
    everything = Stroke("erase", 0.2, ((25e-3, 20e-3),))
    with pytest.raises(TreadexError, match=r"^image: ribs has no contacting area at all \(threshold 0.5\)$"):
        correct_contact(found, PIXEL, (everything,), "ribs")


def test_the_band_is_the_image_or_laid_out_around_the_circumference():
    alone = lay_out_band((100, 80), PIXEL, (1e-3, 1e-3))
    assert alone.row_weights is None and alone.layout.circumference_m == pytest.approx(50e-3)
    around = lay_out_band((100, 80), PIXEL, (1e-3, 1e-3), circumference=0.2)
    assert around.layout.sequence == "MMMM" and around.row_weights.shape == (200, 100)
    assert around.element_size == pytest.approx((1e-3, 1e-3))
