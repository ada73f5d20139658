"""The Sweep and Compare tabs in real headless chromium: a 3-point speed sweep drawn, then a change compared."""

import pytest
from playwright.sync_api import expect

from .test_fit_browser import DRAWN_JS, FIT_JS

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def test_a_sweep_is_drawn_and_a_change_is_compared_with_the_pinned_baseline(app):
    page = app.page
    app.tab("Sweep")
    values = page.locator(".w-sweep-first-values input").first
    values.fill("60:100:3")  # the default parameter: operating.speed_kmh
    values.press("Enter")
    page.locator(".w-sweep-run button").click()
    status = page.locator(".w-sweep-status")
    expect(status.get_by_text("3 of 3 points ok")).to_be_visible(timeout=60_000)
    expect(status.get_by_text("Done")).to_be_visible()
    for title in ("overall_level (leading zone) against operating.speed_kmh", "Campbell diagram"):
        page.wait_for_function(DRAWN_JS, arg=title, timeout=60_000)
    frame = app.plot_frame("overall_level (leading zone)")
    assert frame["x"][0] <= 60 and frame["x"][1] >= 100  # the line spans the speeds swept
    frame = app.plot_frame("Campbell diagram")
    assert frame["y"][1] == pytest.approx(0, abs=1) and frame["y"][0] == pytest.approx(2500, rel=0.01)  # y[0] top
    expect(page.locator(".w-sweep-download button")).to_be_enabled()
    page.wait_for_timeout(700)  # the layout settles after the last model arrives
    assert page.evaluate(FIT_JS) == []  # the heatmap's colour bar and the legend fit the main area

    app.tab("Compare")
    page.locator(".w-compare-pin button").click()
    note = page.locator(".w-compare-note")
    expect(note.get_by_text("change a setting to compare")).to_be_visible(timeout=30_000)
    revision = app.revision()
    app.set_number("w-operating-load", 5000)
    app.wait_revision_above(revision)
    assert app.attr("error") == ""
    expect(note.get_by_text("against A (the baseline)")).to_be_visible(timeout=30_000)
    tables = page.locator(".w-compare-tables")
    expect(tables.get_by_text("operating.load")).to_be_visible(timeout=30_000)
    expect(tables.get_by_text("5000 N")).to_be_visible()
    for title in ("Amplitude spectra of zone leading: A and B", "1/3-octave level change B − A, zone leading"):
        page.wait_for_function(DRAWN_JS, arg=title, timeout=60_000)
    page.wait_for_timeout(700)
    assert page.evaluate(FIT_JS) == []
    assert app.console_errors == [] and app.outside_requests == []
