"""Live plots: an in-place update must draw what a fresh HoloViews render of the same element draws."""

import holoviews as hv
import numpy as np
import pytest
from bokeh.events import Tap

from dashboard import plots
from dashboard.live_plot import LivePlot


def _map(values, title, clim=None, points=None, units="SI", cmap="inferno"):
    element = plots.patch_image(values, 1e-3, 2e-3, units, title, "P [kPa]", cmap=cmap, clim=clim, height=200)
    if points is not None:
        element = element * hv.Points(points).opts(color="cyan", size=9, marker="x")
    return element


def _drawn(figure):
    """What the figure draws: every renderer's data columns and colour range, and the title."""
    layers = []
    for renderer in figure.renderers:
        columns = {name: np.asarray(value[0] if name == "image" else value, float).tolist()
                   for name, value in renderer.data_source.data.items()}
        mapper = getattr(renderer.glyph, "color_mapper", None)
        layers.append((columns, None if mapper is None else (float(mapper.low), float(mapper.high))))
    return layers, figure.title.text


RNG = np.random.default_rng(7)
CASES = {
    "auto colour range": dict(clim=None),
    "fixed colour range": dict(clim=(0.0, 40.0)),
    "with probe marks": dict(points=([1.0, -2.0], [3.0, 0.5])),
}


@pytest.mark.parametrize("case", CASES)
def test_an_update_in_place_draws_what_a_fresh_render_draws(case):
    options = CASES[case]
    live = LivePlot()
    live.show(_map(RNG.random((6, 5)), "first", **options))
    figure, models = live.figure, {m.id for m in live.figure.references()}
    moved = dict(options, points=([0.5], [-1.0])) if "points" in options else options
    for values, title in ((RNG.random((6, 5)) * 30, "second"), (np.zeros((6, 5)), "flat")):
        element = _map(values, title, **moved)
        live.show(element)
        assert _drawn(live.figure) == _drawn(hv.render(element))
    assert live.figure is figure and live.redraws == 1
    assert {m.id for m in live.figure.references()} == models  # no model added or replaced: Bokeh walks nothing


@pytest.mark.parametrize("change", [dict(units="US"), dict(cmap="magma"), dict(clim=(0.0, 1.0)),
                                    dict(points=([0.0], [0.0])), dict(shape=(7, 5))])
def test_a_change_of_layout_draws_afresh(change):
    live = LivePlot()
    live.show(_map(RNG.random((6, 5)), "first"))
    first = live.figure
    shape = change.pop("shape", (6, 5))
    element = _map(RNG.random(shape), "second", **change)
    live.show(element)
    assert live.figure is not first and live.redraws == 2 and live.pane.object is live.figure
    assert _drawn(live.figure) == _drawn(hv.render(element))


def test_a_tap_on_the_figure_reaches_the_callback_in_data_coordinates_after_a_redraw():
    taps = []
    live = LivePlot(on_tap=lambda x, y: taps.append((x, y)))
    live.show(_map(RNG.random((6, 5)), "first"))
    live.show(_map(RNG.random((6, 5)), "US", units="US"))
    live.figure._trigger_event(Tap(live.figure, x=1.5, y=-2.0))
    assert taps == [(1.5, -2.0)]


# the All-NaN warning is HoloViews' own, from the range of the fresh render
@pytest.mark.filterwarnings("ignore:All-NaN slice encountered:RuntimeWarning")
def test_an_all_nan_image_updates_like_a_fresh_render():
    live = LivePlot()
    live.show(_map(RNG.random((6, 5)), "first"))
    element = _map(np.full((6, 5), np.nan), "empty")
    live.show(element)
    assert live.redraws == 1
    mapper, fresh = live.figure.renderers[0].glyph.color_mapper, hv.render(element).renderers[0].glyph.color_mapper
    assert (mapper.low, mapper.high) == (fresh.low, fresh.high)


def test_redraws_shown_together_walk_the_page_model_graph_once(model_graph_walks):
    import panel as pn
    from bokeh.document import Document
    from panel.io.state import set_curdoc

    from dashboard.live_plot import show_together

    doc = Document()
    with set_curdoc(doc):
        maps = [LivePlot(), LivePlot()]
        for live in maps:
            live.show(_map(RNG.random((6, 5)), "first"))
        pn.Row(*(live.pane for live in maps)).server_doc(doc)
        walks = model_graph_walks
        walks.clear()
        show_together(*((live, _map(RNG.random((6, 5)), "US", units="US")) for live in maps))
        assert [live.redraws for live in maps] == [2, 2] and len(walks) == 1
        walks.clear()
        show_together(*((live, _map(RNG.random((6, 5)), "US again", units="US")) for live in maps))
        assert walks == []  # in place: no walk, no freeze
        for live in maps:  # one by one, each redraw is a walk
            live.show(_map(RNG.random((6, 5)), "SI", units="SI"))
        assert len(walks) == 2
