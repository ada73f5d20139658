"""The belt calibration in real headless chromium: upload synthetic modes, fit, apply, and the report names the fit."""

import dataclasses

import pytest
from playwright.sync_api import expect

from core import Design
from core.response.calibration import design_belt, synthetic_modes
from core.response.calibration.synthetic import modes_csv

from .test_fit_browser import DRAWN_JS

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def test_fit_apply_and_the_report(app, tmp_path):
    truth = dataclasses.replace(design_belt(Design()), mass_per_area=10.0, bending_x=7.0, bending_y=1.5,
                                bending_xy=0.8, tension_x=3.5e4, tension_y=6.0e3, foundation=1.3e6)
    path = tmp_path / "modes.csv"
    path.write_text(modes_csv(synthetic_modes(truth, max_n=30, max_m=4, noise=1e-3, seed=1)))
    page = app.page
    app.tab("Tire response")
    page.wait_for_function(DRAWN_JS, arg="Belt dispersion", timeout=120_000)
    summary = page.locator(".w-response-summary")
    expect(summary.get_by_text("chosen, not published", exact=False)).to_be_visible()
    page.locator(".w-upload-belt-modes input[type=file]").set_input_files(str(path))
    message = page.locator(".w-belt-fit-message")
    expect(message.get_by_text("124 modes", exact=False)).to_be_visible(timeout=30_000)
    mass = page.locator(".w-belt-mass input").first
    mass.fill(f"{10.0 * truth.circumference * truth.width:.4f}")
    mass.press("Enter")
    page.locator(".w-belt-fit button").first.click()
    expect(message.get_by_text("Fitted to modes.csv (RMS error", exact=False)).to_be_visible(timeout=60_000)
    table = page.locator(".w-belt-fit-table")
    expect(table.get_by_text("(held)", exact=False).first).to_be_visible()
    revision = app.revision()
    page.locator(".w-belt-apply button").first.click()
    app.wait_revision_above(revision)
    expect(summary.get_by_text("The belt fitted to modes.csv (RMS error", exact=False)).to_be_visible(timeout=120_000)
    with page.expect_download(timeout=180_000) as info:
        page.locator(".w-report-download button, .w-report-download a").first.click()
    report = tmp_path / "report.html"
    info.value.save_as(report)
    text = report.read_text(encoding="utf-8")
    assert "The belt was fitted to modes.csv (RMS error" in text and "fitted to modes.csv (RMS error" in text
    assert app.attr("error") == "" and "Traceback" not in page.content()
    assert app.console_errors == [] and app.outside_requests == []
