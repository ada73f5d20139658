"""``simulation.plot`` (core.plotting → dashboard.figures): the figures are the app's tabs' figures, and work alone."""

import subprocess
import sys
from pathlib import Path

import holoviews as hv
import numpy as np
import pytest

from core.errors import TreadexError
from core.plotting import SimulationPlot
from dashboard.views import FootprintView, HistoryView, SpectraView, TreadView

ROOT = Path(__file__).resolve().parents[2]


def elements(figure):
    """The leaf elements of a figure, in order."""
    return figure.traverse(lambda element: element, [lambda e: not isinstance(e, (hv.Overlay, hv.Layout))])


def options(element):
    """The element's plot and style options as HoloViews resolves them, without the tab's zoom hook."""
    found = {}
    for group in ("plot", "style"):
        found.update(hv.Store.lookup_options("bokeh", element, group).kwargs)
    found.pop("hooks", None)
    # a Cycle and a Bokeh model (a tick formatter) compare by identity: compare their values
    return {k: comparable(v) for k, v in found.items()}


def comparable(value):
    from bokeh.model import Model

    if isinstance(value, hv.Cycle):
        return "Cycle", tuple(value.values)
    if isinstance(value, Model):
        return type(value).__name__, value.properties_with_values(include_defaults=False)
    return value


def assert_same_figure(shown, drawn):
    """Same elements, in order, with the same labels, dimensions, data and options."""
    left, right = elements(shown), elements(drawn)
    assert [type(e) for e in left] == [type(e) for e in right] and left
    for a, b in zip(left, right):
        assert (a.label, a.group) == (b.label, b.group)
        assert [d.name for d in a.dimensions()] == [d.name for d in b.dimensions()]
        assert [d.label for d in a.dimensions()] == [d.label for d in b.dimensions()]
        for dimension in a.dimensions():
            np.testing.assert_array_equal(a.dimension_values(dimension, flat=False),
                                          b.dimension_values(dimension, flat=False))
        assert options(a) == options(b)


def frame(dmap):
    """The frame a view's DynamicMap draws now."""
    return dmap[()]


@pytest.fixture(scope="module")
def state():
    from core.design import Design
    from dashboard.state import AppState

    return AppState(design=Design().replace({"tread.element_size": 4e-3, "analysis.upper_frequency": 1500.0,
                                             "analysis.probes": [[5, 6]]}))


@pytest.mark.parametrize("kind", ["amplitude", "PSD", "orders"])
def test_the_spectra_tab_draws_the_accessors_spectrum(state, kind):
    view = SpectraView(state, kind=kind)
    view.zone = "trailing"
    shown = frame(view._curves)
    assert_same_figure(shown, state.simulation.plot.spectrum("trailing", kind=kind.lower()))


def test_the_spectra_tab_draws_the_accessors_band_levels(state):
    view = SpectraView(state, kind="1/3 octave")
    view.a_weighted = True
    assert_same_figure(frame(view._bands), state.simulation.plot.third_octave("leading", weighting="A"))
    view.a_weighted = False
    assert_same_figure(frame(view._bands), state.simulation.plot.third_octave("leading", weighting="Z"))


def test_the_histories_tab_draws_the_accessors_histories(state):
    view = HistoryView(state)
    view.zones = ["leading", "probe 5,6"]
    dmap = view._layout[1].object
    assert_same_figure(frame(dmap), state.simulation.plot.histories(zones=["leading", "probe 5,6"]))


@pytest.mark.parametrize("which", ["p_avg", "cop", "moments"])
def test_the_histories_tab_draws_the_accessors_global_histories(state, which):
    view = HistoryView(state)
    dmap = view._layout[2 + ["p_avg", "cop", "moments"].index(which)].object
    assert_same_figure(frame(dmap), state.simulation.plot.global_history(which))


def test_the_footprint_tab_draws_the_accessors_maps(state):
    view = FootprintView(state)
    view.step = 7  # the maps are drawn in place (live_plot) from the elements of these functions
    assert_same_figure(view._p_map(view.run, view.units, view.step, view.fixed_colours),
                       state.simulation.plot.pressure(7))
    assert_same_figure(view._g_map(view.footprint_result, view.units), state.simulation.plot.footprint())
    assert_same_figure(view._r_map(view.run, view.units, view.step), state.simulation.plot.road(7))
    assert view.p_map.figure.title.text == options(elements(state.simulation.plot.pressure(7))[0])["title"]


def test_the_tread_tab_draws_the_accessors_tread(state):
    view = TreadView(state)
    image = view._image(state.tread_result, None, "SI", "image", state.design)
    assert_same_figure(image, state.simulation.plot.tread())
    assert_same_figure(view._grid(state.tread_result, "SI", "IT"), state.simulation.plot.pattern("IT"))


def test_figures_follow_the_designs_units(state):
    us = state.simulation.design.replace("units", "US")
    from core.simulation import simulate

    figure = simulate(us, warn=False).plot.histories(zones=["leading"])
    (curve,) = elements(figure)
    assert curve.get_dimension("force").label == "force"
    assert options(curve)["ylabel"] == "zone force [lbf]"


def test_bad_input_is_one_treadex_error(state):
    plot = state.simulation.plot
    with pytest.raises(TreadexError, match=r"^zone: 'front' is not one of leading, trailing"):
        plot.spectrum("front")
    with pytest.raises(TreadexError, match=r"^kind: expected one of amplitude, psd, orders, got 'bark'"):
        plot.spectrum(kind="bark")
    with pytest.raises(TreadexError, match=r"^zones: 'probe 1,1' is not one of"):
        plot.histories(zones=["probe 1,1"])
    with pytest.raises(TreadexError, match=r"^step: expected a time step 0\.\."):
        plot.pressure(-1)
    with pytest.raises(TreadexError, match=r"^weighting: expected 'A' or 'Z'"):
        plot.third_octave(weighting="C")


def test_a_missing_backend_is_a_treadex_error(state):
    with pytest.raises(TreadexError, match=r"^plot: the plotting backend 'no_such_backend' cannot be imported"):
        SimulationPlot(state.simulation, backend="no_such_backend").spectrum()


def test_a_plain_script_saves_a_figure(tmp_path):
    script = ("import holoviews as hv\n"
              "from core import Design, simulate\n"
              "s = simulate(Design().replace({'tread.element_size': 4e-3, 'analysis.upper_frequency': 1500.0}))\n"
              "hv.save(s.plot.spectrum('leading'), 's.html')\n")
    done = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "HOME": str(tmp_path)}, timeout=300)
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "s.html").read_text()
    assert "Amplitude spectrum of zone leading (exact lines, whole revolutions)" in page and "Bokeh" in page


def test_the_response_figures_are_the_tabs(state):
    from dashboard.views.response import dispersion_plot, spindle_plot

    response = state.simulation.response
    layout = state.simulation.plot.response()
    assert len(layout) == 5
    assert_same_figure(layout[0], dispersion_plot(response))
    assert_same_figure(state.simulation.plot.response("spindle"), spindle_plot(response))
    with pytest.raises(TreadexError, match=r"^which: expected one of dispersion, "):
        state.simulation.plot.response("noise")
