"""The sidebar's footprint and road uploads in real headless chromium: good files change the run, bad ones don't."""

import io
import json
import re

import numpy as np
import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)

#: Default operating speed of the app [m/s] (80 km/h).
SPEED = 80 / 3.6
#: Title start of the Footprint tab's G map.
G_TITLE = "G (global distribution"

#: The image (values and shape) of the Bokeh plot whose title starts with ``title``, or null.
PLOT_IMAGE_JS = """(title) => {
  const seen = new Set(); let found = null;
  function walk(v) {
    if (!v || seen.has(v) || found) return; seen.add(v);
    if (v.model && v.model.title && String(v.model.title.text).startsWith(title) && v.model.renderers) {
      for (const r of v.model.renderers) {
        const source = r.data_source; if (!source) continue;
        const data = source.data instanceof Map ? Object.fromEntries(source.data) : source.data;
        if (!data.image) continue;
        const image = data.image[0];
        if (Array.isArray(image)) {  // a list of rows
          found = {shape: [image.length, image[0].length], values: image.flat().map(Number)};
        } else {  // a typed NDArray
          found = {shape: Array.from(image.shape), values: Array.from(image, Number)};
        }
        return;
      }
    }
    for (const k of (v.child_views || [])) walk(k);
  }
  for (const root of Object.values(Bokeh.index)) walk(root);
  return found;
}"""


def _front_half_csv(path):
    """A 60 × 40 pressure grid (row 0 = leading edge): pressure 1 in rows 0..29, columns 5..34; zero elsewhere."""
    grid = np.zeros((60, 40))
    grid[:30, 5:35] = 1.0
    path.write_text("\n".join(",".join(f"{v:g}" for v in row) for row in grid) + "\n")
    return path


def _ridged_npy(path, wavelength_mm=20.0, amplitude_mm=2.0):
    """A 4 m × 0.2 m road in mm (load_road's .npy unit), 1 mm samples: ridges across the road every
    ``wavelength_mm``."""
    along = np.arange(4000) * 1.0  # mm, at the default 1 mm file spacing
    profile = amplitude_mm * np.sin(2 * np.pi * along / wavelength_mm)
    buffer = io.BytesIO()
    np.save(buffer, np.repeat(profile[:, None], 200, axis=1))
    path.write_bytes(buffer.getvalue())
    return path


def _open_card(app, title):
    """Expand a collapsed sidebar card (Footprint and Road start collapsed)."""
    app.page.locator(".card-header").filter(has_text=title).first.click()


def _state(app):
    return {k: app.attr(k) for k in ("revision", "peak", "t-mean")}


def _g_halves(app):
    """Sum of the G map shown on the Footprint tab over the leading (top) and trailing (bottom) half rows."""
    image = app.page.evaluate(PLOT_IMAGE_JS, G_TITLE)
    assert image is not None, "no G map on the Footprint tab"
    rows, cols = image["shape"]
    g = np.asarray(image["values"], float).reshape(rows, cols)  # Bokeh's image row 0 is at the bottom
    return float(g[rows // 2 :].sum()), float(g[: rows // 2].sum())


def _wait_g_halves(app, changed_from=None, timeout_ms=60_000):
    """The G map's (leading, trailing) sums, once drawn (and different from ``changed_from`` if given)."""
    waited = 0
    while True:
        try:
            halves = _g_halves(app)
        except AssertionError:
            halves = None
        if halves is not None and halves != changed_from:
            return halves
        assert waited < timeout_ms, f"G map not drawn or unchanged from {changed_from}"
        app.page.wait_for_timeout(200)
        waited += 200


def test_uploading_a_measured_pressure_map_becomes_the_footprint(app, tmp_path):
    app.tab("Footprint")
    leading, trailing = _wait_g_halves(app)
    assert leading == pytest.approx(trailing, rel=1e-6) and leading > 0  # parametric default: symmetric fore/aft
    before = _state(app)
    _open_card(app, "Footprint")
    kind = app.page.locator(".w-footprint-kind select")
    expect(kind).to_have_value("parametric", timeout=30_000)
    csv = _front_half_csv(tmp_path / "front.csv")
    app.page.locator(".w-upload-footprint input[type=file]").set_input_files(str(csv))
    app.wait_revision_above(int(before["revision"]))
    expect(kind).to_have_value("measured", timeout=30_000)
    assert app.attr("error") == ""
    assert app.attr("peak") != before["peak"]  # the leading-zone force follows the new footprint
    assert app.attr("t-mean") == before["t-mean"]  # the tread is untouched
    expect(app.page.locator(".w-upload-footprint .sized-upload-name")).to_have_text("front.csv")
    leading, trailing = _wait_g_halves(app, changed_from=(leading, trailing))
    assert trailing == 0.0  # no pressure behind the centre: the map's rear half is empty
    assert leading > 0
    assert "Traceback" not in app.page.content()


def test_uploading_a_road_height_file_becomes_the_road(app, tmp_path):
    before = _state(app)
    wavelength = 0.020  # m
    assert float(before["peak"]) != pytest.approx(SPEED / wavelength, rel=0.1)  # the random default peaks elsewhere
    _open_card(app, "Road")
    kind = app.page.locator(".w-road-kind select")
    expect(kind).to_have_value("random", timeout=30_000)
    app.page.locator(".w-upload-road input[type=file]").set_input_files(
        str(_ridged_npy(tmp_path / "ridges.npy", wavelength_mm=wavelength * 1e3)))
    app.wait_revision_above(int(before["revision"]))
    expect(kind).to_have_value("file", timeout=30_000)
    assert app.attr("error") == ""
    assert float(app.attr("peak")) == pytest.approx(SPEED / wavelength, rel=0.02)  # ridges every 20 mm at 80 km/h
    assert app.attr("t-mean") == before["t-mean"]
    # the file has no coordinates: its samples are "File spacing [mm]" apart; 2 mm doubles the wavelength
    road_card = app.page.locator(".card").filter(has=app.page.locator(".w-upload-road"))
    road_card.locator(".card-header").filter(has_text="Advanced").first.click()
    revision = app.revision()
    app.set_number("w-road-file_spacing", 2)
    app.wait_revision_above(revision)
    assert app.attr("error") == ""
    assert float(app.attr("peak")) == pytest.approx(SPEED / (2 * wavelength), rel=0.02)
    assert "Traceback" not in app.page.content()


#: A corrupt upload per input file: (file name, bytes, sidebar card, widget, message, kind shown after).
CORRUPT_UPLOADS = {
    "pressure map": ("smudged.csv", b"1,2,x\n3,,4\nnot a grid\n", "Footprint", "footprint", "not a numeric grid",
                     "parametric"),
    "road file": ("garbled.npy", b"not a numpy file", "Road", "road", "not a .npy file", "random"),
    # the probe: a binary file as a road CSV stayed in the state, and every later change was refused
    "binary road csv": ("binary.csv", bytes(range(256)) * 64, "Road", "road", "not UTF-8 text", "random"),
    # the probe: an upload named '..' (IsADirectoryError) made later changes silently ignored
    "road named ..": ("..", b"1,2\n3,4\n", "Road", "road", "..", "random"),
}


@pytest.mark.parametrize("case", CORRUPT_UPLOADS)
def test_a_corrupt_upload_keeps_the_state_and_names_the_file(app, case):
    name, content, card, widget, message, kind = CORRUPT_UPLOADS[case]
    before = _state(app)
    _open_card(app, card)
    app.page.locator(f".w-upload-{widget} input[type=file]").set_input_files(
        {"name": name, "mimeType": "application/octet-stream", "buffer": content})
    note = app.page.locator(".notyf__message", has_text=name)
    note.first.wait_for(timeout=30_000)
    assert message in note.first.inner_text()
    expect(app.status()).to_have_attribute("data-error", note.first.inner_text(), timeout=10_000)
    app.page.wait_for_timeout(1000)  # a late recompute would show here
    assert _state(app) == before
    expect(app.page.locator(f".w-{widget}-kind select")).to_have_value(kind)  # the selection went back
    expect(app.page.locator(f".w-upload-{widget} .sized-upload-name")).to_have_text("or drop it here")  # not in use
    assert "Traceback" not in app.page.content()
    revision = app.revision()  # no bad file stays in the state: the next change is computed
    app.set_number("w-operating-speed", 90)
    app.wait_revision_above(revision)
    assert app.attr("error") == "" and app.attr("peak") != before["peak"]


def test_a_project_with_an_unknown_section_applies_nothing(app, tmp_path):
    from core.design import Design

    project = json.loads(Design().replace("operating.speed", 150 / 3.6).to_json())
    project["colour"] = {"hue": 1}  # the probe: the speed box showed 150 while the results stayed at 80
    path = tmp_path / "unknown.treadex.json"
    path.write_text(json.dumps(project))
    before = _state(app)
    app.page.locator(".w-project-load input[type=file]").set_input_files(str(path))
    note = app.page.locator(".notyf__message", has_text="colour")
    note.first.wait_for(timeout=30_000)
    assert "unknown.treadex.json" in note.first.inner_text()
    app.page.wait_for_timeout(1000)
    assert _state(app) == before
    expect(app.page.locator(".w-operating-speed input.bk-input").first).to_have_value("80")


#: A file name that is markup: shown anywhere as HTML it would make an element and run ``alert``.
MARKUP = "<img src=x onerror=alert(1)>"


def _road_project(path):
    """A project whose road is an embedded height file named like markup (1 mm ridges every 20 mm)."""
    from core.design import Design, EmbeddedFile

    heights = _ridged_npy(path.with_suffix(".npy")).read_bytes()
    design = Design().replace({"road.kind": "file", "road.file": EmbeddedFile(MARKUP + ".npy", heights),
                               "road.file_spacing": 1e-3})
    path.write_text(design.to_json())
    return path


#: Per input: (upload widget's class, sidebar card to open or None, extension, bytes that input refuses, a good
#: file's maker (path -> path), where the name of the file in use is shown).
MARKUP_UPLOADS = {
    "tread image": ("upload-tread", None, ".png", b"\x89PNG\r\n\x1a\n not an image",
                    lambda path: _png(path), ".w-upload-tread .sized-upload-name"),
    "pressure map": ("upload-footprint", "Footprint", ".csv", b"1,2,x\n", _front_half_csv, ".w-footprint-file"),
    "road file": ("upload-road", "Road", ".npy", b"not a numpy file", _ridged_npy, ".w-road-file"),
    "project": ("project-load", None, ".json", b'{"format": "treadex-project", "version": 2, ',
                _road_project, ".w-road-file"),
}


def _png(path):
    """A 640 × 120 white tread image with one black groove."""
    import imageio.v3 as iio

    image = np.full((120, 640), 255, np.uint8)
    image[:, 100:140] = 0
    buffer = io.BytesIO()
    iio.imwrite(buffer, image, extension=".png")
    path.write_bytes(buffer.getvalue())
    return path


@pytest.mark.parametrize("case", MARKUP_UPLOADS)
def test_a_file_named_like_markup_is_shown_as_text_and_runs_nothing(app, tmp_path, case):
    widget, card, extension, bad, good, shown_in = MARKUP_UPLOADS[case]
    dialogs = []
    app.page.on("dialog", lambda dialog: (dialogs.append(dialog.message), dialog.dismiss()))
    if card:
        _open_card(app, card)
    upload = app.page.locator(f".w-{widget} input[type=file]")
    refused = tmp_path / "refused"
    refused.mkdir()
    (refused / (MARKUP + extension)).write_bytes(bad)
    upload.set_input_files(str(refused / (MARKUP + extension)))
    note = app.page.locator(".notyf__message", has_text="onerror")
    note.first.wait_for(timeout=30_000)
    assert MARKUP + extension in note.first.inner_text()  # the name as text
    expect(app.status()).to_have_attribute("data-error", re.compile(re.escape(MARKUP + extension)), timeout=10_000)
    revision = app.revision()
    if case == "project":  # the project's embedded road file is named like markup
        upload.set_input_files(str(good(tmp_path / "ridges.treadex.json")))
        name = MARKUP + ".npy"
        _open_card(app, "Road")
    else:
        name = MARKUP + extension
        upload.set_input_files(str(good(tmp_path / name)))
    app.wait_revision_above(revision)
    assert app.attr("error") == ""
    expect(app.page.locator(shown_in).get_by_text(name, exact=False).first).to_be_visible(timeout=10_000)
    app.page.wait_for_timeout(1000)  # an injected onerror would have fired by now
    assert app.page.locator("img[src=x]").count() == 0  # no element made of the name, in any shadow root
    assert dialogs == [] and app.console_errors == []
