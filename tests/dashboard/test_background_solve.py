"""The app simulates a half-space design in a thread: the results in force stay until it is done, and it can be
superseded, cancelled, or refused without losing the design in force."""

import re
import threading

import pytest

import dashboard.state as app_state
from core.design import Design
from dashboard.background import BackgroundJob
from dashboard.state import AppState

#: A short run on a 2 mm grid: a half-space strip of 0.3 m solves in about a second.
SHORT = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": None, "operating.distance": 0.3,
                          "analysis.upper_frequency": 1500.0})


@pytest.fixture
def state():
    messages = []
    state = AppState(notify=messages.append, design=SHORT)
    state.messages = messages
    return state


@pytest.fixture
def served(monkeypatch):
    """Jobs run as in a served session: start() returns while the thread works, and the test plays the poll.

    The solve waits at its first progress report until the test sets ``gate``.
    """
    started, gate = [], threading.Event()
    real_simulate = app_state.simulate

    def start(job, work, tick):
        thread = threading.Thread(target=work, daemon=True)
        started.append((job, thread, tick))
        thread.start()

    def gated_simulate(design, progress=None, **kwargs):
        if progress is None:  # a Winkler design: simulated on the session's thread
            return real_simulate(design, **kwargs)
        progress(0.25, "half-space contact: segment 1 of 4")
        assert gate.wait(60)
        progress(0.5, "half-space contact: segment 2 of 4")  # raises once the job is cancelled
        return real_simulate(design, progress=progress, **kwargs)

    monkeypatch.setattr(BackgroundJob, "start", start)
    monkeypatch.setattr(app_state, "simulate", gated_simulate)
    return started, gate


def finish(job, thread, tick):
    thread.join(60)
    assert not thread.is_alive()
    tick()


def test_a_half_space_design_is_simulated_and_published(state):
    first = state.design
    assert state.edit({"road.contact": "halfspace"})
    assert state.design is not first and state.design.road.contact == "halfspace"
    assert state.simulation.run.contact == "halfspace" and state.simulation.design is state.design
    assert state.pending is None and not state.busy and state.road.contact == "halfspace"
    assert state.simulation.result.equilibrium_error < 1e-12


def test_while_solving_the_results_in_force_stay_and_the_widgets_show_the_design_being_solved(state, served):
    started, gate = served
    first, first_simulation, revision = state.design, state.simulation, state.revision
    assert state.edit({"road.contact": "halfspace"})  # accepted: it runs
    (job, thread, tick) = started[0]
    assert state.pending.road.contact == "halfspace" and state.busy
    assert state.design is first and state.simulation is first_simulation and state.revision == revision
    assert state.road.contact == "halfspace"  # the sidebar shows what is being solved
    tick()
    assert state.progress == 0.25 and state.progress_message == "half-space contact: segment 1 of 4"
    gate.set()
    finish(job, thread, tick)
    assert state.pending is None and not state.busy and state.progress == 0.0
    assert state.design.road.contact == "halfspace" and state.simulation.run.contact == "halfspace"
    assert state.revision == revision + 1


def test_an_edit_during_a_solve_builds_on_it_and_supersedes_it(state, served):
    started, gate = served
    state.edit({"road.contact": "halfspace"})
    assert state.edit({"operating.speed": 30.0})  # built on the design being solved, not on the one in force
    assert len(started) == 2 and state.pending.road.contact == "halfspace" and state.pending.operating.speed == 30.0
    (old_job, old_thread, old_tick), (job, thread, tick) = started
    assert old_job.cancelled.is_set()
    gate.set()
    old_thread.join(60)
    old_tick()  # a superseded job publishes nothing
    assert state.design.road.contact == "winkler" and state.pending is not None
    finish(job, thread, tick)
    assert (state.design.road.contact, state.design.operating.speed) == ("halfspace", 30.0)
    assert state.simulation.kinematics.speed == 30.0


def test_a_winkler_edit_during_a_solve_ends_it_and_applies_at_once(state, served):
    started, gate = served
    state.edit({"road.contact": "halfspace"})
    assert state.edit({"road.contact": "winkler", "road.seed": 5})
    assert state.pending is None and state.design.road.seed == 5 and state.simulation.run.contact == "winkler"
    assert started[0][0].cancelled.is_set()
    gate.set()


def test_cancel_keeps_the_design_in_force(state, served):
    started, gate = served
    first, first_simulation = state.design, state.simulation
    state.edit({"road.contact": "halfspace"})
    assert state.cancel_solve()
    assert state.pending is None and not state.busy
    assert state.design is first and state.simulation is first_simulation and state.road.contact == "winkler"
    assert state.messages[-1] == "half-space contact: cancelled; the design in force is unchanged"
    job, thread, tick = started[0]
    gate.set()
    thread.join(60)
    tick()
    assert state.design is first and not state.cancel_solve()


def test_a_solve_refused_by_the_core_keeps_the_design_in_force(state):
    first = state.design
    # a contact cell larger than the 2 mm element: simulate refuses it in the thread
    assert not state.edit({"road.contact": "halfspace", "road.contact_element_size": 3e-3})
    assert re.fullmatch(r"road\.contact_element_size: 3 mm is larger than the road element \(1\.99\d* x 2 mm\); "
                        r"give at most the element size", state.last_error)
    assert state.design is first and state.pending is None and state.road.contact == "winkler"
    assert state.road.auto_contact_grid


def test_an_unexpected_failure_in_the_thread_is_shown_and_the_design_kept(state, monkeypatch):
    def broken(design, **kwargs):
        raise MemoryError("no room")

    monkeypatch.setattr(app_state, "simulate", broken)
    first = state.design
    assert not state.edit({"road.contact": "halfspace"})
    assert state.last_error == "half-space contact: the solve failed (MemoryError: no room)"
    assert state.design is first and not state.busy


def test_a_half_space_project_opens():
    state = AppState(design=SHORT)
    project = SHORT.replace({"road.contact": "halfspace", "road.poisson": 0.45}).to_json()
    assert state.open_project("hs.treadex.json", project.encode())
    assert state.design.road.poisson == 0.45 and state.simulation.run.contact == "halfspace"
    assert state.road.contact == "halfspace" and state.road.poisson == 0.45


def test_the_road_settings_carry_the_contact_fields(state):
    state.road.contact = "halfspace"
    assert state.design.road.contact == "halfspace"
    with state.hold():  # one change: the default 0.5 mm cell alone would be a solve on 16 cells an element
        state.road.auto_contact_grid = False
        state.road.contact_element_size = 1.0  # [mm]
    assert state.design.road.contact_element_size == pytest.approx(1e-3)
    assert state.simulation.run.texture.subdivision == (2, 2)
    state.road.auto_contact_grid = True
    assert state.design.road.contact_element_size is None
