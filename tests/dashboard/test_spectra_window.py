"""The app says how its figures were analysed: exact lines for whole revolutions, else the window.

A run of whole revolutions is analysed with the rectangular window (its lines are exact), so
the status line says "exact lines" and the Spectra tab's Window selector is disabled, its
tooltip saying why; a partial revolution keeps a window, which the status line names.
"""

import pytest
from bokeh.document import Document

from core import Design
from dashboard.state import AppState
from dashboard.views import SpectraView, status_html
from dashboard.views.spectra import PERIODIC_WINDOW

COARSE = {"tread.element_size": 2e-3}


@pytest.fixture(scope="module")
def whole():
    return AppState(design=Design().replace(COARSE))


@pytest.fixture(scope="module")
def partial():
    return AppState(design=Design().replace({**COARSE, "operating.revolutions": 0.5}))


def test_the_status_line_of_whole_revolutions_says_exact_lines(whole):
    assert whole.run.periodic and whole.run.revolutions == 1.0
    html = status_html(whole)
    assert "exact lines (1 whole revolution)" in html and "window (" not in html
    assert 'data-window="boxcar"' in html


def test_the_status_line_of_a_partial_revolution_names_its_window(partial):
    run = partial.run
    assert not run.periodic
    html = status_html(partial)
    assert f"hann window ({run.revolutions:.3g} revolutions)" in html and "exact lines" not in html
    assert 'data-window="hann"' in html
    assert run.revolutions == pytest.approx(0.5, abs=1e-3)


def _window_model(view):
    """The Bokeh model of the Window selector, as the browser gets it."""
    return view._window.get_root(Document())


def test_the_window_selector_is_disabled_for_whole_revolutions_and_says_why(whole):
    view = SpectraView(whole)
    assert view._window.disabled and view._window.description == PERIODIC_WINDOW
    model = _window_model(view)
    assert model.disabled and "exact lines" in str(model.description.content.html)


def test_the_window_selector_applies_to_a_partial_revolution(partial):
    view = SpectraView(partial)
    assert not view._window.disabled
    assert not _window_model(view).disabled
    assert "partial revolution" in view._window.description and view._window.description != PERIODIC_WINDOW


def test_the_window_selector_follows_the_run_in_force():
    state = AppState(design=Design().replace({**COARSE, "operating.revolutions": 0.5}))
    view = SpectraView(state)
    assert not view._window.disabled
    state.operating.revolutions = 2.0
    assert state.run.periodic and view._window.disabled
    assert "exact lines (2 whole revolutions)" in status_html(state)
    state.operating.revolutions = 1.5
    assert not state.run.periodic and not view._window.disabled
