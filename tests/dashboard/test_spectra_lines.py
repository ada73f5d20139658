"""The Spectra tab draws a periodic record as lines at the orders, and its axes read numbers as people write them."""

import json
import shutil
import subprocess

import holoviews as hv
import numpy as np
import pytest

from core import Design
from dashboard import plots
from dashboard.state import AppState
from dashboard.views import SpectraView


@pytest.fixture(scope="module")
def whole():
    return AppState(design=Design().replace("tread.element_size", 2e-3))


@pytest.fixture(scope="module")
def partial():
    return AppState(design=Design().replace({"tread.element_size": 2e-3, "operating.revolutions": 0.5}))


@pytest.mark.parametrize(("value", "unit", "text"), [
    (11110.1, "Hz", "11.1 kHz"), (1000.0, "Hz", "1 kHz"), (738.81, "Hz", "739 Hz"), (100.0, "Hz", "100 Hz"),
    (0.05, "N", "0.05 N"), (2.5e6, "Pa", "2.5 MPa"), (30.0, "", "30"), (1500.0, "", "1.5k"), (0.0, "Hz", "0 Hz"),
])
def test_a_number_reads_as_people_write_it(value, unit, text):
    assert plots.readable_number(value, unit) == text


@pytest.mark.skipif(shutil.which("node") is None, reason="the browser's formatter is checked with Node.js")
def test_the_browsers_tick_formatter_writes_what_its_python_twin_writes():
    values = [0.0, 0.001234, 0.05, 1.0, 30.0, 100.0, 738.81, 999.4, 1000.0, 1500.0, 11110.1, 2.5e6, 3e9]
    for unit in ("Hz", ""):
        body = plots.READABLE_TICK_JS.replace("UNIT", json.dumps(unit))
        script = f"const f = (tick) => {{{body}}};\nconsole.log(JSON.stringify({json.dumps(values)}.map(f)));"
        done = subprocess.run(["node", "-e", script], capture_output=True, text=True, check=True, timeout=60)
        assert json.loads(done.stdout) == [plots.readable_number(v, unit) for v in values]


def test_a_line_spectrum_is_a_stem_at_each_line():
    frequency = np.arange(6) * 10.0
    values = np.array([0.0, 2.0, 0.0, 1e-9, 0.5, 3.0])
    overlay = plots.line_spectrum_plot(frequency, values, "amplitude [N]", "lines", {"Nyquist": [50.0]})
    stems = overlay.get(0)
    x, y = stems.dimension_values(0), stems.dimension_values(1)
    drawn = values > plots.STEM_FLOOR * values.max()  # on a log axis: from 1e-6 of the largest line up
    np.testing.assert_array_equal(x[0::3], frequency[drawn])
    np.testing.assert_array_equal(x[1::3], x[0::3])
    np.testing.assert_array_equal(y[1::3], values[drawn])
    assert np.all(y[0::3] == plots.STEM_FLOOR * 3.0) and np.isnan(x[2::3]).all() and np.isnan(y[2::3]).all()
    linear = plots.line_spectrum_plot(frequency, values, "amplitude [N]", "lines", {}, logy=False).get(0)
    assert np.all(linear.dimension_values(1)[0::3] == 0.0) and linear.dimension_values(0)[0::3].size == 5


def _figure(element):
    return hv.renderer("bokeh").get_plot(element).state


@pytest.mark.parametrize("kind", ["amplitude", "orders"])
def test_a_run_of_whole_revolutions_is_drawn_as_its_exact_lines(whole, kind):
    from bokeh.models import CustomJSTickFormatter

    view = SpectraView(whole)
    element = view._spectrum_element(whole.run, "SI", "leading", kind, "hann")  # the window does not apply
    title = hv.Store.lookup_options("bokeh", element.get(0), "plot").kwargs["title"]
    assert title.endswith("(exact lines, whole revolutions)")
    stems = element.get(0)
    spectrum = whole.run.spectrum("leading")
    axis = spectrum.frequency if kind == "amplitude" else spectrum.frequency / whole.run.kinematics.rotation_frequency
    top = 1 + np.argmax(spectrum.values[1:])
    heights = stems.dimension_values(1)[1::3]
    assert heights.max() == spectrum.values[top]  # the Fourier amplitude of the strongest line
    assert stems.dimension_values(0)[1::3][np.argmax(heights)] == axis[top]
    figure = _figure(element)
    assert isinstance(figure.xaxis[0].formatter, CustomJSTickFormatter)
    assert isinstance(figure.yaxis[0].formatter, CustomJSTickFormatter)


def test_a_partial_revolution_is_drawn_as_today_titled_with_its_window(partial):
    view = SpectraView(partial)
    for window in ("hann", "flattop"):
        element = view._spectrum_element(partial.run, "SI", "leading", "amplitude", window)
        title = hv.Store.lookup_options("bokeh", element.get(0), "plot").kwargs["title"]
        assert title == f"Amplitude spectrum of zone leading ({window} window)"
        curve = element.get(0)
        assert not np.isnan(curve.dimension_values(1)).any()  # a curve through the spectrum, no stems
