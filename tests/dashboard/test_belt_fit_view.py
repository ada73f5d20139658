"""The Tire response tab's belt calibration without a browser: upload, fit (a job), apply, the plots and the report.

The data are synthetic (a known belt on the state's tread band); the fit is core's fit_design, compared here.
"""

import dataclasses

import holoviews as hv
import numpy as np
import pytest

from core.response.calibration import design_belt, fit_design, read_modes, synthetic_mobility, synthetic_modes
from core.response.calibration.synthetic import mobility_csv, modes_csv
from dashboard.views.response import ResponseView

TRUTH = {"mass_per_area": 10.0, "bending_x": 7.0, "bending_y": 1.5, "bending_xy": 0.8, "tension_x": 3.5e4,
         "tension_y": 6.0e3, "foundation": 1.3e6, "loss_factor": 0.08}


@pytest.fixture
def view(coarse_state):
    return ResponseView(coarse_state)


def truth_of(state):
    return dataclasses.replace(design_belt(state.design), **TRUTH)


def modes_bytes(state):
    return modes_csv(synthetic_modes(truth_of(state), max_n=30, max_m=4, noise=1e-3, seed=1)).encode()


def test_fit_and_apply_put_the_fitted_belt_in_the_design(view, coarse_state):
    panel = view.fit_panel
    assert panel.fit_button.disabled and panel.apply_button.disabled
    assert panel._take_modes("modes.csv", modes_bytes(coarse_state))
    assert panel.modes.count == 31 * 4 and not panel.fit_button.disabled
    panel.belt_mass = 10.0 * truth_of(coarse_state).circumference * truth_of(coarse_state).width
    assert panel.start_fit()  # unserved: the job has run to its end
    expected = fit_design(coarse_state.design, modes=panel.modes, belt_mass=panel.belt_mass)
    assert panel.fit.belt.bending_y == pytest.approx(expected.belt.bending_y, rel=1e-12)
    assert "| B_y | " in panel.table.object and "(held)" in panel.table.object
    assert not panel.apply_button.disabled and "modes.csv (RMS error" in panel.message.object.replace("\\", "")
    assert panel.apply()
    belt = coarse_state.design.belt
    assert belt.tension_y == pytest.approx(expected.belt.tension_y, rel=1e-12)
    assert belt.calibration == expected.description and belt.calibration.startswith("modes.csv (RMS error ")
    assert f"The belt fitted to {belt.calibration}" in view.summary.object.replace("\\", "")
    assert "chosen, not published" not in view.summary.object


def test_the_measured_modes_are_drawn_over_the_dispersion_curves(view, coarse_state):
    view.fit_panel._take_modes("modes.csv", modes_bytes(coarse_state))
    measured = [e for e in view.panes["dispersion"].object if isinstance(e, hv.Scatter)]
    assert len(measured) == 1 and measured[0].label == "measured"
    data = read_modes(__import__("io").BytesIO(modes_bytes(coarse_state)))
    np.testing.assert_allclose(np.sort(measured[0].dimension_values("f")), np.sort(data.frequency), rtol=1e-12)


def test_a_bad_file_is_a_notification_and_the_panel_keeps_its_file(view, coarse_state):
    panel = view.fit_panel
    panel._take_modes("modes.csv", modes_bytes(coarse_state))
    before = panel.modes
    assert not panel._take_modes("bad.csv", b"n,m,frequency\n0,1,91\n")
    assert panel.modes is before
    assert coarse_state.messages[-1] == "bad.csv: column 'frequency' has no unit; write the unit in the header " \
                                        "(frequency_hz, frequency_khz)"


def test_a_refused_fit_is_a_notification_and_the_design_is_kept(view, coarse_state):
    panel = view.fit_panel
    panel._take_modes("modes.csv", modes_bytes(coarse_state))
    design = coarse_state.design
    panel.start_fit()  # no mass and no mobility: refused
    assert panel.fit is None and panel.apply_button.disabled
    assert coarse_state.messages[-1].startswith("belt fit: mass_per_area is free")
    assert coarse_state.design is design


def test_a_mobility_is_drawn_over_the_models_and_fitted(view, coarse_state):
    panel = view.fit_panel
    assert not view.panes["mobility"].visible
    frequency = np.geomspace(60.0, 1000.0, 60)
    data = mobility_csv(synthetic_mobility(truth_of(coarse_state), frequency, noise=0.01, seed=2)).encode()
    assert panel._take_mobility("frf.csv", data)
    assert view.panes["mobility"].visible
    labels = [c.label for c in view.panes["mobility"].object]
    assert labels == ["measured", "design's belt"]
    panel.start_fit()
    assert panel.fit.belt.mass_per_area == pytest.approx(10.0, rel=0.05)
    assert [c.label for c in view.panes["mobility"].object] == ["measured", "design's belt", "fitted belt"]


def test_the_report_names_the_fit(view, coarse_state):
    from dashboard.report import response_section

    panel = view.fit_panel
    panel._take_modes("modes.csv", modes_bytes(coarse_state))
    panel.belt_mass = 3.2
    panel.start_fit()
    panel.apply()
    html = response_section(coarse_state.simulation)[0].object
    assert f"fitted to {panel.fit.description}" in html and "chosen, not published" not in html
