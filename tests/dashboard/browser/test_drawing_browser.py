"""A CAD drawing through the Tread upload in real headless chromium: T from its outlines, the outlines drawn over T
by role, and a bad drawing refused in a notification that names the entity, the tread kept."""

import io

import ezdxf
import pytest
from playwright.sync_api import expect

from core.design import TreadDesign
from core.simulation import build_tread
from core.tread.cad import drawing_metadata
from dashboard import plots

pytestmark = pytest.mark.filterwarnings(
    # pytest-playwright's own event loop plumbing, not ours
    "ignore::DeprecationWarning:pytest_playwright.*",
)

TITLE = "Tread drawing: T per element and the outlines"

#: The lines (MultiLine glyphs) of the Bokeh plot whose title starts with ``title``: count, colours, extent across.
PLOT_LINES_JS = """(title) => {
  const seen = new Set(); let found = null;
  function walk(v) {
    if (!v || seen.has(v) || found) return; seen.add(v);
    if (v.model && v.model.title && String(v.model.title.text).startsWith(title) && v.model.renderers) {
      found = {lines: 0, colours: [], low: Infinity, high: -Infinity};
      for (const r of v.model.renderers) {
        if (!r.glyph || r.glyph.type !== "MultiLine") continue;
        const source = r.data_source;
        const data = source.data instanceof Map ? Object.fromEntries(source.data) : source.data;
        found.lines += data.xs.length;
        for (const xs of data.xs) for (const x of xs) {
          found.low = Math.min(found.low, x); found.high = Math.max(found.high, x);
        }
        if (data.color) found.colours.push(...new Set(Array.from(data.color)));
      }
      return;
    }
    for (const k of (v.child_views || [])) walk(k);
  }
  for (const root of Object.values(Bokeh.index)) walk(root);
  return found;
}"""


def _lines(app, timeout_ms=120_000):
    """The drawing's lines on the Tread tab, once drawn."""
    waited = 0
    while True:
        found = app.page.evaluate(PLOT_LINES_JS, TITLE)
        if found is not None and found["lines"] > 0:
            return found
        assert waited < timeout_ms, "no drawing plot with outlines on the Tread tab"
        app.page.wait_for_timeout(250)
        waited += 250


def _open_outline_dxf(path):
    """A DXF whose one TREAD outline stops 1 mm short of closing (LWPOLYLINE, handle returned)."""
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4  # mm
    doc.layers.add("TREAD")
    entity = doc.modelspace().add_lwpolyline([(0, 0), (160, 0), (160, 30), (0, 30), (0, 1)],
                                             dxfattribs={"layer": "TREAD"})
    text = io.StringIO()
    doc.write(text)
    path.write_text(text.getvalue())
    return entity.dxf.handle


def test_a_library_drawing_uploads_and_its_outlines_are_drawn_over_t(app, tmp_path):
    meta = drawing_metadata("block-tiebar-pitch")
    with open(meta["path"], "rb") as file:
        data = file.read()
    # the tread the app makes of it: the drawn pitch around the band the form shows (the opening pattern's)
    form = TreadDesign().resolved()
    expected = build_tread(TreadDesign.from_drawing("block-tiebar-pitch.dxf", data, **{
        name: getattr(form, name) for name in ("element_size", "rib_factor_law", "it_threshold", "band",
                                                "tire_size", "circumference")}))
    rings = expected.drawing.outline_rings()
    # the status line is out of the page while the server draws the new tread (over 30 s on a loaded machine)
    app.page.set_default_timeout(120_000)
    revision = app.revision()
    app.page.locator(".w-upload-tread input[type=file]").set_input_files(meta["path"])
    app.wait_revision_above(revision, timeout=180_000)
    assert app.attr("error") == ""
    assert float(app.attr("t-mean")) == pytest.approx(expected.pattern.t_mean, rel=1e-6)
    expect(app.page.locator(".w-upload-tread .sized-upload-name")).to_have_text("block-tiebar-pitch.dxf")
    app.tab("Tread")
    lines = _lines(app)
    assert lines["lines"] == len(rings)  # every ring of every pitch
    assert set(lines["colours"]) == {plots.ROLE_COLOURS[role] for role in ("contact", "void", "rib")}
    assert lines["low"] == pytest.approx(0.0, abs=1e-6) and lines["high"] == pytest.approx(160.0, abs=1e-6)  # mm
    assert app.console_errors == [] and app.outside_requests == []
    assert "Traceback" not in app.page.content()


def test_an_open_outline_is_a_notification_naming_the_entity_and_the_tread_stays(app, tmp_path):
    handle = _open_outline_dxf(tmp_path / "open.dxf")
    before = {name: app.attr(name) for name in ("revision", "peak", "t-mean")}
    app.page.locator(".w-upload-tread input[type=file]").set_input_files(str(tmp_path / "open.dxf"))
    note = app.page.locator(".notyf__message", has_text="open.dxf")
    note.first.wait_for(timeout=60_000)
    message = note.first.inner_text()
    assert f"LWPOLYLINE #{handle} on layer 'TREAD'" in message and "a gap of 1 mm" in message
    expect(app.status()).to_have_attribute("data-error", message, timeout=10_000)
    app.page.wait_for_timeout(1000)  # a late recompute would show here
    assert {name: app.attr(name) for name in ("revision", "peak", "t-mean")} == before
    app.tab("Tread")
    assert app.page.evaluate(PLOT_LINES_JS, TITLE) is None  # still the library pattern's image, no drawing
    assert "Traceback" not in app.page.content()
