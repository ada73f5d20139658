"""A/B comparison and the Campbell diagram against the runs they come from."""

import warnings

import numpy as np
import pytest

from core.design import Design
from core.errors import TreadexError
from core.simulation import simulate
from core.sweep import campbell, changed_fields, compare, run_sweep
from core.units import KMH

pytestmark = pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")


@pytest.fixture(scope="module")
def base():
    return Design().replace({"tread.element_size": 2e-3})


def quiet_simulate(design):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(design)


def test_a_design_compared_with_itself_changes_nothing(base):
    ds = compare(base, base)
    assert float(abs(ds.band_difference).max()) == 0.0
    assert all(float(ds[f"{m}_change"]) == 0.0 for m in ("overall_level", "p_avg_range", "dominant_frequency"))
    assert changed_fields(base, base) == []


def test_a_comparison_keeps_each_design_s_own_spectrum_and_levels(base):
    b = base.replace({"operating.load": 5000.0, "road.seed": 2})
    ds = compare(base, b)
    assert changed_fields(base, b) == [("road.seed", 1, 2), ("operating.load", 4000.0, 5000.0)]
    for label, design in (("A", base), ("B", b)):
        s = quiet_simulate(design)
        line = s.run.spectrum("leading")
        kept = ds.amplitude.sel(design=label, zone="leading").values
        inside = line.frequency <= 2500
        # same kinematics: the common axis is the runs' own lines, so every line is kept as it is
        np.testing.assert_allclose(kept[: inside.sum()], line.values[inside], rtol=1e-12)
        assert float(ds.p_avg_range.sel(design=label)) == float(np.ptp(s.result.p_avg))
    np.testing.assert_allclose(ds.band_difference.values,
                               ds.band_level.sel(design="B").values - ds.band_level.sel(design="A").values)
    assert float(ds.p_avg_range_change) == pytest.approx(
        float(ds.p_avg_range.sel(design="B") - ds.p_avg_range.sel(design="A")))
    assert ds.overall_level_change.attrs["units"] == "dB"


def test_comparing_something_else_than_a_design_is_refused(base):
    with pytest.raises(TreadexError, match="compare: design B must be a Design, got dict"):
        compare(base, {})


def test_the_campbell_diagram_follows_the_pitch_orders(base):
    ds = run_sweep(base.replace("road.kind", "smooth"), ["operating.speed_kmh=40:120:5"], spectra=True, workers=1,
                   bands=False)
    diagram = campbell(ds, harmonics=3)
    assert diagram.axis == "operating.speed_kmh" and diagram.unit == "km/h"
    assert diagram.level.shape == (5, ds.frequency.size)
    s = quiet_simulate(base.replace("road.kind", "smooth"))
    circumference, pitches = s.kinematics.circumference, s.pattern.pitch_count
    for h, line in diagram.orders.items():
        np.testing.assert_allclose(line, h * pitches * diagram.speed * KMH / circumference, rtol=1e-12)
    # on a smooth road every line is the tread's: the loudest bin moves with the speed
    loudest = diagram.frequency[np.nanargmax(diagram.level, axis=1)]
    step = float(ds.frequency[1] - ds.frequency[0])
    np.testing.assert_allclose(loudest, ds.dominant_frequency.values, atol=step / 2 + 1e-9)
    assert np.all(np.diff(loudest) > 0)


def test_a_campbell_diagram_needs_a_speed_axis_and_spectra(base):
    seeds = run_sweep(base, ["road.seed=1,2"], spectra=True, workers=1, bands=False)
    with pytest.raises(TreadexError, match="no speed axis"):
        campbell(seeds)
    speeds = run_sweep(base, ["operating.speed_kmh=60,80", "road.seed=1,2"], workers=1, bands=False)
    with pytest.raises(TreadexError, match="kept no spectra"):
        campbell(speeds)
    both = run_sweep(base, ["operating.speed_kmh=60,80", "road.seed=1,2"], workers=1, bands=False, spectra=True)
    with pytest.raises(TreadexError, match="select one value of road.seed first"):
        campbell(both)
    assert campbell(both.sel({"road.seed": 2})).level.shape[0] == 2
