"""The app in real headless chromium: load, upload, annotate, speed, report, project, errors, isolation."""

import json
import re

import imageio.v3 as iio
import numpy as np
import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def _png(path, groove_columns):
    """A 120 × 640 px tread image: white contact, black circumferential grooves at the given columns."""
    image = np.full((120, 640), 255, np.uint8)
    for start in groove_columns:
        image[:, start : start + 40] = 0
    iio.imwrite(path, image)
    return path


def test_page_loads_with_results_no_console_error_and_no_outside_request(app):
    assert float(app.attr("peak")) > 0
    assert int(app.attr("regions")) == 9  # summer-4rib: 3 grooves, 4 sipes, 2 shoulder slots
    pitch = float(app.attr("pitch-hz"))
    assert pitch > 0 and f"pitch tone {pitch:.1f} Hz at " in app.status().inner_text()
    for name in ("Footprint", "Histories", "Spectra", "Tread dynamics", "Tread mechanics"):
        app.tab(name)
        app.page.locator(".bk-Canvas, canvas, table").first.wait_for(timeout=60_000)
    app.page.wait_for_timeout(1000)
    assert app.console_errors == []
    assert app.outside_requests == []
    assert "Traceback" not in app.page.content()


def test_uploading_a_png_changes_t(app, tmp_path):
    before = float(app.attr("t-mean"))
    revision = app.revision()
    app.page.locator(".w-upload-tread input[type=file]").set_input_files(str(_png(tmp_path / "mine.png", [100, 300])))
    app.wait_revision_above(revision)
    after = float(app.attr("t-mean"))
    assert after != pytest.approx(before, abs=1e-3)
    assert after == pytest.approx(1 - 80 / 640, abs=0.02)  # two 40 px grooves across 640 px, T = 0 in them


def test_clicking_a_region_and_setting_a_ratio_changes_t_and_the_table(app):
    before = float(app.attr("t-mean"))
    # groove 1 of summer-4rib is the circumferential groove at 36..44 mm across, the full 30 mm along
    app.click_data("Tread image", 40.0, 15.0)
    app.page.get_by_text("Picked region 1").wait_for(timeout=30_000)
    revision = app.revision()
    app.set_number("w-region-ratio", 0.5)
    app.page.locator(".w-apply-ratio button").click()
    app.wait_revision_above(revision)
    assert float(app.attr("t-mean")) > before + 1e-3
    expect(app.page.locator(".tabulator-row").first).to_contain_text("0.5", timeout=30_000)


def test_clicking_the_p_map_adds_a_probe_to_the_histories(app):
    app.tab("Footprint")
    app.page.wait_for_timeout(1500)
    revision = app.revision()
    app.click_data("P at step", 0.0, 0.0)  # the element at the patch centre
    app.wait_revision_above(revision)
    app.tab("Histories")
    chosen = app.page.locator(".choices__list--multiple .choices__item").filter(has_text=re.compile(r"probe \d+,\d+"))
    expect(chosen.first).to_be_visible(timeout=30_000)  # the new probe is plotted
    assert app.console_errors == []


def test_changing_the_speed_moves_the_spectral_peak(app):
    peak = float(app.attr("peak"))
    revision = app.revision()
    app.set_number("w-operating-speed", 120)
    app.wait_revision_above(revision)
    moved = float(app.attr("peak"))
    assert moved == pytest.approx(peak * 120 / 80, rel=0.05)  # a spatial excitation scales with speed


def test_report_is_exported_and_renders_offline(app, browser, tmp_path):
    with app.page.expect_download(timeout=120_000) as info:
        app.page.locator(".w-report-download button, .w-report-download a").first.click()
    path = tmp_path / "report.html"
    info.value.save_as(path)
    text = path.read_text(encoding="utf-8")
    assert "cdn.holoviz.org" not in text and "cdn.bokeh.org" not in text
    context = browser.new_context()
    offline = context.new_page()
    blocked, errors = [], []
    offline.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:", "blob:"))
                  else (blocked.append(route.request.url), route.abort()))
    offline.on("pageerror", lambda e: errors.append(str(e)))
    offline.goto(path.as_uri())
    offline.locator("canvas").first.wait_for(timeout=60_000)
    assert offline.locator("canvas").count() >= 5
    assert blocked == [] and errors == []
    assert "Validation notes" in offline.content()
    context.close()


def test_project_round_trip_restores_the_design(app, tmp_path):
    app.set_number("w-operating-speed", 100)
    app.wait_revision_above(1)
    saved_peak = app.attr("peak")
    with app.page.expect_download() as info:
        app.page.locator(".w-project-save button, .w-project-save a").first.click()
    path = tmp_path / "design.treadex.json"
    info.value.save_as(path)
    project = json.loads(path.read_text())
    assert project["format"] == "treadex-project" and project["version"] == 2
    assert project["operating"]["speed"] == pytest.approx(100 / 3.6)
    revision = app.revision()
    app.set_number("w-operating-speed", 60)
    app.wait_revision_above(revision)
    assert app.attr("peak") != saved_peak
    revision = app.revision()
    app.page.locator(".w-project-load input[type=file]").set_input_files(str(path))
    app.wait_revision_above(revision)
    assert app.attr("peak") == saved_peak


def test_a_bad_upload_keeps_the_state_and_shows_a_notification(app, tmp_path):
    before = {k: app.attr(k) for k in ("t-mean", "peak", "revision")}
    bad = tmp_path / "broken.png"
    bad.write_bytes(b"\x89PNG\r\n\x1a\n this is not an image")
    app.page.locator(".w-upload-tread input[type=file]").set_input_files(str(bad))
    note = app.page.locator(".notyf__message", has_text="broken.png")
    note.first.wait_for(timeout=30_000)
    assert "not an image" in note.first.inner_text()
    assert {k: app.attr(k) for k in ("t-mean", "peak", "revision")} == before
    assert "Traceback" not in app.page.content()


def test_a_slick_on_a_smooth_road_shows_no_peak_and_says_why(app):
    revision = app.revision()
    app.page.locator(".w-tread-pattern select").select_option("slick")
    app.wait_revision_above(revision)
    app.page.locator(".card-header").filter(has_text="Road").first.click()
    revision = app.revision()
    app.page.locator(".w-road-kind select").select_option("smooth")
    app.wait_revision_above(revision)
    assert app.attr("peak") == "" and app.attr("pitch-hz") == "" and app.attr("error") == ""
    text = app.status().inner_text()
    assert "no leading-zone peak: the leading zone's force is constant over the run" in text
    assert " Hz at " not in text


def test_two_sessions_stay_isolated(open_app):
    first, second = open_app(), open_app()
    peak = second.attr("peak")
    revision = first.revision()
    first.set_number("w-operating-speed", 150)
    first.wait_revision_above(revision)
    assert first.attr("peak") != peak
    second.page.wait_for_timeout(1500)
    assert second.attr("peak") == peak
    assert second.revision() == 1
    third = open_app()  # a new session starts from the defaults
    assert third.attr("peak") == peak
    assert first.outside_requests == second.outside_requests == third.outside_requests == []


def test_the_units_switch_relabels_the_app_and_fetches_nothing_outside(app):
    for name in ("Footprint", "Histories", "Spectra", "Tread dynamics", "Report", "Tread"):
        app.tab(name)  # every tab rendered once: hidden tabs must not fetch anything later either
        app.page.wait_for_timeout(800)
    speed = app.page.locator(".w-operating-speed")
    expect(app.page.get_by_text("Speed [km/h]").first).to_be_visible()
    revision = app.revision()
    app.page.locator(".w-operating-units button", has_text="US").click()
    app.page.locator('.treadex-status[data-units="US"]').wait_for(timeout=30_000)
    expect(app.page.get_by_text("Speed [mph]").first).to_be_visible(timeout=30_000)
    assert app.page.get_by_text("Speed [km/h]").count() == 0
    box = speed.locator("input.bk-input").first
    assert float(box.input_value()) == pytest.approx(80 / 1.609344, rel=1e-6)
    app.page.wait_for_timeout(1500)
    frame = app.plot_frame("T (Eq. 4-7)")
    assert frame["x"][1] == pytest.approx(160 / 25.4, rel=0.01)  # the image width, now in inches
    app.tab("Footprint")
    inches = [None, None]
    for _ in range(120):  # both maps redrawn in inches (a loaded machine takes longer than a fixed wait)
        inches = [(app.plot_frame(title) or {"x": [None, None]})["x"][1] for title in ("P at step", "G (global")]
        if all(x is not None and x < 20 for x in inches):
            break
        app.page.wait_for_timeout(250)
    assert inches[0] == pytest.approx(inches[1], rel=1e-6) and inches[0] == pytest.approx(70 / 25.4, rel=0.02)
    app.set_number("w-operating-speed", 60)  # an mph value, rolled in SI
    app.wait_revision_above(revision)
    assert float(app.attr("peak")) > 0 and app.attr("error") == ""
    assert app.outside_requests == [] and app.console_errors == []
