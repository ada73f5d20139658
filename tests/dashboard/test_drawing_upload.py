"""The Tread upload takes a CAD drawing (.dxf, .svg): T from its outlines, the outlines drawn over T by role,
and a bad drawing refused in a notification with the tread kept."""

import holoviews as hv
import numpy as np
import pytest

from dashboard import plots
from dashboard.state import AppState
from patterns.drawings import svg_text

SHAPES = [("rect", "TREAD", 0.0, 0.0, 30.0, 160.0), ("rect", "GROOVE", 0.0, 40.0, 30.0, 8.0),
          ("rect", "GROOVE", 0.0, 112.0, 30.0, 8.0), ("rect", "TIEBAR", 10.0, 40.0, 6.0, 8.0)]


@pytest.fixture
def state():
    messages = []
    s = AppState(notify=messages.append)
    s.messages = messages
    s.tread.element_size = 2.0
    return s


def test_an_uploaded_drawing_becomes_the_tread_with_its_outlines(state):
    data = svg_text(SHAPES, (30.0, 160.0)).encode()
    assert state.upload_tread_image("pitch.svg", data) is True
    tread = state.design.tread
    assert tread.drawing.filename == "pitch.svg" and tread.image is None and state.tread.source == "drawing"
    result = state.tread_result
    assert result.drawing is not None and result.method == "drawing"
    # the form's band: the drawn pitch repeated around a 205/55R16
    assert tread.band == "tire_size" and result.pattern.circumferential_length == pytest.approx(1.985, abs=1e-3)
    overlay = plots.tread_image(result, "SI")
    path = overlay.get(5)
    assert isinstance(path, hv.Path)
    roles = {ring["role"] for ring in path.data}
    assert roles == {"contact", "void", "rib"}
    # the outlines are drawn in millimetres over the band, as the T beneath them
    across = np.concatenate([ring["across"] for ring in path.data])
    assert across.min() == pytest.approx(0.0, abs=1e-9) and across.max() == pytest.approx(160.0, abs=1e-9)
    hv.render(overlay)  # bokeh draws it
    from dashboard.report import design_parameters
    from dashboard.views.tread import TreadView

    assert r"from file <code>pitch\.svg</code>" in TreadView(state)._summary(result, state.design, "SI")
    rows = dict((k, v) for k, v, _ in design_parameters(state.design)["tread"])
    assert rows["layers"].startswith("TREAD=contact") and "image" not in rows
    state.tread.source = "library"
    state.tread.source = "drawing"  # back to the upload
    assert state.design.tread == tread


def test_a_bad_drawing_is_a_notification_and_the_tread_stays(state):
    tread, design = state.tread_result, state.design
    bow = [("polygon", "TREAD", [(0.0, 0.0), (10.0, 10.0), (10.0, 0.0), (0.0, 10.0)])]
    assert state.upload_tread_image("bow.svg", svg_text(bow, (10.0, 10.0)).encode()) is False
    assert "self-intersecting" in state.last_error and "polygon id=tread-0" in state.last_error
    assert "/tmp" not in state.last_error and "\n" not in state.last_error
    assert state.messages and state.tread_result is tread and state.design is design
    assert state.upload_tread_image("bad.dxf", b"not a drawing") is False
    assert "bad.dxf" in state.last_error and state.design is design and state.tread.source == "library"
