"""Every tab fits a laptop's and a desktop's window: nothing wider than the main area, no plot title cut."""

import pytest

from .conftest import AppPage

pytestmark = [
    pytest.mark.filterwarnings(
        # pytest-playwright's own event loop plumbing, not ours
        "ignore::DeprecationWarning:pytest_playwright.*",
    ),
    # the layout is read 700 ms after the last plot has drawn: run alone (`make test`'s serial run)
    pytest.mark.timing,
]

#: Window sizes a designer opens the app in: a 1366 × 768 laptop and a 1920 × 1080 desktop.
SIZES = [(1366, 768), (1920, 1080)]
#: Each tab and what shows once it has drawn: a plot's title start, or a text.
TABS = {"Tread": "Tread image", "Footprint": "P at step", "Histories": "Zone and probe",
        "Spectra": "Amplitude spectrum", "Pitches": "Order coefficients", "Sweep": "Run a sweep",
        "Tread dynamics": "text:Wave speed C",
        "Tread mechanics": "FRF phase", "Tire response": "Spindle force",
        "Report": "text:Validation notes"}

#: What does not fit in the main area (the sidebar's right edge to the window's): every element, through
#: Panel's shadow roots, must lie inside it and show all of its content; every plot title must fit its plot.
FIT_JS = """() => {
  const main = document.querySelector('#main');
  const box = main.getBoundingClientRect();
  const problems = [];
  const name = (el) => {
    const cls = typeof el.className === 'string' ? el.className.split(' ').filter(Boolean).slice(0, 3).join('.') : '';
    return `${el.tagName.toLowerCase()}${cls ? '.' + cls : ''}`;
  };
  if (main.scrollWidth > main.clientWidth + 1) {
    problems.push(`the main area scrolls sideways (${main.scrollWidth} px in ${main.clientWidth} px)`);
  }
  // the main area itself may grow past the window to hold a row too wide for it: the page then scrolls
  const page = document.documentElement;
  if (box.right > page.clientWidth + 1) {
    problems.push(`the main area ends at ${Math.round(box.right)} px, past the window's ${page.clientWidth} px`);
  }
  if (page.scrollWidth > page.clientWidth + 1) {
    problems.push(`the page scrolls sideways (${page.scrollWidth} px in ${page.clientWidth} px)`);
  }
  const visit = (el) => {
    const r = el.getBoundingClientRect();
    const frame = el.classList && el.classList.contains('bk-CartesianFrame');
    if (r.width >= 1 && r.height >= 1 && getComputedStyle(el).visibility !== 'hidden') {
      if (r.right > box.right + 1 || r.left < box.left - 1) {
        problems.push(`${name(el)} spans ${Math.round(r.left)}..${Math.round(r.right)} px, the main area `
                      + `${Math.round(box.left)}..${Math.round(box.right)} px`);
        return;  // its children would say the same
      }
      const overflow = getComputedStyle(el).overflowX;
      if (!frame && ['auto', 'scroll', 'hidden', 'clip'].includes(overflow) && el.scrollWidth > el.clientWidth + 1) {
        problems.push(`${name(el)} holds ${el.scrollWidth} px in ${el.clientWidth} px`);
      }
    }
    if (frame) return;  // a plot frame clips its renderers by design; what they draw lies on the canvas
    if (el.shadowRoot) for (const child of el.shadowRoot.children) visit(child);
    for (const child of el.children) visit(child);
  };
  for (const child of main.children) visit(child);
  const context = document.createElement('canvas').getContext('2d');
  const seen = new Set();
  const titles = (v) => {
    if (!v || seen.has(v)) return;
    seen.add(v);
    if (v.frame && v.model && v.model.title && v.model.title.text && v.el.isConnected) {
      const t = v.model.title;
      context.font = `${t.text_font_style} ${t.text_font_size} ${t.text_font}`;
      const need = v.frame.bbox.x0 + context.measureText(t.text).width;
      const have = v.el.getBoundingClientRect().width;
      if (have > 0 && need > have + 1) {
        problems.push(`the title "${t.text}" needs ${Math.round(need)} px of its plot's ${Math.round(have)} px`);
      }
    }
    for (const k of (v.child_views || [])) titles(k);
  };
  for (const root of Object.values(Bokeh.index)) titles(root);
  return problems;
}"""

#: True once a connected Bokeh plot's title starts with the given text.
DRAWN_JS = """(title) => {
  const seen = new Set(); let found = false;
  function walk(v) {
    if (!v || seen.has(v) || found) return; seen.add(v);
    if (v.model && v.model.title && String(v.model.title.text).startsWith(title) && v.el.isConnected
        && v.el.getBoundingClientRect().width > 0) { found = true; return; }
    for (const k of (v.child_views || [])) walk(k);
  }
  for (const root of Object.values(Bokeh.index)) walk(root);
  return found;
}"""


def _wait_drawn(app, shows):
    if shows.startswith("text:"):
        app.page.get_by_text(shows[5:]).first.wait_for(timeout=60_000)
    else:
        app.page.wait_for_function(DRAWN_JS, arg=shows, timeout=90_000)
    app.page.wait_for_timeout(700)  # the layout settles after the last model arrives


@pytest.mark.parametrize("width, height", SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_every_tab_fits_the_window(browser, app_url, tmp_path, width, height):
    context = browser.new_context(viewport={"width": width, "height": height})
    try:
        app = AppPage(context.new_page(), app_url)
        misfits = {}
        for tab, shows in TABS.items():
            app.tab(tab)
            _wait_drawn(app, shows)
            problems = app.page.evaluate(FIT_JS)
            if problems:
                shot = tmp_path / f"{width}x{height}-{tab.replace(' ', '_')}.png"
                app.page.screenshot(path=str(shot))
                misfits[tab] = problems[:5] + [f"(screenshot: {shot})"]
        assert misfits == {}
        assert app.console_errors == [] and app.outside_requests == []
    finally:
        context.close()
