"""The Tire response tab without a browser: core's response drawn, the belt's settings applied, failures shown."""

import holoviews as hv
import numpy as np
import pytest

from core.errors import TreadexError
from core.response.belt import natural_frequency
from core.response.summary import response_summary
from core.simulation import Simulation, respond
from dashboard.views.response import ResponseView, mode_excitation


@pytest.fixture
def view(coarse_state):
    return ResponseView(coarse_state)  # shown: computed at once (unserved, the job runs to its end)


def test_it_draws_cores_response_of_the_design_in_force(view, coarse_state):
    simulation, response = respond(coarse_state.design, warn=False)
    assert view.response is response  # the one core path, from the shared cache
    summary = response_summary(simulation, response)
    text = view.summary.object
    assert f"**{summary['modes_used']} modes**" in text
    assert f"**{summary['overall_velocity_level_db']:.1f} dB**" in text
    assert f"**{summary['radiated_power_proxy_db']:.1f} dB**" in text
    first = summary["natural_frequencies_hz"][0]
    assert f"({first['n']}, {first['m']}) {first['f']:.1f} Hz" in text
    assert view.status.object.startswith("The belt response of summer")


def test_the_dispersion_curves_are_the_belts_natural_frequencies(view):
    response = view.response
    curves = [element for element in view.panes["dispersion"].object if isinstance(element, hv.Curve)]
    assert [c.label for c in curves] == [f"m = {m}" for m in response.modes.lateral_orders[:len(curves)].tolist()]
    for curve in curves:
        m = int(curve.label.split("= ")[1])
        n, f = curve.dimension_values(0), curve.dimension_values(1)
        np.testing.assert_allclose(f, natural_frequency(response.belt, n, m), rtol=1e-12)


def test_each_driven_mode_is_coloured_by_its_modal_force_at_its_own_frequency(view):
    response = view.response
    n, m, f, force = mode_excitation(response)
    modes = response.modes
    for k in (0, len(n) // 2, len(n) - 1):  # a plain loop over the mode grid as the oracle
        power = 0.0
        for row, lateral in enumerate(modes.lateral_orders):
            for col, order in enumerate(modes.circumferential_orders):
                if lateral == m[k] and order == n[k] and modes.kept[row, col]:
                    line = int(np.argmin(np.where(response.frequency >= modes.frequency[row, col],
                                                  response.frequency, np.inf)))
                    power += abs(response.modal_force[line, row, col]) ** 2
        assert force[k] == pytest.approx(np.sqrt(power), rel=1e-12)
        assert f[k] == pytest.approx(natural_frequency(response.belt, n[k], m[k]), rel=1e-12)
    points = [e for e in view.panes["dispersion"].object if isinstance(e, hv.Points)][0]
    np.testing.assert_allclose(points.dimension_values("modal force"),
                               20 * np.log10(np.maximum(force, 1e-300)), rtol=1e-12)


def test_the_excitation_is_the_modal_force_summed_in_power(view):
    response = view.response
    curve = view.panes["excitation"].object
    total = np.sqrt((np.abs(response.modal_force) ** 2).reshape(response.frequency.size, -1).sum(axis=1))[1:]
    np.testing.assert_allclose(curve.dimension_values(0), 20 * np.log10(total), rtol=1e-12)
    np.testing.assert_allclose(curve.dimension_values(1), response.frequency[1:])


def test_the_velocity_levels_are_the_responses(view):
    response = view.response
    curves = {c.label: c for c in view.panes["levels"].object if isinstance(c, hv.Curve)}
    assert list(curves) == list(response.points)
    for point, curve in curves.items():
        levels = response.velocity_levels(point)
        finite = np.isfinite(levels.level_db)
        np.testing.assert_allclose(curve.dimension_values(0), levels.centre[finite])
        np.testing.assert_allclose(curve.dimension_values(1), levels.level_db[finite])


def test_a_belt_setting_gives_a_new_response(view, coarse_state):
    drawn = view.response
    coarse_state.belt.model = "ring"
    assert coarse_state.design.belt.model == "ring"
    assert view.response is not drawn and view.response.belt.model == "ring"
    assert "ring belt" in view.status.object
    curves = [e for e in view.panes["dispersion"].object if isinstance(e, hv.Curve)]
    assert [c.label for c in curves] == ["m = 0"]


def test_a_refused_belt_setting_keeps_the_design(view, coarse_state):
    design, drawn = coarse_state.design, view.response
    coarse_state.belt.mode_cutoff = 100.0  # below the response's 2 kHz upper frequency
    assert coarse_state.messages[-1] == "belt.mode_cutoff: must be at least the upper frequency (2000 Hz), got 100.0 Hz"
    assert coarse_state.design is design and view.response is drawn and coarse_state.belt.mode_cutoff == 4000.0


def test_a_failed_response_is_said_and_the_last_one_kept(view, coarse_state, monkeypatch):
    drawn = view.response

    real = Simulation.stage

    def refused(simulation, name, **kwargs):
        if name == "response":
            raise TreadexError("belt: the modes do not fit")
        return real(simulation, name, **kwargs)

    monkeypatch.setattr(Simulation, "stage", refused)
    coarse_state.edit({"belt.loss_factor": 0.2})
    assert coarse_state.messages[-1] == "belt: the modes do not fit"
    assert view.response is drawn and view.status.object.startswith("The belt response failed")


def test_a_hidden_tab_computes_nothing_until_shown(coarse_state, monkeypatch):
    calls = []
    real = Simulation.stage

    def counted(simulation, name, **kwargs):
        if name == "response":
            calls.append(simulation.design)
        return real(simulation, name, **kwargs)

    monkeypatch.setattr(Simulation, "stage", counted)
    view = ResponseView(coarse_state, shown=False)
    coarse_state.edit({"operating.speed": 30.0})
    assert calls == [] and view.response is None
    view.shown = True
    assert [d.key for d in calls] == [coarse_state.design.key] and view.response is not None


def test_the_spectra_stop_at_the_lines_the_response_keeps(view):
    response = view.response
    upper = response.frequency[-1]
    for pane in ("velocity", "spindle"):
        for curve in view.panes[pane].object:
            f = curve.dimension_values(0)
            assert f.min() > 0 and f.max() <= upper and f.max() > 0.9 * upper
    for curve in view.panes["velocity"].object:
        assert np.isfinite(curve.dimension_values(1)).all()
        level = response.velocity_spectrum(curve.label)
        keep = (level.frequency > 0) & (level.frequency <= upper) & (level.values > 0)
        np.testing.assert_allclose(curve.dimension_values(1), 20 * np.log10(level.values[keep] / 1e-9), rtol=1e-12)
