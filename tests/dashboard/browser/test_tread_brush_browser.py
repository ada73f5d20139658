"""The Tread tab's brush in real headless chromium: a freehand erase stroke drawn with the mouse changes T, undo
restores it."""

import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def _page_point(frame, x, y):
    """Page coordinates of data point (x, y) of a plot frame (y[0] is at the top)."""
    px = frame["left"] + frame["x0"] + (x - frame["x"][0]) / (frame["x"][1] - frame["x"][0]) * frame["w"]
    py = frame["top"] + frame["y0"] + (y - frame["y"][0]) / (frame["y"][1] - frame["y"][0]) * frame["h"]
    return px, py


def test_a_freehand_stroke_erases_contact_and_undo_brings_it_back(app):
    page = app.page
    page.locator(".w-tread-brush button").filter(has_text="erase").click()
    page.wait_for_timeout(1500)  # the image is drawn again with the freehand tool active
    before, revision = float(app.attr("t-mean")), app.revision()
    frame = app.plot_frame("Tread image")
    assert frame is not None
    # across the land between the grooves of summer-4rib, 5 mm down from the image's top
    start, end = _page_point(frame, 10.0, 5.0), _page_point(frame, 30.0, 5.0)
    page.mouse.move(*start)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(start[0] + (end[0] - start[0]) * k / 10, start[1])
    page.mouse.up()
    page.wait_for_timeout(800)  # the drawn path reaches the server
    page.locator(".w-brush-apply button").click()
    app.wait_revision_above(revision)
    erased = float(app.attr("t-mean"))
    assert erased < before - 1e-3 and app.attr("error") == ""
    expect(page.get_by_text("1 brush stroke", exact=False)).to_be_visible(timeout=30_000)
    revision = app.revision()
    page.locator(".w-brush-undo button").click()
    app.wait_revision_above(revision)
    assert float(app.attr("t-mean")) == pytest.approx(before, abs=1e-9)
    assert "Traceback" not in page.content() and app.console_errors == []
