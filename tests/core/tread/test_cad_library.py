"""The library's drawings: their role areas equal the truth from their shapes, and the generator rebuilds them."""

import json

import numpy as np
import pytest

from core.tread.cad.drawing import analyse_tread_drawing, read_drawing
from core.tread.cad.library import drawing_metadata, drawings_dir, list_drawings
from core.tread.cad.outlines import pitch_outlines
from patterns.drawings import DRAWINGS, generate_drawings


def test_the_library_holds_a_dxf_and_an_svg():
    assert sorted(drawing_metadata(name)["drawing"].rsplit(".", 1)[1] for name in list_drawings()) == ["dxf", "svg"]


@pytest.mark.parametrize("name", sorted(DRAWINGS))
def test_role_areas_are_the_truth(name):
    meta = drawing_metadata(name)
    areas = pitch_outlines(read_drawing(meta["path"])).role_areas()
    assert set(areas) == set(meta["role_areas_mm2"])
    for role, truth in meta["role_areas_mm2"].items():
        # rectangles and polygons exactly; the round holes within their chords (1e-3 of the area)
        assert areas[role] * 1e6 == pytest.approx(truth, rel=1e-3, abs=1e-9), role
    pattern = analyse_tread_drawing(meta["path"], element_size=1e-3).pattern
    assert pattern.width == pytest.approx(meta["pitch_mm"][1] * 1e-3)
    assert pattern.circumferential_length == pytest.approx(meta["pitch_mm"][0] * 1e-3)


def test_generation_is_reproducible(tmp_path):
    generate_drawings(tmp_path)
    for name in DRAWINGS:
        fresh, shipped = json.loads((tmp_path / f"{name}.json").read_text()), drawing_metadata(name)
        shipped.pop("path")
        assert fresh == shipped, name
        a = analyse_tread_drawing(tmp_path / fresh["drawing"], element_size=2e-3).pattern.T
        b = analyse_tread_drawing(drawings_dir() / fresh["drawing"], element_size=2e-3).pattern.T
        np.testing.assert_array_equal(a, b)
