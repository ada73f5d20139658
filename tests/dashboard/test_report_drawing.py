"""The HTML report of a design whose tread is a CAD drawing shows T with the drawing's outlines over it, by role."""

import holoviews as hv
import numpy as np
import panel as pn
import pytest
from bokeh.models import GlyphRenderer, MultiLine

from core.design import Design, TreadDesign
from core.simulation import simulate
from core.tread.cad import drawing_metadata
from dashboard import plots
from dashboard.report import build_report, report_html

TITLE = "Tread drawing: T per element and the outlines (contact green, void blue, rib orange)"


@pytest.fixture(scope="module")
def simulation():
    meta = drawing_metadata("block-tiebar-pitch")  # contact, void and a tie-bar (rib:0.6)
    with open(meta["path"], "rb") as file:
        tread = TreadDesign.from_drawing("block-tiebar-pitch.dxf", file.read(), element_size=2e-3, band="tire_size",
                                         tire_size="205/55R16")
    return simulate(Design(tread=tread), warn=False)


def _tread_overlay(layout):
    """The report's tread figure: the first HoloViews pane after the Tread heading."""
    panes = list(layout)
    heading = next(i for i, p in enumerate(panes) if isinstance(p, pn.pane.HTML) and p.object == "<h2>Tread</h2>")
    return panes[heading + 1].object


def test_the_report_draws_the_outlines_of_every_pitch_over_t(simulation):
    band = simulation.tread.drawing
    rings = band.outline_rings()
    assert {role for role, _ in rings} == {"contact", "void", "rib:0.6"}
    assert len(rings) % simulation.tread.pattern.pitch_count == 0  # each drawn ring once per pitch
    overlay = _tread_overlay(build_report(simulation))
    assert overlay.opts.get().kwargs["title"] == TITLE  # static: no "tap a groove"
    path = next(layer for layer in overlay if isinstance(layer, hv.Path))
    assert len(path.data) == len(rings)
    for drawn, (role, points) in zip(path.data, rings, strict=True):  # in mm, across and along the band
        assert drawn["role"] == role.split(":")[0]
        np.testing.assert_allclose(drawn["across"], points[:, 1] * 1e3, rtol=1e-12)
        np.testing.assert_allclose(drawn["along"], points[:, 0] * 1e3, rtol=1e-12)
    # as Bokeh draws it: one line per ring, each in its role's colour
    figure = hv.render(overlay)
    lines = [r for r in figure.renderers if isinstance(r, GlyphRenderer) and isinstance(r.glyph, MultiLine)]
    assert len(lines) == 1
    source = lines[0].data_source.data
    assert len(source["xs"]) == len(rings)
    colours = {column for column in source if column not in ("xs", "ys", "role")}
    assert colours, f"no colour column among {sorted(source)}"
    shown = {c for column in colours for c in source[column]}
    assert shown == {plots.ROLE_COLOURS[role] for role in ("contact", "void", "rib")}


def test_the_report_file_embeds_the_outline_figure(simulation):
    text = report_html(simulation)
    assert TITLE in text and "MultiLine" in text
    assert "block-tiebar-pitch.dxf" in text  # the drawing the tread comes from
