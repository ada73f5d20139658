"""A session's end: nothing of it is kept alive, and an FE solve it started stops (docs/performance.md)."""

import time
import weakref

import pytest

from .fe_processes import fe_children

#: Panel's Tabulator calls DataFrame.reset_index(inplace=True), deprecated in pandas 3.1; not ours to fix
TABULATOR_RESET_INDEX = "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"


@pytest.mark.filterwarnings(TABULATOR_RESET_INDEX)
def test_a_released_session_leaves_nothing_in_panels_callback_registry():
    """Panel's registry would keep every editable slider, and through it the whole session, alive."""
    import panel as pn
    from bokeh.document import Document
    from panel.io.state import set_curdoc
    from panel.links import Callback

    from dashboard.app import create_app

    before = {id(key) for key in Callback.registry}
    doc = Document()
    with set_curdoc(doc):
        template = create_app()
        template.server_doc(doc)
        session = template.session
        for index in range(len(session.tabs)):  # every tab's view built
            session.tabs.active = index
        while True:  # every card opened: its form built (a card can hold another)
            closed = [card for root in session.sidebar for card in root.select(pn.Card) if card.collapsed]
            if not closed:
                break
            for card in closed:
                card.collapsed = False
    added = [weakref.ref(key) for key in Callback.registry if id(key) not in before]
    assert len(added) >= 40  # the editable sliders of the sidebar's and the tabs' forms
    assert session.release() == len(added)
    assert [ref for ref in added if ref() is not None and ref() in Callback.registry] == []


def test_a_live_plot_drawn_for_a_session_hooks_its_cleanup_to_that_session():
    """HoloViews would give the figure Bokeh's process-wide document, which then keeps it for ever."""
    import numpy as np
    from bokeh.document import Document
    from bokeh.io import curdoc
    from panel.io.state import set_curdoc

    from dashboard import plots
    from dashboard.live_plot import LivePlot

    process_wide = curdoc()
    hooks = len(process_wide.session_destroyed_callbacks)
    doc = Document()
    with set_curdoc(doc):
        live = LivePlot()
        live.show(plots.patch_image(np.ones((4, 6)), 1e-3, 1e-3, "SI", "G", "G [-]"))
    assert live._plot.document is doc
    assert len(process_wide.session_destroyed_callbacks) == hooks


def test_a_cancelled_fe_solve_ends_its_child_process_and_caches_nothing():
    from core.cache import RESULTS
    from core.design import Design
    from core.jobs import JobRunner
    from core.simulation import solve_mechanics

    # a fine mesh and many steps: minutes of solving
    slow = Design().replace({"mechanics.element_size": 0.05e-3, "mechanics.steps": 1024}).mechanics
    entries = RESULTS.stats()["entries"]
    job = JobRunner().submit("FE solve", lambda job: solve_mechanics(slow, elsewhere=job.in_child))
    deadline = time.monotonic() + 60
    while not fe_children():  # the child has started
        assert time.monotonic() < deadline and not job.done, job.error
        time.sleep(0.1)
    job.cancel()
    assert job.wait(30) and job.status == "cancelled"
    deadline = time.monotonic() + 10
    while fe_children():
        assert time.monotonic() < deadline, "the FE child process still runs"
        time.sleep(0.1)
    assert RESULTS.stats()["entries"] == entries


def test_a_cached_section_is_returned_without_a_child_process(monkeypatch):
    import multiprocessing

    from core.design import Design
    from core.jobs import JobRunner
    from core.simulation import solve_mechanics

    coarse = Design().replace({"mechanics.element_size": 0.6e-3, "mechanics.steps": 32}).mechanics
    solved = solve_mechanics(coarse)  # in this process, into the shared cache

    def no_process(*args, **kwargs):
        raise AssertionError("a cached section started a process")

    monkeypatch.setattr(multiprocessing, "get_context", no_process)
    job = JobRunner().submit("FE solve", lambda job: solve_mechanics(coarse, elsewhere=job.in_child))
    assert job.wait(30) and job.result is solved
