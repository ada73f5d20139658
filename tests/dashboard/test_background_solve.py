"""The app simulates a half-space design in a thread: the results in force stay until it is done, and it can be
superseded, cancelled, or refused without losing the design in force."""

import re
import threading
import time

import pytest

import dashboard.state as app_state
from core.design import Design
from dashboard.background import SessionRunner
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
    """Jobs run as in a served session: start() returns while the job's thread works, and the test plays the poll.

    The solve waits at its first progress report until the test sets ``gate``.
    """
    started, gate = [], threading.Event()
    real_simulate = app_state.simulate

    class Poll:
        def stop(self):
            pass

    def watch(tick):
        started.append(tick)
        return Poll()

    def gated_simulate(design, progress=None, **kwargs):
        if progress is None:  # a Winkler design: simulated on the session's thread
            return real_simulate(design, **kwargs)
        progress(0.25, "half-space contact: segment 1 of 4")
        assert gate.wait(60)
        progress(0.5, "half-space contact: segment 2 of 4")  # raises once the job is cancelled
        return real_simulate(design, progress=progress, **kwargs)

    monkeypatch.setattr(SessionRunner, "_served", staticmethod(lambda: True))
    monkeypatch.setattr(SessionRunner, "_watch", staticmethod(watch))
    monkeypatch.setattr(app_state, "simulate", gated_simulate)
    return started, gate


def finish(job, tick):
    assert job.wait(60)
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
    job, tick = state._job, started[0]
    deadline = time.monotonic() + 60
    while not job.message:  # its first progress report, from its thread
        assert time.monotonic() < deadline
        time.sleep(0.01)
    assert state.pending.road.contact == "halfspace" and state.busy
    assert state.design is first and state.simulation is first_simulation and state.revision == revision
    assert state.road.contact == "halfspace"  # the sidebar shows what is being solved
    tick()
    assert state.progress == 0.25 and state.progress_message == "half-space contact: segment 1 of 4"
    gate.set()
    finish(job, tick)
    assert state.pending is None and not state.busy and state.progress == 0.0
    assert state.design.road.contact == "halfspace" and state.simulation.run.contact == "halfspace"
    assert state.revision == revision + 1


def test_an_edit_during_a_solve_builds_on_it_and_supersedes_it(state, served):
    started, gate = served
    state.edit({"road.contact": "halfspace"})
    old_job = state._job
    assert state.edit({"operating.speed": 30.0})  # built on the design being solved, not on the one in force
    assert len(started) == 2 and state.pending.road.contact == "halfspace" and state.pending.operating.speed == 30.0
    (old_tick, tick), job = started, state._job
    assert old_job.cancelled.is_set() and job is not old_job
    gate.set()
    assert old_job.wait(60) and old_job.status == "cancelled"
    old_tick()  # a superseded job publishes nothing
    assert state.design.road.contact == "winkler" and state.pending is not None
    finish(job, tick)
    assert (state.design.road.contact, state.design.operating.speed) == ("halfspace", 30.0)
    assert state.simulation.kinematics.speed == 30.0


def test_a_winkler_edit_during_a_solve_ends_it_and_applies_at_once(state, served):
    started, gate = served
    state.edit({"road.contact": "halfspace"})
    job = state._job
    assert state.edit({"road.contact": "winkler", "road.seed": 5})
    assert state.pending is None and state.design.road.seed == 5 and state.simulation.run.contact == "winkler"
    assert job.cancelled.is_set()
    gate.set()
    assert job.wait(60) and job.status == "cancelled"


def test_cancel_keeps_the_design_in_force(state, served):
    started, gate = served
    first, first_simulation = state.design, state.simulation
    state.edit({"road.contact": "halfspace"})
    job = state._job
    assert state.cancel_solve()
    assert state.pending is None and not state.busy
    assert state.design is first and state.simulation is first_simulation and state.road.contact == "winkler"
    assert state.messages[-1] == "half-space contact: cancelled; the design in force is unchanged"
    gate.set()
    assert job.wait(60) and job.status == "cancelled"  # stopped at its next progress report
    started[0]()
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
