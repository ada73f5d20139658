"""The Compare part of the Sweep tab without a browser: a pinned baseline (A) against the design in force (B).

The figures must show what :func:`core.sweep.compare` gives for the two designs, in the display units.
"""

import holoviews as hv
import numpy as np
import pytest

from core.sweep import compare
from core.units import POUND_FORCE
from dashboard.views.compare import CompareView


@pytest.fixture
def view(coarse_state):
    return CompareView(coarse_state)


def _tables(view):
    return view._tables(view.baseline, view.simulation, view.zone)


def test_without_a_baseline_the_tab_says_how_to_pin_one(view):
    assert view.state.baseline is None and view.clear_button.disabled
    assert "**Pin as baseline**" in view._note(view.baseline, view.simulation)
    assert _tables(view) == ""
    spectra = view._spectra(view.baseline, view.simulation, view.zone, view.units)
    assert [curve.label for curve in spectra] == ["A (baseline)", "B (this design)"]  # empty, the layers to come
    assert spectra.opts.get().kwargs["title"].endswith("(pin a baseline to compare)")
    for figure in (spectra, view._bands(view.baseline, view.simulation, view.zone)):
        hv.render(figure)


def test_a_change_after_pinning_is_compared_with_the_baseline(view):
    state = view.state
    view.pin_button.clicks += 1
    baseline = state.design
    assert state.baseline is baseline and view.baseline is baseline and not view.clear_button.disabled
    assert "change a setting to compare" in view._note(view.baseline, view.simulation)
    state.operating.load = 5000.0  # the designer's change
    assert state.design.operating.load == 5000.0 and state.messages == []
    assert "B (the design in force) against A" in view._note(view.baseline, view.simulation)
    expected = compare(baseline, state.design)
    tables = _tables(view)
    assert "<tr><th>operating.load</th><td>4000 N</td><td>5000 N</td></tr>" in tables
    metrics = [k for k in expected.data_vars if k + "_change" in expected]
    assert len(metrics) >= 10 and tables.count("<tr><th>") == 2 + 1 + len(metrics)  # 2 headers, 1 field, metrics
    change = float(expected["p_avg_range_change"]) / 1e3  # kPa, as the app shows pressures
    a, b = (float(v) / 1e3 for v in expected["p_avg_range"].values)
    assert f"<tr><th>p_avg_range</th><td>kPa</td><td>{a:.6g}</td><td>{b:.6g}</td><td>{change:+.4g}</td></tr>" in tables
    spectra = view._spectra(view.baseline, view.simulation, view.zone, view.units)
    assert [curve.label for curve in spectra] == ["A (baseline)", "B (this design)"]
    drawn_b = spectra.get(1).dimension_values(1)
    exact_b = expected["amplitude"].sel(design="B", zone="leading").values[1:]  # the line at 0 Hz is left out
    assert drawn_b == pytest.approx(np.where(exact_b > 0, exact_b, np.nan), rel=1e-12, nan_ok=True)
    bars = view._bands(view.baseline, view.simulation, view.zone)
    difference = expected["band_difference"].sel(zone="leading").values
    assert bars.dimension_values(1) == pytest.approx(difference, rel=1e-12, nan_ok=True)
    assert bars.dimension_values(0).tolist() == [f"{c:g}" for c in expected["band"].values]
    for figure in (spectra, bars):
        hv.render(figure)
    view.clear_button.clicks += 1
    assert state.baseline is None and view.clear_button.disabled and _tables(view) == ""


def test_the_zone_and_the_units_follow_the_choice(view):
    state = view.state
    state.pin_baseline()
    state.road.seed = 3
    view.zone = "trailing"
    tables = _tables(view)
    assert "Metrics (trailing zone)" in tables and "<tr><th>road.seed</th><td>1</td><td>3</td></tr>" in tables
    spectra = view._spectra(view.baseline, view.simulation, view.zone, view.units)
    assert spectra.opts.get().kwargs["title"] == "Amplitude spectra of zone trailing: A and B"
    trailing = compare(state.baseline, state.design, zone="trailing")
    state.units = "US"  # the same comparison in lbf: amplitude / 4.448 N, level re 1 lbf 12.96 dB below re 1 N
    a, b = trailing["dominant_amplitude"].values / POUND_FORCE
    levels = trailing["tonal_peak_level"].values - 20 * np.log10(POUND_FORCE)
    tables = _tables(view)
    assert f"<th>dominant_amplitude</th><td>lbf</td><td>{a:.6g}</td><td>{b:.6g}</td>" in tables
    change = float(trailing["tonal_peak_level_change"])  # a change of level is the same in both systems
    assert (f"<th>tonal_peak_level</th><td>dB re 1 lbf</td><td>{levels[0]:.6g}</td><td>{levels[1]:.6g}</td>"
            f"<td>{change:+.4g}</td>") in tables


def test_only_the_zones_both_designs_have_can_be_chosen(view):
    state = view.state
    state.pin_baseline()  # summer-4rib: four ribs
    view.zone = "rib_4"
    state.tread.pattern = "variable-pitch"  # three ribs
    assert state.design.tread.pattern == "variable-pitch", state.last_error
    assert "rib_3" in view.param.zone.objects and "rib_4" not in view.param.zone.objects
    assert view.zone == "leading"
    assert "<tr><th>tread.pattern</th><td>summer-4rib</td><td>variable-pitch</td></tr>" in _tables(view)


def test_the_drawn_figures_follow_pinning_a_change_and_clearing(view):
    """The figures are drawn once and then updated: the first drawing (no baseline) must take the later frames."""
    from bokeh.document import Document
    from bokeh.models import FactorRange, GlyphRenderer, Line, LogScale, Plot
    from panel.io.state import set_curdoc

    doc = Document()
    with set_curdoc(doc):
        doc.add_root(view.__panel__().get_root(doc))

        def plots():
            return {m.title.text: m for m in doc.models if isinstance(m, Plot) and m.title is not None}

        assert set(plots()) == {"Amplitude spectra: A and B (pin a baseline to compare)",
                                "1/3-octave level change B − A"}
        view.state.pin_baseline()
        view.state.operating.load = 5000.0
        drawn = plots()
        assert set(drawn) == {"Amplitude spectra of zone leading: A and B",
                              "1/3-octave level change B − A, zone leading"}
        spectra, bars = drawn["Amplitude spectra of zone leading: A and B"], drawn[
            "1/3-octave level change B − A, zone leading"]
        assert isinstance(spectra.y_scale, LogScale) and isinstance(bars.x_range, FactorRange)
        lines = [r for r in spectra.renderers if isinstance(r, GlyphRenderer) and isinstance(r.glyph, Line)]
        lines_above_0_hz = view.comparison(view.baseline, view.simulation, "leading")["frequency"].size - 1
        assert [len(r.data_source.data["amplitude"]) for r in lines] == [lines_above_0_hz] * 2  # A, B: no layer more
        assert "2500" in bars.x_range.factors
        view.state.clear_baseline()
        assert set(plots()) == {"Amplitude spectra: A and B (pin a baseline to compare)",
                                "1/3-octave level change B − A"}
