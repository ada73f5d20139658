"""Render the manual's figures: the leading-edge spectrum of the app's opening design, and a pitch sequence
before and after optimisation (docs/pitch.md).

    .venv/bin/python docs/make_figures.py

The design is ``Design()`` (what the app opens with and ``treadex roll --project
design.treadex.json`` runs): summer-4rib at 1 mm elements, 4 kN, 80 km/h, a random road
of MPD 0.8 mm. It is simulated through the one path, ``core.simulation.simulate``; Bokeh
draws the spectrum with the markers ``core.spectra.spectrum_markers`` gives, and Debian's
chromium (through Playwright, never ``playwright install``) takes the PNG.
"""

import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from core import Design, simulate  # noqa: E402
from core.spectra import NYQUIST, PITCH_HARMONICS, QUASI_STATIC_LIMIT, spectrum_markers  # noqa: E402

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
#: Top of the plotted band [Hz].
TOP = 5000.0
FIGURE = ROOT / "docs" / "spectrum.png"
PITCH_FIGURE = ROOT / "docs" / "pitch.png"


def spectrum_simulation(design=None):
    """The simulation the figure shows (its notes, e.g. the quasi-static warning, are kept, not printed)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # listed in Simulation.notes
        return simulate(Design() if design is None else design)


def spectrum_figure(simulation):
    """The leading-edge zone force's amplitude spectrum with the pitch harmonics and the quasi-static limit."""
    from bokeh.models import Label, Span
    from bokeh.plotting import figure

    design, run = simulation.design, simulation.run
    spectrum = run.spectrum("leading")
    title = (f"{design.tread.name}, {design.operating.load / 1e3:g} kN, {design.operating.speed * 3.6:g} km/h, "
             f"{design.road.kind} road MPD {design.road.mpd * 1e3:g} mm: leading-edge zone force")
    plot = figure(width=900, height=420, y_axis_type="log", x_range=(0, TOP), y_range=(1e-3, 40),
                  toolbar_location=None, title=title, x_axis_label="frequency [Hz]", y_axis_label="amplitude [N]")
    keep = spectrum.frequency > 0
    plot.line(spectrum.frequency[keep], np.maximum(spectrum.values[keep], 1e-4), line_width=1.5)
    marks = spectrum_markers(run, TOP)
    for k, f in enumerate(marks.get(PITCH_HARMONICS, []), start=1):
        plot.add_layout(Span(location=f, dimension="height", line_color="darkorange", line_dash="dashed"))
        plot.add_layout(Label(x=f, y=18, text=f" {k}× pitch", text_font_size="9pt", text_color="darkorange"))
    limit = marks[QUASI_STATIC_LIMIT][0]
    plot.add_layout(Span(location=limit, dimension="height", line_color="firebrick", line_width=2))
    plot.add_layout(Label(x=limit, y=0.002, text=f" tread f₁ = {limit:.0f} Hz (quasi-static limit)",
                          text_color="firebrick", text_font_size="9pt"))
    if marks[NYQUIST][0] <= TOP:
        plot.add_layout(Span(location=marks[NYQUIST][0], dimension="height", line_color="grey"))
    return plot


def pitch_design():
    """The variable-pitch library tread (66 pitches) on a smooth road: only the tread excites."""
    from core.design import TreadDesign

    return Design().replace({"tread": TreadDesign(pattern="variable-pitch"), "road.kind": "smooth"})


def pitch_comparison(design, seed=1, iterations=1500):
    """The design's sequence and the one ``optimise`` finds under a max run of 4, both rolled."""
    from core.pitch import compare_sequences, rules_of
    from core.tread.pitch_search import optimise

    result = optimise(rules_of(design, max_run=4), seed=seed, restarts=2, iterations=iterations)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the runs' notes are the same as the spectrum figure's
        return compare_sequences(design, result.sequence), result


def pitch_figure(comparison):
    """Two rows: the order coefficients c_h of both sequences, and the rolled leading-zone force by order."""
    from bokeh.layouts import column
    from bokeh.plotting import figure

    n = comparison.analysis_before.n_pitches
    lo, hi = comparison.analysis_before.orders
    orders = np.arange(lo, hi + 1)
    top = figure(width=900, height=300, x_range=(lo, hi), toolbar_location=None, y_axis_label="c_h [-]",
                 title=f"Order coefficients of the {n}-pitch sequence: tonal peak "
                       f"{comparison.analysis_before.tonal_peak:.3f} before, {comparison.analysis_after.tonal_peak:.3f}"
                       " after (max run 4)")
    bottom = figure(width=900, height=300, x_range=top.x_range, toolbar_location=None, x_axis_label="order [1/rev]",
                    y_axis_label="amplitude [N]", title="Rolled leading-zone force of the tread on a smooth road, "
                                                       "one revolution (one line per order)")
    for label, colour, analysis, simulation in (("before", "grey", comparison.analysis_before, comparison.before),
                                                ("after", "darkorange", comparison.analysis_after, comparison.after)):
        top.line(orders, analysis.amplitudes, color=colour, line_width=1.5, legend_label=label)
        run = simulation.run
        spectrum = run.spectrum("leading", window="boxcar")
        line_orders = spectrum.frequency / run.kinematics.rotation_frequency
        keep = (line_orders >= lo) & (line_orders <= hi)
        bottom.line(line_orders[keep], spectrum.values[keep], color=colour, line_width=1.5, legend_label=label)
    for plot in (top, bottom):
        plot.legend.location = "top_right"
    return column(top, bottom)


def screenshot(plot, path, size=(940, 460)):
    """Save ``plot`` as a PNG with Debian's chromium."""
    from bokeh.io import save
    from bokeh.resources import INLINE
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as folder:
        html = Path(folder) / "figure.html"
        save(plot, html, resources=INLINE, title="figure")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": size[0], "height": size[1]})
            page.goto(html.as_uri())
            page.wait_for_selector("canvas", state="attached")
            page.wait_for_timeout(500)
            page.screenshot(path=str(path))
            browser.close()


if __name__ == "__main__":
    simulation = spectrum_simulation()
    screenshot(spectrum_figure(simulation), FIGURE)
    peak = simulation.dominant_peak()
    print(f"{FIGURE}: dominant leading-edge line {peak.frequency:.6g} Hz ({peak.amplitude:.4g} N); notes: "
          + ("; ".join(simulation.notes) or "none"))
    comparison, result = pitch_comparison(pitch_design())
    screenshot(pitch_figure(comparison), PITCH_FIGURE, size=(940, 640))
    summary = comparison.summary()
    print(f"{PITCH_FIGURE}: {result.sequence}: tonal peak {summary['before']['tonal_peak']:.4f} -> "
          f"{summary['after']['tonal_peak']:.4f} ({result.evaluations:,} evaluations, {result.wall_s:.1f} s)")
