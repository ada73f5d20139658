"""Render the README figures: the leading-edge spectrum of a rolling tire.

    .venv/bin/python docs/make_figures.py

Bokeh draws the plot, Debian's chromium (through Playwright) takes the PNG.
"""

import sys
import tempfile
from pathlib import Path

import numpy as np
from bokeh.io import save
from bokeh.models import Label, Span
from bokeh.plotting import figure
from bokeh.resources import INLINE

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from core import harmonic_markers, load_pattern, parametric_footprint, random_road, simulate_rolling  # noqa: E402

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def spectrum_figure():
    tread = load_pattern("summer-4rib")
    footprint = parametric_footprint(0.15, 0.16, tread.dx, tread.dy, shoulder_ratio=0.9, cop_shift=0.02)
    road = random_road(tread.circumferential_length + 0.2, 0.16, tread.dx, mpd=0.8e-3, seed=1, element_width=tread.dy)
    run = simulate_rolling(tread, footprint, road, 4000.0, 80 / 3.6)
    spectrum = run.spectrum("leading")
    plot = figure(width=900, height=420, y_axis_type="log", x_range=(0, 5000), y_range=(1e-3, 40), toolbar_location=None,
                  title="summer-4rib, 4 kN, 80 km/h, random road MPD 0.8 mm: leading-edge zone force",
                  x_axis_label="frequency [Hz]", y_axis_label="amplitude [N]")
    keep = spectrum.frequency > 0
    plot.line(spectrum.frequency[keep], np.maximum(spectrum.values[keep], 1e-4), line_width=1.5)
    for k, f in enumerate(harmonic_markers(run.pitch_frequency, 5000), start=1):
        plot.add_layout(Span(location=f, dimension="height", line_color="darkorange", line_dash="dashed"))
        plot.add_layout(Label(x=f, y=18, text=f" {k}× pitch", text_font_size="9pt", text_color="darkorange"))
    limit = run.tread_natural_frequency
    plot.add_layout(Span(location=limit, dimension="height", line_color="firebrick", line_width=2))
    plot.add_layout(Label(x=limit, y=0.002, text=f" tread f₁ = {limit:.0f} Hz (quasi-static limit)",
                          text_color="firebrick", text_font_size="9pt"))
    return plot


def screenshot(plot, path):
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as folder:
        html = Path(folder) / "figure.html"
        save(plot, html, resources=INLINE, title="figure")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 940, "height": 460})
            page.goto(html.as_uri())
            page.wait_for_selector("canvas", state="attached")
            page.wait_for_timeout(500)
            page.screenshot(path=str(path))
            browser.close()


if __name__ == "__main__":
    screenshot(spectrum_figure(), ROOT / "docs" / "spectrum.png")
    print(ROOT / "docs" / "spectrum.png")
