"""The Pitches tab in real headless chromium: analyse, optimise with progress, apply, before and after."""

import pytest
from playwright.sync_api import expect

from .test_fit_browser import DRAWN_JS, FIT_JS

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def _type(app, name, value):
    """Type ``value`` into the tab's ``name`` box (w-pitch-NAME) and commit it."""
    box = app.page.locator(f".w-pitch-{name} input").first
    box.fill(str(value))
    box.press("Enter")


def _optimise(app):
    """Start a search; the line of its best objective so far, once it shows."""
    app.page.locator(".w-pitch-optimise button").click()
    live = app.page.locator(".w-pitch-live")
    expect(live.get_by_text("Best objective")).to_be_visible(timeout=60_000)
    return live


def _pick_variable_pitch(app):
    revision = app.revision()
    app.page.locator(".w-tread-pattern select").select_option("variable-pitch")
    app.wait_revision_above(revision)


def test_a_tread_without_a_sequence_says_so_and_cannot_be_optimised(app):
    app.tab("Pitches")
    expect(app.page.locator(".w-pitch-summary").get_by_text("lays out no pitch sequence")).to_be_visible(
        timeout=30_000)
    expect(app.page.locator(".w-pitch-optimise button")).to_be_disabled()


def test_an_optimised_sequence_is_applied_and_compared(app):
    _pick_variable_pitch(app)
    app.tab("Pitches")
    summary = app.page.locator(".w-pitch-summary")
    expect(summary.get_by_text("66 pitches")).to_be_visible(timeout=30_000)
    expect(summary.get_by_text("0.3110")).to_be_visible()  # the library sequence's tonal peak
    _type(app, "iterations", 40)
    _type(app, "restarts", 1)
    live = _optimise(app)
    apply = app.page.locator(".w-pitch-apply button")
    expect(apply).to_be_enabled(timeout=60_000)
    best = float(live.locator("strong").first.inner_text())
    assert best < 0.3110  # better than the library's sequence
    revision = app.revision()
    apply.click()
    app.wait_revision_above(revision)
    assert app.attr("error") == ""
    expect(summary.get_by_text(f"{best:.4f}")).to_be_visible(timeout=30_000)  # the design's sequence is the new one
    for title in ("Leading-zone force before and after", "1/3-octave levels before and after"):
        app.page.wait_for_function(DRAWN_JS, arg=title, timeout=60_000)
    app.page.wait_for_timeout(700)
    assert app.page.evaluate(FIT_JS) == []  # the 66-letter sequence and the plots fit the main area
    assert app.console_errors == []


def test_a_long_search_can_be_cancelled_and_keeps_its_best(app):
    _pick_variable_pitch(app)
    app.tab("Pitches")
    _type(app, "iterations", 100_000)
    live = _optimise(app)
    revision = app.revision()
    app.page.locator(".w-pitch-cancel button").click()
    expect(live.get_by_text("(cancelled)")).to_be_visible(timeout=30_000)
    expect(app.page.locator(".w-pitch-apply button")).to_be_enabled(timeout=30_000)  # the best so far
    expect(app.page.locator(".w-pitch-optimise button")).to_be_enabled()
    assert app.revision() == revision  # nothing applied until asked
