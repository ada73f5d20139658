"""The self-contained HTML report of a simulation: the design, tread maps, heatmaps, histories, spectra, notes.

Everything in it comes from one :class:`core.simulation.Simulation`: the parameter
tables from its design (in the design's display units, the unit in each row), the
notes from ``simulation.notes``, the plots from its stages. Panel's
``save(..., resources="inline")`` inlines the JavaScript; the stylesheets it still
links on the CDN are inlined by :func:`dashboard.offline.inline_cdn_links`, so the
file opens with no network. Every user-supplied string (titles, file and pattern
names, tire sizes, notes) is HTML-escaped.

Given a ``baseline`` design, the report also compares the simulation's design (B) with
it (A) through :func:`core.sweep.compare`: the fields that differ, each metric's A, B and
B − A, and the change of every 1/3-octave level of the leading zone.
"""

import dataclasses
import json
import tempfile
from pathlib import Path

import holoviews as hv
import numpy as np
import panel as pn

from core import spectra
from core.design import ROAD_KINDS, EmbeddedFile
from core.roundoff import relative_error_relation

from . import plots
from . import units as du
from .literal import html_text
from .offline import inline_cdn_links

#: The sections of a design that determine the rolling run, in the order shown.
SECTIONS = ("tread", "footprint", "road", "operating", "compound", "analysis")


def _display(units, quantity, value):
    """(value, label) of an SI value of a declared display ``quantity`` in the display units."""
    return du.from_si(units, quantity or "plain", value), du.label(units, quantity or "plain")


def _text(value, quantity, units):
    """A setting (of a declared display ``quantity``) as (value text, unit text) for a table row."""
    if value is None or value == "":
        return "—", ""
    if isinstance(value, bool):
        return ("yes" if value else "no"), ""
    if isinstance(value, EmbeddedFile):
        return f"{value.filename} ({len(value.data):,} bytes, SHA-256 {value.sha256[:12]}…)", ""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if isinstance(value, int):
            return f"{value}", du.label(units, quantity or "plain")
        shown, label = _display(units, quantity, value)
        return f"{shown:.6g}", label
    if isinstance(value, tuple):
        if not value:
            return "none", ""
        if all(hasattr(a, "rib_height_ratio") for a in value):  # annotations: points and ratios
            shown = [f"({_display(units, 'small_length', a.at[0])[0]:.4g}, "
                     f"{_display(units, 'small_length', a.at[1])[0]:.4g}) → "
                     f"{a.rib_height_ratio:g}" for a in value[:8]]
            more = f" … ({len(value)} in all)" if len(value) > 8 else ""
            return "; ".join(shown) + more, f"at [{_display(units, 'small_length', 0.0)[1]}] → ratio"
        if all(isinstance(v, tuple) for v in value):  # probes (row, column)
            return ", ".join(f"({r}, {c})" for r, c in value), "(row, column)"
        shown = [_display(units, quantity, v) for v in value]
        return ", ".join(f"{v:.4g}" for v, _ in shown), shown[0][1]
    return str(value), ""


def design_parameters(design):
    """The settings that determine the run, by section: {section: [(name, value text, unit text)]}.

    The tread's values are those the pipeline runs with (the library pattern's
    where the design leaves them to it); a road lists only what its kind reads.
    """
    units = design.units
    tables = {}
    for name in SECTIONS:
        section = design.tread.resolved() if name == "tread" else getattr(design, name)
        fields = dataclasses.fields(section)
        if name == "road":  # what the road kind and the contact model read
            contact = {"winkler": ("stiffness", "reference_percentile"),
                       "halfspace": ("poisson", "contact_element_size")}[section.contact]
            keep = {"kind", *ROAD_KINDS[section.kind], "contact", *contact}
            fields = [f for f in fields if f.name in keep]
        rows = []
        for f in fields:
            value = getattr(section, f.name)
            if name == "tread" and f.name in ("pattern", "image", "saved", "drawing") and value is None:
                continue
            quantity = f.metadata.get("quantity")
            if name == "road" and f.name == "stiffness" and value is None:
                rows.append((f.name, "E/h of the compound", ""))
                continue
            if name == "road" and f.name == "contact_element_size" and value is None:
                rows.append((f.name, "the element size", ""))
                continue
            rows.append((f.name, *_text(value, quantity, units)))
        tables[name] = rows
    return tables


def _table(rows):
    body = "".join(f"<tr><th>{html_text(str(k))}</th><td>{html_text(str(v))}</td><td>{html_text(str(u))}</td></tr>"
                   for k, v, u in rows)
    return f"<table class='params'>{body}</table>"


def spectral_lines(simulation):
    """The pitch tone and the dominant line of the leading zone as sentences (or why there is none)."""
    run, units = simulation.run, simulation.design.units
    force = du.label(units, "force")
    tone, peak = run.pitch_tone("leading"), run.dominant_peak("leading")
    if tone.frequency is None:
        pitch = f"No pitch tone: {tone.reason}."
    else:
        pitch = (f"Pitch tone (leading zone): {tone.frequency:.6g} Hz, amplitude "
                 f"{du.from_si(units, 'force', tone.amplitude):.4g} {force} "
                 f"(pitch frequency {run.pitch_frequency:.6g} Hz).")
    if peak.frequency is None:
        dominant = f"No dominant line: {peak.reason}."
    else:
        dominant = (f"Dominant line (leading zone): {peak.frequency:.6g} Hz, amplitude "
                    f"{du.from_si(units, 'force', peak.amplitude):.4g} {force}.")
    return pitch, dominant, f"Spectra: {run.spectrum_note}."


def validation_notes(simulation):
    """Checks a reader of the report needs: equilibrium, quasi-static range, grids, spectral lines, warnings."""
    run = simulation.run
    k = run.kinematics
    units = simulation.design.units
    items = [
        f"Equilibrium: max |ΣP·A − F| / F {relative_error_relation(run.result.equilibrium_error)} "
        "(Eq. 5 holds at every step).",
        f"Tread natural frequency C/(4h) = {run.tread_natural_frequency:.4g} Hz: the excitation is quasi-static "
        f"(the paper's assumption) only below it; Nyquist of the run {k.nyquist:.4g} Hz.",
        f"Time step {k.time_step * 1e6:.4g} µs (dx / V), {k.steps} steps, resolution {k.frequency_resolution:.3g} Hz.",
        f"Pitch frequency {run.pitch_frequency:.4g} Hz ({run.tread.pitch_count} pitches).",
        *spectral_lines(simulation),
        texture_note(run, units),
    ]
    items += [f"Warning: {n}" for n in simulation.notes]
    return "<ul>" + "".join(f"<li>{html_text(i)}</li>" for i in items) + "</ul>"


def texture_note(run, units):
    """How the road heights became R: the Winkler bedding's stiffness and h_ref, or the half-space solve's figures."""
    if run.contact == "halfspace":
        t = run.texture
        return ("Texture pressure R from an elastic half-space "
                f"(E* = {du.from_si(units, 'modulus', t.effective_modulus):.4g} "
                f"{du.label(units, 'modulus')}, ν = {t.poisson:g}) at the nominal pressure "
                f"{du.from_si(units, 'pressure', t.nominal_pressure):.4g} {du.label(units, 'pressure')}: "
                f"{t.contact_fraction:.1%} of the road in contact, {t.iterations} iterations in {t.segments} "
                f"solve(s), {t.solve_s:.3g} s.")
    return (f"Bedding stiffness {du.from_si(units, 'stiffness', run.stiffness):.4g} {du.label(units, 'stiffness')}, "
            f"reference height {du.from_si(units, 'small_length', run.reference_height):.4g} "
            f"{du.label(units, 'small_length')}.")


def field_text(path, value, units):
    """A design field's value (as :func:`core.sweep.changed_fields` gives it, SI) as text in the display units."""
    from core.design import field_at
    from core.errors import TreadexError

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            quantity = field_at(path).spec["quantity"]
        except TreadexError:
            quantity = None
        text, unit = _text(value, quantity, units)
        return f"{text} {unit}".strip()
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    text = json.dumps(value, ensure_ascii=False) if isinstance(value, (list, dict)) else str(value)
    return text if len(text) <= 80 else text[:79] + "…"


def changed_rows(design_a, design_b):
    """The fields in which B differs from A: ``[(path, A text, B text)]`` in B's display units."""
    from core.sweep import changed_fields

    units = design_b.units
    return [(path, field_text(path, a, units), field_text(path, b, units))
            for path, a, b in changed_fields(design_a, design_b)]


def metric_rows(comparison, units):
    """Each scalar metric of a :func:`core.sweep.compare` dataset: ``[(metric, unit, A, B, B − A)]`` as text."""
    from core.sweep import SCALARS

    rows = []
    for name in (n for n in SCALARS if n in comparison):
        label, shown = plots.metric_display(comparison[name].attrs["units"], units)
        a, b = shown(comparison[name].values)
        change = b - a  # a level's offset cancels
        cells = ["—" if not np.isfinite(v) else f"{v:.6g}" for v in (a, b)]
        delta = "—" if not np.isfinite(change) else f"{change:+.4g}"
        rows.append((name, label, *cells, delta))
    return rows


def _cells(row, header=False):
    tags = ["th"] + ["th" if header else "td"] * (len(row) - 1)
    return "<tr>" + "".join(f"<{t}>{html_text(c)}</{t}>" for t, c in zip(tags, row)) + "</tr>"


def comparison_html(comparison, design_a, design_b, heading="h3"):
    """The changed fields and the metric table of a comparison as HTML (every string escaped)."""
    changed = changed_rows(design_a, design_b)
    if changed:
        fields = ("<table class='changed'>" + _cells(("field", "A", "B"), header=True)
                  + "".join(_cells(row) for row in changed) + "</table>")
    else:
        fields = "<p class='changed'>No field differs: A and B are the same design.</p>"
    metrics = ("<table class='metrics'>" + _cells(("metric", "unit", "A", "B", "B − A"), header=True)
               + "".join(_cells(row) for row in metric_rows(comparison, design_b.units)) + "</table>")
    zone = html_text(comparison.attrs.get("zone", "leading"))
    h = heading
    return f"<{h}>Changed fields</{h}>{fields}<{h}>Metrics ({zone} zone)</{h}>{metrics}"


def compared_with(baseline, design):
    """The report's "Compared with" section: panes of the changed fields, the metrics and the band changes."""
    from core.sweep import compare

    comparison = compare(baseline, design, zone="leading")
    intro = (f"<h2>Compared with</h2><p>A is the baseline (design key <code>{html_text(baseline.key)}</code>), "
             f"B this report's design (<code>{html_text(design.key)}</code>); B − A of each figure, of a "
             "level in dB.</p>")
    bars = plots.band_difference_plot(comparison, "leading", "1/3-octave level change B − A, leading zone")
    return [pn.pane.HTML(intro + comparison_html(comparison, baseline, design)),
            pn.pane.HoloViews(bars.opts(responsive=False, width=900, height=340))]


def build_report(simulation, title="treadex report", baseline=None):
    """A Panel layout of the report of a simulation (static plots, nothing bound to a server).

    Parameters
    ----------
    simulation : core.simulation.Simulation
        The design and its result; the display units are the design's.
    title : str
        Heading of the report (escaped).
    baseline : core.design.Design, optional
        A design to compare with: a "Compared with" section gives the fields that
        differ, each metric's A (the baseline), B (this design) and B − A, and the
        change of the leading zone's 1/3-octave levels (:func:`core.sweep.compare`).
    """
    hv.extension("bokeh", logo=False)
    design, run = simulation.design, simulation.run
    units = design.units
    tread, fp = run.tread, run.footprint
    step = run.kinematics.steps // 2
    pressure, force = du.label(units, "pressure"), du.label(units, "force")
    parts = [pn.pane.HTML(
        f"<h1>{html_text(title)}</h1><p>Tread <b>{html_text(tread.name or 'tread')}</b> from "
        f"{html_text(tread.source or '—')}; units {html_text(units)}; design key "
        f"<code>{html_text(design.key)}</code>.</p>")]
    parts.append(pn.pane.HTML("<h2>Design</h2><p>The settings that determine the run, in the design's units "
                              "(the FE mechanics and calculator settings of the design do not enter it).</p>"))
    for section, rows in design_parameters(design).items():
        parts.append(pn.pane.HTML(f"<h3>{html_text(section)}</h3>" + _table(rows)))
    parts.append(pn.pane.HTML("<h2>Validation notes</h2>" + validation_notes(simulation)))
    if baseline is not None:
        parts += compared_with(baseline, design)
    maps = []
    image = simulation.tread
    rows, cols = image.pixel_t.shape
    aspect = plots.band_aspect(rows, cols, *image.pixel_size)
    maps.append(plots.tread_image(image, units, interactive=False).opts(hv.opts.Image(
        width=900, height=int(800 / aspect) + 110, aspect=None, responsive=False, frame_width=None)))
    window = min(tread.shape[0], int(np.ceil(0.3 / tread.dx)))
    maps.append(plots.band_image(tread.T[:window], tread.dx, tread.dy, units,
                                 "T (first 0.3 m of the band, row 0 at the top)", "T [-]", cmap="viridis").opts(
        width=540, height=int(420 / plots.band_aspect(window, tread.shape[1], tread.dx, tread.dy)) + 90,
        aspect=None, responsive=False, frame_width=None))
    parts.append(pn.pane.HTML("<h2>Tread</h2>"))
    parts += [pn.pane.HoloViews(m, linked_axes=False) for m in maps]
    heat = (
        plots.patch_image(fp.G, fp.dx, fp.dy, units, "G", "G [-]")
        + plots.patch_image(du.from_si(units, "pressure", run.result.frame(step)), fp.dx, fp.dy, units,
                            f"P at step {step}", f"P [{pressure}]", cmap="inferno")
    ).opts(hv.opts.Image(responsive=False, aspect=None, width=470, height=430, frame_height=None))
    parts.append(pn.pane.HTML("<h2>Footprint (row 0 = leading edge, top)</h2>"))
    parts.append(pn.pane.HoloViews(heat))
    names = [n for n in ("leading", "trailing") if n in run.result.zone_force]
    parts.append(pn.pane.HTML("<h2>Histories</h2>"))
    parts.append(pn.pane.HoloViews(plots.histories(run, units, names).opts(responsive=False, width=900, height=300)))
    parts.append(pn.pane.HoloViews(plots.global_histories(run, units).opts(
        hv.opts.Curve(responsive=False, width=900, height=220))))
    leading = du.from_si(units, "force", run.result.zone_force["leading"])
    s = spectra.amplitude_spectrum(leading, run.kinematics.time_step, unit=force, periodic=run.periodic)
    marks = {"pitch harmonics": spectra.harmonic_markers(run.pitch_frequency, s.frequency[-1], 5)
             if run.pitch_frequency < s.frequency[-1] else [],
             "tread natural frequency (quasi-static limit)": [run.tread_natural_frequency],
             "Nyquist": [run.kinematics.nyquist]}
    pitch, dominant, window = spectral_lines(simulation)
    parts.append(pn.pane.HTML(f"<h2>Spectra</h2><p>{html_text(pitch)}<br>{html_text(dominant)}<br>"
                              f"{html_text(window)}</p>"))
    # a constant force (a slick on a smooth road) has an all-zero spectrum: no log axis for it
    flat = not np.any(s.values[1:] > 0)
    draw = plots.line_spectrum_plot if s.periodic else plots.spectrum_plot  # a periodic run: its exact lines
    how = "exact lines, whole revolutions" if s.periodic else f"{s.window} window"
    parts.append(pn.pane.HoloViews(draw(s.frequency, s.values, f"amplitude [{force}]",
                                        f"Amplitude spectrum, leading zone ({how})", marks,
                                        logy=not flat).opts(
        hv.opts.Curve(responsive=False, width=900, height=360))))
    levels = spectra.third_octave_levels(leading, run.kinematics.time_step, unit=force)
    parts.append(pn.pane.HoloViews(plots.band_levels_plot(levels, "1/3-octave levels, leading zone").opts(
        responsive=False, width=900, height=380)))
    parts += response_section(simulation)
    return pn.Column(*parts, width=960)


def response_section(simulation):
    """The report's "Tire response" section: the belt's figures, its parameters and the velocity's band levels.

    The response is :func:`core.simulation.respond`'s, summed up by
    :func:`core.response.summary.response_summary` (what ``treadex response --json`` prints).
    """
    from core.response.summary import response_summary
    from core.simulation import respond

    from .views.response import levels_plot

    _, response = respond(simulation.design, warn=False)
    summary = response_summary(simulation, response)
    peak = summary["spindle_force_peak_hz"]
    lowest = ", ".join(f"({m['n']}, {m['m']}) {m['f']:.1f} Hz" for m in summary["natural_frequencies_hz"][:4])
    calibration = summary["calibration"]
    rows = [("belt model", summary["model"] + (", rotating" if summary["rotation"] else ""), ""),
            ("belt parameters", f"fitted to {calibration}" if calibration else "chosen, not published", ""),
            ("modes summed", f"{summary['modes_used']} (natural frequency up to {summary['mode_cutoff_hz']:g} Hz)", ""),
            ("lowest modes (n, m)", lowest or "—", ""),
            ("overall radial velocity level", f"{summary['overall_velocity_level_db']:.1f}", "dB re 1e-9 m/s"),
            ("spindle force peak", "—" if peak is None else f"{peak:.1f}", "Hz"),
            ("radiated-power proxy", f"{summary['radiated_power_proxy_db']:.1f}", "dB re 1 pW")]
    parameters = [(name, f"{value:.6g}" if isinstance(value, float) else str(value), "")
                  for name, value in summary["parameters"].items()]  # SI, the unit in the name (radius_m …)
    return [
        pn.pane.HTML("<h2>Tire response</h2><p>The treadless tire's belt (Kropp's tensioned orthotropic plate on an "
                     "elastic foundation, or the ring) driven by the rolled element forces, by modal superposition. "
                     + (f"The belt was fitted to {html_text(calibration)} (docs/response.md, Calibrating to your "
                        "tire).</p>" if calibration else
                        "The belt's default parameters are chosen, not published: compare treads on one belt, not "
                        "the levels with measurements (docs/response.md).</p>") + _table(rows)),
        pn.pane.HTML("<h3>Belt parameters</h3>" + _table(parameters)),
        pn.pane.HoloViews(levels_plot(response).opts(responsive=False, width=900, height=360)),
    ]


def write_report(path, simulation, title="treadex report", baseline=None):
    """Write the self-contained report to ``path``; returns the CDN paths left as links (normally none).

    The report is built as the current document of a document of its own: built in an
    app session's document, Panel would keep its stylesheets (CDN links, for a saved
    file) in that session's cache, and the session's page would fetch them later.
    """
    from bokeh.document import Document
    from panel.io.state import set_curdoc

    with set_curdoc(Document()), tempfile.TemporaryDirectory(prefix="treadex-report-") as folder:
        layout = build_report(simulation, title, baseline=baseline)
        raw = Path(folder) / "report.html"
        layout.save(str(raw), resources="inline", title=title)
        text, missing = inline_cdn_links(raw.read_text(encoding="utf-8"))
    Path(path).write_text(text, encoding="utf-8")
    return missing


def report_html(simulation, title="treadex report", baseline=None):
    """The report of a simulation as HTML text (compared with ``baseline``, a Design, when given)."""
    with tempfile.TemporaryDirectory(prefix="treadex-report-") as folder:
        path = Path(folder) / "report.html"
        write_report(path, simulation, title, baseline=baseline)
        return path.read_text(encoding="utf-8")
