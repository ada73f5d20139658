"""The half-space contact model in real headless chromium: solved in the background with progress, the server free
meanwhile, cancellable, and R of both models side by side on the Footprint tab."""

import pytest
from playwright.sync_api import expect

from .test_fit_browser import DRAWN_JS

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def _open_road_card(app):
    app.page.locator(".card-header").filter(has_text="Road").first.click()
    app.page.locator(".w-road-contact select").wait_for(timeout=30_000)


def _coarse(app):
    """A 2 mm grid: the half-space strip of one revolution solves in a few seconds."""
    revision = app.revision()
    app.set_number("w-tread-element_size", 2)
    app.wait_revision_above(revision)


def test_a_half_space_design_solves_in_the_background_and_both_models_show_side_by_side(app):
    page = app.page
    _coarse(app)
    _open_road_card(app)
    revision, peak = app.revision(), app.attr("peak")
    page.locator(".w-road-contact select").select_option("halfspace")
    message = page.locator(".w-solving-message")
    expect(message.get_by_text("half-space contact")).to_be_visible(timeout=30_000)
    expect(page.locator(".w-solving-cancel button")).to_be_visible()
    assert app.revision() == revision and app.attr("peak") == peak  # the design in force is still shown
    app.wait_revision_above(revision, timeout=120_000)
    expect(message).to_be_hidden()
    assert app.attr("error") == "" and app.attr("peak") != peak

    app.tab("Footprint")
    page.locator(".w-contact-compare button").click()
    table = page.locator(".w-contact-table")
    expect(table.get_by_text("elastic half-space")).to_be_visible(timeout=60_000)
    expect(table.get_by_text("contact [% of the patch]")).to_be_visible()
    for title in ("R, Winkler bedding", "R, elastic half-space"):
        page.wait_for_function(DRAWN_JS, arg=title, timeout=60_000)
    winkler, halfspace = app.plot_frame("R, Winkler bedding"), app.plot_frame("R, elastic half-space")
    assert winkler["left"] < halfspace["left"] and abs(winkler["top"] - halfspace["top"]) < 5  # side by side
    assert "Traceback" not in page.content() and app.console_errors == []


def test_the_server_is_free_during_a_solve_and_a_cancelled_one_leaves_the_design_in_force(app, open_app):
    page = app.page
    _open_road_card(app)  # the 1 mm opening design: its half-space solve takes tens of seconds
    revision, peak = app.revision(), app.attr("peak")
    page.locator(".w-road-contact select").select_option("halfspace")
    message = page.locator(".w-solving-message")
    expect(message.get_by_text("half-space contact")).to_be_visible(timeout=30_000)
    other = open_app()  # another session loads and computes while the solve runs
    assert other.attr("peak") and other.attr("error") == ""
    expect(message).to_be_visible()  # still solving: the server was not held by it
    page.locator(".w-solving-cancel button").click()
    note = page.locator(".notyf__message", has_text="cancelled")
    expect(note.first).to_be_visible(timeout=30_000)
    assert "the design in force is unchanged" in note.first.inner_text()
    expect(message).to_be_hidden()
    expect(page.locator(".w-road-contact select")).to_have_value("winkler")
    page.wait_for_timeout(1000)
    assert app.revision() == revision and app.attr("peak") == peak
