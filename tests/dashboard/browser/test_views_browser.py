"""What a designer sees in the browser: refused values go back in their box, a set band's warning, the 1/3-octave
levels, a zoom that survives a new result, and a report download that leaves the page fetching nothing outside."""

import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)


def _box(app, css):
    return app.page.locator(f".{css} input.bk-input").first


def test_an_upper_frequency_set_above_the_tread_limit_is_warned_of(app):
    # the opening design does not set its band (the paper's 2.5 kHz, unchecked): it opens without a warning
    card = app.page.locator(".card").filter(has=app.page.locator(".w-operating-speed"))
    card.locator(".card-header").filter(has_text="Advanced").first.click()
    revision = app.revision()
    app.set_number("w-operating-upper_frequency", 2400)  # above C/(4h) = 1832.9 Hz
    app.wait_revision_above(revision)
    note = app.page.locator(".notyf__message", has_text="upper frequency 2400 Hz lies above the tread natural")
    expect(note.first).to_be_visible(timeout=15_000)


def test_a_value_the_design_refuses_goes_back_in_its_box(app):
    app.page.locator(".card-header").filter(has_text="Footprint").first.click()
    box = _box(app, "w-footprint-width")
    box.wait_for(timeout=30_000)
    before = {key: app.attr(key) for key in ("revision", "peak")}
    app.set_number("w-footprint-width", 200)  # wider than the 160 mm tread
    note = app.page.locator(".notyf__message", has_text="wider than the tread")
    note.first.wait_for(timeout=30_000)
    expect(box).to_have_value("140", timeout=10_000)
    assert {key: app.attr(key) for key in ("revision", "peak")} == before


@pytest.mark.parametrize("typed", ["-5", "0", "1e9"])
def test_a_speed_outside_its_bounds_is_refused_aloud_and_goes_back_in_its_box(app, typed):
    revision = app.revision()
    app.set_number("w-operating-speed", typed)
    note = app.page.locator(".notyf__message", has_text="Speed")
    note.first.wait_for(timeout=30_000)
    expect(_box(app, "w-operating-speed")).to_have_value("80", timeout=10_000)
    assert app.revision() == revision and float(app.attr("peak")) > 0


def test_the_one_third_octave_levels_are_drawn_and_the_spectra_come_back(app):
    app.tab("Spectra")
    kind = app.page.locator("select").filter(has_text="1/3 octave").first
    kind.wait_for(timeout=30_000)
    kind.select_option("1/3 octave")
    app.page.wait_for_function(f"() => ({FRAME_TITLED})('1/3-octave levels')", timeout=30_000)
    kind.select_option("PSD")
    app.page.wait_for_function(f"() => ({FRAME_TITLED})('PSD of zone')", timeout=30_000)
    assert app.console_errors == []


def test_a_panned_time_window_survives_a_new_load_and_the_force_axis_follows(app):
    app.tab("Histories")
    title = "Zone and probe force histories"
    app.page.wait_for_function(f"() => ({FRAME_TITLED})('{title}')", timeout=30_000)
    app.page.wait_for_timeout(1000)
    frame = app.plot_frame(title)
    x, y = frame["left"] + frame["x0"] + frame["w"] / 2, frame["top"] + frame["y0"] + frame["h"] / 2
    app.page.mouse.move(x, y)
    app.page.mouse.down()
    app.page.mouse.move(x - frame["w"] / 4, y, steps=8)  # the pan tool: a quarter of the run later
    app.page.mouse.up()
    app.page.wait_for_timeout(1000)
    panned = app.plot_frame(title)
    assert panned["x"][0] > frame["x"][0] + 0.1 * (frame["x"][1] - frame["x"][0])
    revision = app.revision()
    app.set_number("w-operating-load", 9000)
    app.wait_revision_above(revision)
    app.page.wait_for_timeout(1500)
    after = app.plot_frame(title)
    assert after["x"] == pytest.approx(panned["x"], rel=1e-6)
    assert max(after["y"]) > 1.5 * max(panned["y"])  # the forces of 9 kN, not the window on those of 4 kN


def test_downloading_the_report_leaves_the_page_fetching_nothing_outside(app, tmp_path):
    with app.page.expect_download(timeout=120_000) as info:
        app.page.locator(".w-report-download button, .w-report-download a").first.click()
    info.value.save_as(tmp_path / "report.html")
    for name in ("Footprint", "Histories", "Spectra", "Tread"):
        app.tab(name)
        app.page.wait_for_timeout(500)
    revision = app.revision()
    app.set_number("w-operating-load", 5000)
    app.wait_revision_above(revision)
    app.page.locator(".card-header").filter(has_text="Road").first.click()
    app.page.wait_for_timeout(1500)
    assert app.outside_requests == [] and app.console_errors == []


#: A JS function: is a Bokeh plot whose title starts with the argument on the page?
FRAME_TITLED = """(title) => {
  const seen = new Set(); let found = false;
  function walk(v) {
    if (!v || seen.has(v) || found) return; seen.add(v);
    if (v.model && v.model.title && String(v.model.title.text).startsWith(title)) { found = true; return; }
    for (const k of (v.child_views || [])) walk(k);
  }
  for (const root of Object.values(Bokeh.index)) walk(root);
  return found;
}"""


def _refused_in_the_browser(app, name, send):
    """``send()`` offers a file above the limit; it is refused by name and limit, and the session goes on."""
    before = {key: app.attr(key) for key in ("revision", "peak")}
    send()
    note = app.page.locator(".notyf__message", has_text="15 MB limit")
    note.first.wait_for(timeout=10_000)  # the file never travels: seconds, not the time to send 64 MB
    assert name in note.first.inner_text() and "64.0 MB" in note.first.inner_text()
    assert {key: app.attr(key) for key in ("revision", "peak")} == before
    assert app.page.get_by_text("Server connection lost").count() == 0
    revision = app.revision()  # the session is still there and computes
    app.set_number("w-operating-speed", 90)
    app.wait_revision_above(revision)


@pytest.mark.timing  # refused within 10 s: a deadline
def test_an_upload_above_the_limit_is_refused_before_it_travels_and_the_page_stays(app, tmp_path):
    big = tmp_path / "big.png"
    # 64 MB: twice the server's WebSocket message limit, so the page's connection would drop had it been sent
    big.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(64 * 2**20 - 8))
    _refused_in_the_browser(
        app, "big.png", lambda: app.page.locator(".w-upload-tread input[type=file]").set_input_files(str(big)))
    expect(app.page.locator(".w-upload-tread .sized-upload-name")).to_have_text("or drop it here")


@pytest.mark.timing  # refused within 10 s: a deadline
def test_a_dropped_file_above_the_limit_is_refused_before_it_travels(app):
    def drop():
        files = app.page.evaluate_handle("""() => {
          const transfer = new DataTransfer();
          transfer.items.add(new File([new ArrayBuffer(64 * 2 ** 20)], "dropped.tif", {type: "image/tiff"}));
          return transfer;
        }""")
        app.page.locator(".w-upload-tread .sized-upload").dispatch_event("drop", {"dataTransfer": files})

    _refused_in_the_browser(app, "dropped.tif", drop)
