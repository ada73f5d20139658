"""Several users on one server: pages built from the shared cache, abandoned loads that build nothing, and a
closed page whose FE solve stops. The server's log says what it built (dashboard/app.py logs each session)."""

import re
import time
import urllib.request

import pytest

from ..fe_processes import fe_children
from .conftest import AppPage

pytestmark = [
    pytest.mark.filterwarnings(
        # pytest-playwright's own event loop plumbing, not ours
        "ignore::DeprecationWarning:pytest_playwright.*",
    ),
    # session lifetimes and a 4 s wait past them: run alone (`make test`'s serial run)
    pytest.mark.timing,
]

BUILT = re.compile(r"session \d+ built: cache hits (\d+), misses (\d+)")


def _built(server):
    """(hits, misses) of the shared cache when each session was built, in order."""
    return [tuple(map(int, BUILT.search(line).groups())) for line in server.log_lines(" built: cache hits ")]


def _wait(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, what
        time.sleep(0.2)


def test_pages_are_built_from_the_shared_cache_and_abandoned_loads_build_nothing(app_server, open_app):
    open_app()  # the default design is computed once (unless an earlier test has done it)
    before = len(_built(app_server))
    for _ in range(5):  # page loads whose browser goes away before the page has loaded
        with urllib.request.urlopen(app_server.url, timeout=30) as answer:
            assert answer.status == 200 and answer.read(200)
    time.sleep(4)  # past the unused-session lifetime: whatever they started has run
    assert len(_built(app_server)) == before, "an abandoned page load built a session"
    for _ in range(2):
        open_app()
    sessions = _built(app_server)[before:]
    assert len(sessions) == 2
    for hits, misses in sessions:  # the default design's results come from the shared cache
        assert misses == 0 and hits >= 4, sessions


def test_the_fe_solve_of_a_closed_page_is_stopped(app_server, browser):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        app = AppPage(context.new_page(), app_server.url)
        app.tab("Tread mechanics")  # the first show solves the design's section
        app.page.get_by_text("Rib factor").first.wait_for(timeout=120_000)
        app.page.locator("#main .card-header").filter(has_text="Advanced").first.click()
        app.set_number("w-mechanics-element_size", 0.05)  # [mm]: a fine mesh, minutes of solving
        app.set_number("w-mechanics-steps", 1024)
        app.page.wait_for_timeout(500)
        cancelled = len(app_server.log_lines("FE solve cancelled"))
        app.page.get_by_role("button", name="Solve").click()
        _wait(lambda: fe_children(app_server.pid), 60, "no FE solve started")
    finally:
        context.close()
    # the session ends 2-3 s after its page (the unused-session lifetime), and its solve with it
    _wait(lambda: not fe_children(app_server.pid), 30, "the closed page's FE solve still runs")
    _wait(lambda: len(app_server.log_lines("FE solve cancelled")) > cancelled, 10, "no cancellation logged")
