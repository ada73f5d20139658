"""The Tread tab's segmentation view and brush without a browser: strokes drawn become the design's, in metres,
and the core applies them; undo and clear; the segmentation's method and quality shown."""

import holoviews as hv
import numpy as np
import pytest

from core.simulation import build_tread
from core.tread.corrections import Stroke
from dashboard.views.tread import TreadView


@pytest.fixture
def view(coarse_state):
    return TreadView(coarse_state)


def _draw(view, mode, width_mm, *paths):
    """Ink drawn with the freehand tool, as Bokeh reports it: display coordinates x = across, y = along [mm]."""
    view.brush, view.brush_width = mode, width_mm
    view.draw.event(data={"xs": [list(p[0]) for p in paths], "ys": [list(p[1]) for p in paths]})


def test_an_applied_stroke_is_the_designs_in_metres_and_the_core_applies_it(view, coarse_state):
    before = coarse_state.tread_result
    _draw(view, "erase", 6.0, ((10.0, 150.0), (5.0, 5.0)))
    assert view.apply_strokes()
    [stroke] = coarse_state.design.tread.strokes
    assert stroke == Stroke(mode="erase", width=pytest.approx(6e-3), points=((0.005, 0.01), (0.005, 0.15)))
    result = coarse_state.tread_result
    expected = build_tread(coarse_state.design.tread)  # the one core path: a script gets the same T
    np.testing.assert_array_equal(result.contact, expected.contact)
    rows = int(round(0.005 / result.pixel_size[0]))
    cols = slice(int(0.02 / result.pixel_size[1]), int(0.14 / result.pixel_size[1]))
    assert not result.contact[rows, cols].any() and before.contact[rows, cols].any()  # erased along the stroke
    assert result.pattern.t_mean < before.pattern.t_mean
    assert view.drawn_strokes() == []  # the ink was taken: a fresh layer


def test_paint_then_undo_and_clear(view, coarse_state):
    first = coarse_state.tread_result.pattern.t_mean
    _draw(view, "erase", 4.0, ((20.0, 60.0), (10.0, 10.0)))
    view.apply_strokes()
    erased = coarse_state.tread_result.pattern.t_mean
    _draw(view, "paint", 4.0, ((20.0, 60.0), (10.0, 10.0)))
    view.apply_strokes()
    assert [s.mode for s in coarse_state.design.tread.strokes] == ["erase", "paint"]
    assert coarse_state.tread_result.pattern.t_mean > erased  # painted back
    assert view.undo_stroke()
    assert coarse_state.tread_result.pattern.t_mean == pytest.approx(erased, rel=1e-12)
    assert view.clear_strokes()
    assert coarse_state.design.tread.strokes == () and coarse_state.tread_result.pattern.t_mean == first
    assert not view.undo_stroke() and coarse_state.messages[-1] == "brush: the tread has no strokes to undo"


def test_nothing_drawn_is_refused_aloud(view, coarse_state):
    design = coarse_state.design
    assert not view.apply_strokes()
    assert coarse_state.messages[-1] == "brush: draw on the tread image first (choose paint or erase)"
    assert coarse_state.design is design


def test_a_stroke_off_the_image_is_refused_and_the_design_kept(view, coarse_state):
    design = coarse_state.design
    _draw(view, "paint", 2.0, ((500.0, 600.0), (900.0, 950.0)))
    assert not view.apply_strokes()
    assert coarse_state.messages[-1] == ("strokes[0]: the paint stroke from (900, 500) mm covers no pixel of the "
                                         "image (30 x 160 mm)")
    assert coarse_state.design is design and coarse_state.design.tread.strokes == ()


def test_the_image_shows_the_segmentation_and_the_strokes(view, coarse_state):
    result = coarse_state.tread_result
    overlay = view._image(result, None, "SI", "image", coarse_state.design)
    base = overlay.get(0)
    assert "segmentation (otsu, quality" in hv.Store.lookup_options("bokeh", overlay, "plot").kwargs["title"]
    np.testing.assert_allclose(base.dimension_values(2, flat=False)[::-1], result.grey / 255.0, atol=1e-6)
    t_only = view._image(result, None, "SI", "T", coarse_state.design)
    np.testing.assert_allclose(t_only.get(0).dimension_values(2, flat=False)[::-1], result.pixel_t, atol=1e-6)
    _draw(view, "paint", 2.0, ((30.0, 40.0), (12.0, 12.0)))
    view.apply_strokes()
    paths = [e for e in view._image(coarse_state.tread_result, None, "SI", "image", coarse_state.design)
             if isinstance(e, hv.Path)]
    paint = [p for p in paths if p.label == "paint"][0]
    np.testing.assert_allclose(paint.split()[0].array(), [[30.0, 12.0], [40.0, 12.0]])
    assert "1 brush stroke" in view._summary(coarse_state.tread_result, coarse_state.design, "SI")


def test_the_segmentation_method_is_a_design_setting(coarse_state):
    coarse_state.tread.method = "ridge"
    assert coarse_state.design.tread.method == "ridge" and coarse_state.tread_result.method == "ridge"
    coarse_state.tread.method = "auto"
    assert coarse_state.tread_result.method in ("otsu", "local", "ridge")
    coarse_state.tread.deskew = True
    assert coarse_state.design.tread.deskew and coarse_state.tread_result.rotation_deg == pytest.approx(0, abs=0.5)
