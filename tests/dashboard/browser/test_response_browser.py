"""The Tire response tab in real headless chromium: the belt's response drawn, a belt setting applied."""

import pytest
from playwright.sync_api import expect

from .test_fit_browser import DRAWN_JS

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)

TITLES = ("Belt dispersion", "Modal excitation", "Belt radial velocity", "Belt velocity, 1/3-octave", "Spindle force")


def test_the_tire_response_tab_draws_the_belts_response_and_takes_its_settings(app):
    page = app.page
    app.tab("Tire response")
    for title in TITLES:
        page.wait_for_function(DRAWN_JS, arg=title, timeout=90_000)
    summary = page.locator(".w-response-summary")
    for text in ("modes summed", "re 1e-9 m/s", "re 1 pW"):  # Panel's shadow DOM: locators, not inner_text
        expect(summary.get_by_text(text, exact=False).first).to_be_visible()
    status = page.locator(".w-response-status")
    expect(status.get_by_text("plate belt", exact=False)).to_be_visible()
    revision = app.revision()
    page.locator(".w-belt-model select").select_option("ring")
    app.wait_revision_above(revision)
    expect(status.get_by_text("ring belt", exact=False)).to_be_visible(timeout=60_000)
    frame = app.plot_frame("Belt dispersion")
    # y[0] is the top: the lines kept reach the upper edge of the 2 kHz band, 2000·2^(1/6) Hz
    assert frame["y"][1] == pytest.approx(0, abs=1) and frame["y"][0] == pytest.approx(2000 * 2 ** (1 / 6), rel=0.01)
    assert app.attr("error") == "" and "Traceback" not in page.content() and app.console_errors == []
