"""Render the manual's figures: the leading-edge spectrum of the app's opening design, a pitch sequence
before and after optimisation (docs/pitch.md), a speed sweep's Campbell diagram and an A/B comparison
(docs/sweeps.md), the belt response of two library treads (docs/response.md), and the segmentation methods
on a photo-like and a print-like tread image (docs/tread.md).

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
from core.design import TreadDesign  # noqa: E402
from core.spectra import NYQUIST, PITCH_HARMONICS, QUASI_STATIC_LIMIT, spectrum_markers  # noqa: E402

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
#: Top of the plotted band [Hz].
TOP = 5000.0
FIGURE = ROOT / "docs" / "spectrum.png"
PITCH_FIGURE = ROOT / "docs" / "pitch.png"
CAMPBELL_FIGURE = ROOT / "docs" / "sweep-campbell.png"
COMPARE_FIGURE = ROOT / "docs" / "sweep-compare.png"
RESPONSE_FIGURE = ROOT / "docs" / "response.png"
TREAD_METHODS_FIGURE = ROOT / "docs" / "tread-methods.png"
#: The speeds of the Campbell diagram [km/h] (A:B:K as `treadex sweep --vary` takes them).
CAMPBELL_SPEEDS = "30:130:21"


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
    from core.pitch import rules_of
    from core.simulation import compare_sequences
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


def campbell_sweep(design=None, speeds=CAMPBELL_SPEEDS):
    """A speed sweep of the design (default ``Design()``) keeping its spectra, in this process."""
    from core.sweep import run_sweep

    design = Design() if design is None else design
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return run_sweep(design, [f"operating.speed_kmh={speeds}"], spectra=True, bands=False, workers=1)


def campbell_figure(dataset, harmonics=4):
    """The leading-zone force level against speed and frequency, with the pitch-harmonic order lines."""
    from bokeh.models import ColorBar, LinearColorMapper
    from bokeh.plotting import figure

    from core.sweep import campbell

    diagram = campbell(dataset, harmonics=harmonics)
    speed, frequency = diagram.speed, diagram.frequency
    step = speed[1] - speed[0]
    low = float(np.nanpercentile(diagram.level, 5))
    mapper = LinearColorMapper(palette="Viridis256", low=low, high=float(np.nanmax(diagram.level)), nan_color="white")
    plot = figure(width=900, height=440, x_range=(speed[0] - step / 2, speed[-1] + step / 2),
                  y_range=(0, frequency[-1]), toolbar_location=None, x_axis_label=f"speed [{diagram.unit}]",
                  y_axis_label="frequency [Hz]",
                  title="Campbell diagram: leading-zone force of summer-4rib on the random road [dB re 1 N], "
                        f"pitch harmonics 1-{harmonics} as order lines")
    # rows of the image are frequencies (y), columns speeds (x)
    plot.image(image=[diagram.level.T], x=speed[0] - step / 2, y=0, dw=speed[-1] - speed[0] + step,
               dh=frequency[-1], color_mapper=mapper)
    for h, line in diagram.orders.items():
        plot.line(speed, line, color="white", line_dash="dashed", line_width=1.5)
    plot.add_layout(ColorBar(color_mapper=mapper, title="dB re 1 N"), "right")
    return plot


def comparison_designs():
    """A: the app's opening design; B: the same with the block pattern with tie-bars."""
    a = Design()
    return a, a.replace("tread", TreadDesign(pattern="block-tiebar"))


def comparison_figure(dataset):
    """Two rows: both leading-zone spectra overlaid, and B - A per 1/3-octave band."""
    from bokeh.layouts import column
    from bokeh.models import FactorRange
    from bokeh.plotting import figure

    frequency = dataset.frequency.values
    top = figure(width=900, height=300, x_range=(0, frequency[-1]), toolbar_location=None,
                 y_axis_label="amplitude [N]", x_axis_label="frequency [Hz]",
                 title="Leading-zone force spectra: A summer-4rib, B block-tiebar (4 kN, 80 km/h, random road)")
    for label, colour in (("A", "grey"), ("B", "darkorange")):
        top.line(frequency[1:], dataset.amplitude.sel(design=label, zone="leading").values[1:], color=colour,
                 line_width=1.2, legend_label=label)
    top.legend.location = "top_right"
    difference = dataset.band_difference.sel(zone="leading")
    keep = np.isfinite(difference.values)
    bands = [f"{c:g}" for c in dataset.band.values[keep]]
    values = difference.values[keep]
    bottom = figure(width=900, height=280, x_range=FactorRange(*bands), toolbar_location=None,
                    x_axis_label="1/3-octave band [Hz]", y_axis_label="B - A [dB]",
                    title=f"Change per 1/3-octave band; overall {float(dataset.overall_level_change):+.1f} dB")
    bottom.vbar(x=bands, top=values, width=0.8, color=["darkorange" if v > 0 else "steelblue" for v in values])
    bottom.xaxis.major_label_orientation = 0.9
    return column(top, bottom)


def response_designs():
    """Two library treads on a smooth road (the tread's excitation alone), the default plate belt."""
    a = Design().replace("road.kind", "smooth")
    return {"summer-4rib": a, "block-tiebar": a.replace("tread", TreadDesign(pattern="block-tiebar"))}


def response_figure(responses):
    """Two rows: the leading edge's radial velocity per 1/3-octave band, and the vertical spindle force spectra."""
    from bokeh.layouts import column
    from bokeh.models import FactorRange
    from bokeh.plotting import figure
    from bokeh.transform import dodge

    colours = ("grey", "darkorange")
    first = next(iter(responses.values()))
    bands = [f"{c:g}" for c in first.centres]
    top = figure(width=900, height=300, x_range=FactorRange(*bands), toolbar_location=None,
                 x_axis_label="1/3-octave band [Hz]", y_axis_label="dB re 1e-9 m/s",
                 title="Belt radial velocity at the leading edge (Kropp's plate, "
                       f"{first.modes.count} modes up to {first.modes.cutoff:g} Hz; 4 kN, 80 km/h, smooth road)")
    for k, ((name, response), colour) in enumerate(zip(responses.items(), colours)):
        levels = response.velocity_levels("leading").level_db
        shown = np.where(np.isfinite(levels), levels, np.nan)
        top.vbar(x=dodge("band", -0.2 + 0.4 * k, range=top.x_range), top="level", width=0.38, color=colour,
                 legend_label=f"{name}: overall {response.overall_velocity_level:.1f} dB",
                 source={"band": bands, "level": shown})
    loudest = max(float(np.max(r.velocity_levels("leading").level_db)) for r in responses.values())
    top.y_range.start = loudest - 90  # lower bands are numerical dust of a constant total force
    top.xaxis.major_label_orientation = 0.9
    top.legend.location = "top_left"
    bottom = figure(width=900, height=280, x_range=(0, first.upper_frequency), y_axis_type="log",
                    toolbar_location=None, x_axis_label="frequency [Hz]", y_axis_label="amplitude [N]",
                    title="Vertical spindle force (the foundation's resultant on the rim)")
    for (name, response), colour in zip(responses.items(), colours):
        spectrum = response.spindle_force_spectrum()
        keep = (spectrum.frequency > 0) & (spectrum.frequency <= response.upper_frequency) & (spectrum.values > 0)
        bottom.line(spectrum.frequency[keep], spectrum.values[keep], color=colour, line_width=1.2,
                    legend_label=f"{name}: peak {response.spindle_force_peak:.0f} Hz")
    bottom.legend.location = "top_right"
    return column(top, bottom)


def render_response_figure():
    """docs/response.png: two library treads through the one path, core.simulation.respond."""
    from core.simulation import respond

    responses = {name: respond(design, warn=False)[1] for name, design in response_designs().items()}
    screenshot(response_figure(responses), RESPONSE_FIGURE, size=(940, 620))
    return responses


def tread_methods(names=("photo-summer", "print-summer"), methods=("otsu", "local", "ridge")):
    """{pattern: (analysed grey, {method: TreadImageResult})}: each library image through every method."""
    from core.tread.image import decode_tread_image
    from core.tread.library import analyse_pattern, pattern_options
    from core.tread.pipeline import prepare_image

    found = {}
    for name in names:
        path, options = pattern_options(name)
        prepared = prepare_image(decode_tread_image(path), invert=options.get("invert", False),
                                 deskew=options.get("deskew", False), crop=options.get("crop", "none"))
        found[name] = (prepared.image.grey, {m: analyse_pattern(name, method=m, element_size=2e-3) for m in methods})
    return found


def tread_methods_figure(found, panel_width=300):
    """One row per image, one panel per method: the analysed image, its grooves tinted and outlined, the quality."""
    from PIL import Image, ImageDraw, ImageFont
    from skimage.transform import resize

    from core.tread.segmentation import segmentation_outline

    font = ImageFont.load_default(size=15)
    rows = []
    for name, (grey, results) in found.items():
        panels = [(grey, None, f"{name} (deskewed, cropped)")]
        panels += [(grey, r, f"{m}: quality {r.quality:.2f}") for m, r in results.items()]
        tiles = []
        for image, result, caption in panels:
            rgb = np.repeat(image[..., None], 3, axis=2)
            if result is not None:
                groove = ~result.contact
                rgb[groove] = 0.55 * rgb[groove] + 0.45 * np.array([0.1, 0.35, 1.0])  # grooves tinted blue
                rgb[segmentation_outline(result.contact)] = (1.0, 0.15, 0.1)  # the boundary in red
            height = int(round(panel_width * image.shape[0] / image.shape[1]))
            small = resize(rgb, (height, panel_width), order=1, anti_aliasing=True)
            tile = Image.new("RGB", (panel_width, height + 24), "white")
            tile.paste(Image.fromarray(np.rint(np.clip(small, 0, 1) * 255).astype(np.uint8)), (0, 24))
            ImageDraw.Draw(tile).text((4, 3), caption, fill="black", font=font)
            tiles.append(tile)
        row = Image.new("RGB", (sum(t.width for t in tiles) + 8 * (len(tiles) - 1), max(t.height for t in tiles)),
                        "white")
        x = 0
        for tile in tiles:
            row.paste(tile, (x, 0))
            x += tile.width + 8
        rows.append(row)
    sheet = Image.new("RGB", (max(r.width for r in rows), sum(r.height for r in rows) + 10 * (len(rows) - 1)),
                      "white")
    y = 0
    for row in rows:
        sheet.paste(row, (0, y))
        y += row.height + 10
    return sheet


def render_tread_methods_figure():
    """docs/tread-methods.png: the photo-like and print-like library images through otsu, local and ridge."""
    found = tread_methods()
    tread_methods_figure(found).save(TREAD_METHODS_FIGURE)
    return found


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
    sweep = campbell_sweep()
    screenshot(campbell_figure(sweep), CAMPBELL_FIGURE, size=(940, 470))
    print(f"{CAMPBELL_FIGURE}: {sweep.sizes['operating.speed_kmh']} speeds in {sweep.attrs['wall_s']:.1f} s, "
          f"{sweep.attrs['failed']} failed")
    from core.sweep import compare

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        compared = compare(*comparison_designs())
    screenshot(comparison_figure(compared), COMPARE_FIGURE, size=(940, 620))
    print(f"{COMPARE_FIGURE}: overall level change {float(compared.overall_level_change):+.2f} dB, tonal peak "
          f"{float(compared.tonal_peak_level_change):+.2f} dB")
    for name, response in render_response_figure().items():
        print(f"{RESPONSE_FIGURE}: {name}: overall velocity level {response.overall_velocity_level:.1f} dB re 1e-9 "
              f"m/s, radiated-power proxy {response.radiated_power_level:.1f} dB re 1 pW")
    for name, (_, results) in render_tread_methods_figure().items():
        qualities = ", ".join(f"{m} quality {r.quality:.3f}" for m, r in results.items())
        print(f"{TREAD_METHODS_FIGURE}: {name}: {qualities}")
    print(f"{PITCH_FIGURE}: {result.sequence}: tonal peak {summary['before']['tonal_peak']:.4f} -> "
          f"{summary['after']['tonal_peak']:.4f} ({result.evaluations:,} evaluations, {result.wall_s:.1f} s)")
