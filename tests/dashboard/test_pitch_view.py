"""The Pitches tab without a browser: the search runs, its best is applied, and bad rules are refused."""

import holoviews as hv
import pytest

from core.tread.pitch_design import analyse
from dashboard.state import AppState
from dashboard.views.pitch import PitchView


@pytest.fixture
def view():
    messages = []
    state = AppState(notify=messages.append, pattern="variable-pitch")
    state.messages = messages
    return PitchView(state)


def test_the_best_sequence_keeps_the_rules_and_becomes_the_designs(view):
    state = view.state
    view.form.param.update(iterations=30, restarts=1, max_run=4, forbid="SL")
    before_design, before_simulation = state.design, state.simulation
    assert view.optimise() is True  # no server: the search runs to its end here
    result = analyse(view.best_sequence)
    old = analyse(before_design.tread.resolved().pitch_sequence)
    assert result.counts == old.counts and result.max_run <= 4 and "SL" not in result.neighbours
    assert result.tonal_peak < old.tonal_peak
    assert not view.apply_button.disabled and f"{result.tonal_peak:.4f}" in view.live.object
    assert view.apply() is True
    assert state.design.tread.pitch_sequence == view.best_sequence and view.before is before_simulation
    for figure in (view._strip(view.design), view._orders(view.design), view._modulation(view.design),
                   view._compared(view.simulation, view.before, view.units, "spectrum"),
                   view._compared(view.simulation, view.before, view.units, "levels")):
        hv.render(figure)  # every figure draws
    overlay = view._compared(view.simulation, view.before, view.units, "levels")
    assert [curve.label for curve in overlay] == ["before", "after"]


def test_rules_no_sequence_can_keep_are_refused_aloud(view):
    view.form.param.update(max_run=1, forbid="SM,SL,ML")
    design = view.state.design
    assert view.optimise() is True
    assert "pitch: pitch rules cannot be met" in view.state.last_error
    assert view.state.design is design and view.apply_button.disabled and view.best_sequence == ""


def test_a_tread_without_a_sequence_cannot_be_optimised():
    view = PitchView(AppState(notify=lambda message: None))
    assert view.optimise_button.disabled
    assert view.optimise() is False and "no pitch sequence" in view.state.last_error


def test_the_tab_finds_what_the_command_line_finds_with_the_same_settings(view):
    from core.pitch import rules_of
    from core.tread.pitch_search import optimise

    view.form.param.update(iterations=8, restarts=2, max_run=4, forbid="SL", seed=7)
    view.optimise()
    result = optimise(rules_of(view.state.design, max_run=4, forbid=("SL",)), seed=7, restarts=2, iterations=8,
                      workers=1)
    assert view.best_sequence == result.sequence


@pytest.mark.parametrize("name, value, message", [
    ("iterations", 0, "Iterations a restart: 0 refused: it must be between 1 and 100000"),
    ("restarts", 1000, "Restarts: 1000 refused"),
    ("modulation_weight", float("nan"), "Modulation weight: nan refused"),
    ("max_run", 0, "max-run: must be a whole number"),
    ("forbid", "SX", "forbid"),
])
def test_a_bad_box_is_refused_aloud_when_the_search_starts(view, name, value, message):
    design = view.state.design
    setattr(view.form, name, value)
    assert view.optimise() is False
    assert message in view.state.last_error and view.state.messages[-1] == view.state.last_error
    assert view.state.design is design and not view.searching and not view.optimise_button.disabled
