"""Shared set-up of the app's tests."""

import pytest


@pytest.fixture(autouse=True, scope="session")
def plotting():
    """HoloViews' Bokeh backend, as the app loads it when a session starts (importing the app loads nothing)."""
    from dashboard import plots

    plots.configure()


@pytest.fixture
def coarse_state():
    """An app state on a 2 mm grid (fast runs) whose notifications are kept in ``state.messages``."""
    from core.design import Design
    from dashboard.state import AppState

    messages = []
    state = AppState(notify=messages.append, design=Design().replace({"tread.element_size": 2e-3}))
    state.messages = messages
    return state
