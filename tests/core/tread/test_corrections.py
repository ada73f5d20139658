"""Brush strokes: rasterised against a per-pixel oracle, applied in order, kept in the design, reproduced."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.design import Design, TreadDesign
from core.errors import TreadexError
from core.simulation import build_tread
from core.tread.corrections import Stroke, apply_strokes, parse_strokes, stroke_mask
from core.tread.image import image_to_grey
from core.tread.pipeline import analyse_tread_image

PX = (0.5e-3, 0.25e-3)


def oracle_mask(shape, pixel_size, stroke):
    """Each pixel centre's distance to each segment, one by one."""
    dx, dy = pixel_size
    mask = np.zeros(shape, dtype=bool)
    points = [np.array(p, dtype=float) for p in stroke.points]
    segments = list(zip(points[:-1], points[1:])) or [(points[0], points[0])]
    for r in range(shape[0]):
        for c in range(shape[1]):
            p = np.array([(r + 0.5) * dx, (c + 0.5) * dy])
            for a, b in segments:
                d = b - a
                t = 0.0 if d @ d <= 1e-24 else min(max(float((p - a) @ d / (d @ d)), 0.0), 1.0)
                if np.sum((p - a - t * d) ** 2) <= (stroke.width / 2) ** 2:
                    mask[r, c] = True
    return mask


point = st.tuples(st.floats(-2e-3, 22e-3), st.floats(-2e-3, 12e-3))


@settings(max_examples=30, deadline=None)
@given(st.lists(point, min_size=1, max_size=5), st.floats(0.2e-3, 4e-3))
def test_stroke_mask_matches_the_oracle(points, width):
    stroke = Stroke("paint", width, tuple(points))
    fast, slow = stroke_mask((40, 40), PX, stroke), oracle_mask((40, 40), PX, stroke)
    # centres exactly on the brush's edge may round either way
    assert (fast != slow).sum() <= max(2, slow.sum() // 50)


def test_paint_and_erase_in_order():
    contact = np.ones((20, 20), dtype=bool)
    erase = Stroke("erase", 2e-3, ((5e-3, 0.0), (5e-3, 5e-3)))
    paint = Stroke("paint", 1e-3, ((5e-3, 1e-3), (5e-3, 2e-3)))
    once = apply_strokes(contact, (0.5e-3, 0.25e-3), (erase,))
    both = apply_strokes(contact, (0.5e-3, 0.25e-3), (erase, paint))
    assert contact.all()  # the input is not changed
    assert (~once).sum() > (~both).sum() > 0
    assert both[10, 5] and not both[10, 0]  # painted back inside, still erased at the start


def test_stroke_outside_the_image_is_refused():
    with pytest.raises(TreadexError, match=r"strokes\[0\]: the erase stroke from \(50, 50\) mm covers no pixel"):
        apply_strokes(np.ones((10, 10), dtype=bool), (1e-3, 1e-3), (Stroke("erase", 1e-3, ((0.05, 0.05),)),))


@pytest.mark.parametrize(("record", "message"), [
    ({"mode": "paint", "width": -1e-3, "points": [[0, 0]]}, r"strokes\[0\].width: must be > 0"),
    ({"mode": "paint", "width": 1e-3, "points": []}, "non-empty list"),
    ({"mode": "paint", "width": 1e-3, "points": [[0, "a"]]}, "expected a finite number"),
    ({"mode": "paint", "width": 1e-3}, "needs exactly"),
    ({"mode": "paint", "width": 1e-3, "points": [[0, 0]], "size": 2}, "got 'size'"),
])
def test_bad_strokes(record, message):
    with pytest.raises(TreadexError, match=message):
        parse_strokes([record])


def ribs():
    image = np.full((80, 120), 255, dtype=np.uint8)
    image[:, 30:40] = 0
    image[:, 80:90] = 0
    return image


def test_a_stroke_closes_a_groove_in_the_pipeline():
    # paint over the first groove: its pixels become contact before T, IT and the regions
    stroke = {"mode": "paint", "width": 6e-3, "points": [[0.0, 8.75e-3], [40e-3, 8.75e-3]]}
    plain = analyse_tread_image(image_to_grey(ribs()), width=30e-3)
    fixed = analyse_tread_image(image_to_grey(ribs()), width=30e-3, strokes=[stroke])
    assert len(plain.regions) == 2 and len(fixed.regions) == 1
    assert fixed.pattern.contact_ratio > plain.pattern.contact_ratio


def test_design_keeps_and_reproduces_the_strokes(tmp_path):
    import imageio.v3 as iio

    path = tmp_path / "ribs.png"
    iio.imwrite(path, ribs())
    stroke = Stroke("erase", 2e-3, ((10e-3, 2e-3), (10e-3, 6e-3)))  # two element rows
    tread = TreadDesign.from_image("ribs.png", path.read_bytes(), width=30e-3, element_size=1e-3)
    corrected = Design(tread=tread).replace("tread.strokes", (stroke,))
    loaded = Design.from_json(corrected.to_json())
    assert loaded == corrected and loaded.tread.strokes == (stroke,)
    assert loaded.key == corrected.key != Design(tread=tread).key  # a correction changes the key
    again = build_tread(loaded.tread).pattern
    assert np.array_equal(again.T, build_tread(corrected.tread).pattern.T)
    assert not np.array_equal(again.IT, build_tread(tread).pattern.IT)
