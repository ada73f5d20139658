"""HoloViews elements of core results, in display units. Drawing only: no physics.

Orientation (the core's conventions, see the contract):

* patch maps (G, R, P): ``hv.Image(array, bounds=(left, bottom, right, top))`` draws
  array row 0 at the top, so row 0 — the leading edge, x = +n·dx/2 — is at the top
  and the rolling direction points up the page;
* tread maps: the vertical axis is the distance along the band from image row 0,
  increasing downwards (``invert_yaxis``), so image row 0 — which enters the patch
  first — is at the top, as in the image file.

Sizing: maps have a fixed size at their physical aspect, curves stretch in width at
a fixed height; both fit the main area of a 1366 px wide window beside the sidebar.
HoloViews recomputes the sizing mode on every update, so the panes leave it to the
plot: a pane's own sizing mode would hold only until the first update and then flip,
re-laying out the page. Legends sit outside the data (right of or below the frame).

The elements need HoloViews' Bokeh backend: :func:`configure` loads it (the app
calls it when it starts a session; importing this module changes no process-wide setting).
"""

import holoviews as hv
import numpy as np

from core import spectra

from . import units as du

#: Label of the forward axis of the patch maps.
LEADING = "leading edge ↑"
_DISPLAY_PIXELS = 900
#: Font size of every plot title. HoloViews leaves its default 12pt to a document theme, which reaches only the
#: plots of a page's first render: a plot drawn later (a new pattern, a unit switch) showed Bokeh's 13px instead.
TITLE_SIZE = "14px"
#: Frame width of the tread image [px] and of each of the T and IT maps beside each other.
TREAD_IMAGE_WIDTH = 640
BAND_MAP_WIDTH = 280


def configure():
    """Process-wide settings of the plots: HoloViews' Bokeh backend, the title size, Bokeh's W-1005 check silenced.

    Maps are sized by their frame (frame_width/frame_height at the physical aspect) and HoloViews marks
    them sizing_mode="fixed" with no outer width/height; Bokeh lays them out at that frame size, but its
    W-1005 check reads only the outer size and would log a false warning for every map of every session.
    """
    import bokeh.core.validation
    from bokeh.core.validation.warnings import FIXED_SIZING_MODE

    hv.extension("bokeh", logo=False, inline=True)  # in a notebook: BokehJS from this machine, not a CDN
    bokeh.core.validation.silence(FIXED_SIZING_MODE, True)
    hv.opts.defaults(*(getattr(hv.opts, kind)(fontsize={"title": TITLE_SIZE})
                       for kind in ("Overlay", "Image", "QuadMesh", "Curve", "Bars", "Points", "Scatter", "Spikes",
                                    "Rectangles")))


def _mm(units):
    return du.label(units, "small_length")


def _len(units, metres):
    return du.from_si(units, "small_length", metres)


def patch_bounds(shape, dx, dy, units):
    """(left, bottom, right, top) of a patch map in display lengths: x forward up, y lateral."""
    n, m = shape
    half_x, half_y = _len(units, n * dx / 2), _len(units, m * dy / 2)
    return (-half_y, -half_x, half_y, half_x)


def patch_image(array, dx, dy, units, title, clabel, cmap="viridis", clim=None, height=360, max_width=None):
    """A patch map (row 0 = leading edge at the top) with its colour bar in ``clabel``.

    The frame is ``height`` px tall at the patch's physical aspect, or less if it
    would then be wider than ``max_width`` px (a wide, short patch).
    """
    unit = _mm(units)
    bounds = patch_bounds(np.shape(array), dx, dy, units)
    aspect = (bounds[2] - bounds[0]) / (bounds[3] - bounds[1])
    if max_width is not None:
        height = min(height, int(max_width / aspect))
    image = hv.Image(
        np.asarray(array, np.float32), bounds=bounds,  # float32: half the bytes to send, ample for a map
        kdims=[hv.Dimension("y", label=f"lateral y [{unit}]"),
               hv.Dimension("x", label=f"x forward [{unit}], {LEADING}")],
        vdims=[hv.Dimension("value", label=clabel)],
    )
    opts = dict(cmap=cmap, colorbar=True, title=f"{title} · leading edge ↑", tools=["hover", "tap"],
                # the physical aspect as a frame aspect: HoloViews re-derives a data aspect on every update
                aspect=aspect, frame_height=height, clabel=clabel,
                framewise=True)
    if clim is not None:
        opts["clim"] = clim
    return image.opts(**opts)


def patch_cell(x, y, shape, dx, dy, units):
    """(row, column) of the patch element under display coordinates (x forward, y lateral), or None."""
    n, m = shape
    x_si, y_si = du.to_si(units, "small_length", x), du.to_si(units, "small_length", y)
    row = int(np.floor((n * dx / 2 - x_si) / dx))
    col = int(np.floor((y_si + m * dy / 2) / dy))
    if 0 <= row < n and 0 <= col < m:
        return row, col
    return None


def band_image(array, dx, dy, units, title, clabel, cmap="gray", clim=(0, 1), width=BAND_MAP_WIDTH):
    """A tread-band map: row 0 (enters the patch first) at the top, axis = distance along the band; ``width`` px."""
    array = np.asarray(array, float)
    rows, cols = array.shape
    unit = _mm(units)
    image = hv.Image(
        array[::-1], bounds=(0, 0, _len(units, cols * dy), _len(units, rows * dx)),
        kdims=[hv.Dimension("across", label=f"across [{unit}]"),
               hv.Dimension("along", label=f"along [{unit}] ↓")],
        vdims=[hv.Dimension("value", label=clabel)],
    )
    aspect = band_aspect(rows, cols, dx, dy)
    return image.opts(cmap=cmap, clim=clim, colorbar=True, title=title, invert_yaxis=True, tools=["hover"],
                      frame_width=width, aspect=aspect, framewise=True)


def band_aspect(rows, cols, dx, dy):
    """Width/height of a band map's frame: the physical ratio, kept between 0.6 and 6."""
    return float(np.clip((cols * dy) / (rows * dx), 0.6, 6.0))


def _stride(shape):
    return max(1, int(np.ceil(max(shape) / _DISPLAY_PIXELS)))


#: Colours of a mask layer's values outside its colour range (0: nothing to draw).
MASK_CLIPPING = {"min": "transparent", "NaN": "transparent"}


def segmentation_title(result):
    """How the image became contact: the method, its threshold and quality, the rotation and the crop."""
    parts = [result.method]
    if result.quality == result.quality:  # not NaN (a depth map, a saved pattern)
        parts.append(f"quality {result.quality:.2f}")
    if result.rotation_deg:
        parts.append(f"turned {result.rotation_deg:+.1f}°")
    if result.crop_box is not None:
        parts.append("cropped")
    return ", ".join(parts)


def tread_image(result, units, selected=None, interactive=True, backdrop="image"):
    """The tread image with the segmentation's outline, the groove outlines, region ids and the picked region.

    ``backdrop`` "image" draws the analysed image's grey levels (``result.grey``) under the
    contact/groove boundary the segmentation found; "T" draws the pixel-level T instead.
    The overlay always has the same six layers, backdrop, segmentation outline, groove
    outlines, the picked region, the ids and a drawing's outlines by role
    (:func:`drawing_outlines`), whatever the tread and the pick (a layer
    with nothing to show is blank): a ``hv.DynamicMap`` that later gains a layer draws it
    above the others and adds it to the backdrop's hover tool, so a pick would hide the
    ids and the hover would read the pick layer. ``interactive`` False (the static
    report) leaves "tap a groove" out of the title.
    """
    from core.tread.segmentation import segmentation_outline

    step = _stride(result.pixel_t.shape)
    px_x, px_y = result.pixel_size
    image_shown = backdrop == "image" and result.grey is not None
    base = (result.grey[::step, ::step] / 255.0) if image_shown else result.pixel_t[::step, ::step]
    width = TREAD_IMAGE_WIDTH
    # a mask layer is 1 where it draws and 0 (below its colour range: transparent) elsewhere; an all-NaN
    # layer would make HoloViews' range computation warn
    blank = np.zeros(base.shape)
    boundary = segmentation_outline(result.contact[::step, ::step]).astype(float) if image_shown else blank
    outline, pick, points = blank, blank, []
    if result.regions is not None and len(result.regions):
        labels = result.regions.labels[::step, ::step]
        edge = np.zeros(labels.shape, bool)
        edge[:-1] |= labels[:-1] != labels[1:]
        edge[:, :-1] |= labels[:, :-1] != labels[:, 1:]
        outline = edge.astype(float)
        if selected is not None and 1 <= selected <= len(result.regions):
            pick = (labels == selected).astype(float)
        points = [(_len(units, r.point_m[1]), _len(units, r.point_m[0]), str(r.id)) for r in result.regions.regions]
    title = (f"Tread image and its segmentation ({segmentation_title(result)})" if image_shown
             else f"Tread image: T per pixel ({segmentation_title(result)})")
    if getattr(result, "drawing", None) is not None:
        title = "Tread drawing: T per element and the outlines (contact green, void blue, rib orange)"
    layers = [
        band_image(base, px_x * step, px_y * step, units, title, "grey [-]" if image_shown else "T [-]",
                   cmap="gray", width=width).opts(tools=["hover", "tap"]),
        band_image(boundary, px_x * step, px_y * step, units, "", "segmentation", cmap=["#00c7be"], clim=(0.5, 1),
                   width=width).opts(colorbar=False, alpha=0.9, tools=[], clipping_colors=MASK_CLIPPING),
        band_image(outline, px_x * step, px_y * step, units, "", "outline", cmap=["#ff3b30"], clim=(0.5, 1),
                   width=width).opts(colorbar=False, alpha=0.9, tools=[], clipping_colors=MASK_CLIPPING),
        band_image(pick, px_x * step, px_y * step, units, "", "picked", cmap=["#ff9500"], clim=(0.5, 1),
                   width=width).opts(colorbar=False, alpha=0.6, tools=[], clipping_colors=MASK_CLIPPING),
        hv.Labels(points, kdims=["across", "along"], vdims=["id"]).opts(  # the ids above the pick
            text_color="#0a84ff", text_font_size="10pt"),
        drawing_outlines(result, units),  # a CAD drawing's outlines by role (empty for an image, which has ids)
    ]
    return hv.Overlay(layers).opts(title=title + (" · tap a groove" if interactive else ""))


#: Outline colours of a drawing's roles.
ROLE_COLOURS = {"contact": "#34c759", "void": "#0a84ff", "rib": "#ff9500"}


def drawing_outlines(result, units):
    """A CAD drawing's outlines over its band, coloured by role (contact, void, rib); empty for an image."""
    band = getattr(result, "drawing", None)
    paths = [] if band is None else [
        {"across": _len(units, points[:, 1]), "along": _len(units, points[:, 0]), "role": role.split(":")[0]}
        for role, points in band.outline_rings()]
    # a colour by role only where there are paths: Bokeh cannot map a dimension of no paths
    colour = hv.dim("role").categorize(ROLE_COLOURS, default=ROLE_COLOURS["rib"]) if paths else ROLE_COLOURS["contact"]
    # Contours: one colour per ring (a Path coloured by a dimension is cut into a line per segment, and a band of
    # 1,178 rings took 450 s to render)
    return hv.Contours(paths, kdims=["across", "along"], vdims=["role"]).opts(color=colour, line_width=1.5,
                                                                             tools=[])


def histories(run, units, names):
    """Force histories of zones and probes [force unit] against time [s]."""
    result = run.result
    force = du.label(units, "force")
    curves = []
    for name in names:
        if name in result.zone_force:
            values = result.zone_force[name]
        elif name.startswith("probe "):
            index = [f"probe {i},{j}" for i, j in result.setup.probes].index(name)
            values = result.probe_force[index]
        else:
            continue
        curves.append(hv.Curve((result.time, du.from_si(units, "force", values)), "time", "force", label=name))
    if not curves:
        curves = [hv.Curve([], "time", "force")]
    # framewise on the curves: HoloViews reads it from the elements, not from the overlay, and without it a
    # DynamicMap keeps the ranges of its first frame (a zone added later, a new load, fell outside the view)
    return hv.Overlay(curves).opts(
        hv.opts.Curve(xlabel="time [s]", ylabel=f"zone force [{force}]", responsive=True, height=280,
                      tools=["hover"], framewise=True),
    ).opts(title="Zone and probe force histories", legend_position="right")


GLOBAL_HISTORIES = ("p_avg", "cop", "moments")


def global_history(run, units, which):
    """One of the run's global histories against time: ``"p_avg"``, ``"cop"`` or ``"moments"``."""
    r = run.result
    t = r.time
    curve_opts = hv.opts.Curve(xlabel="time [s]", responsive=True, height=220, tools=["hover"], framewise=True)
    if which == "p_avg":
        return hv.Curve((t, du.from_si(units, "pressure", r.p_avg)), "time", "P_avg").opts(curve_opts).opts(
            ylabel=f"P_avg [{du.label(units, 'pressure')}]", title="Average pressure P_avg (Eq. 8)")
    if which == "cop":
        cop = (hv.Curve((t, _len(units, r.cop_x)), "time", "CoP", label="CoP x (forward)")
               * hv.Curve((t, _len(units, r.cop_y)), "time", "CoP", label="CoP y (lateral)"))
        return cop.opts(curve_opts, hv.opts.Curve(ylabel=f"CoP [{_mm(units)}]")).opts(
            title="Centre of pressure", legend_position="right")
    if which == "moments":
        moments = (hv.Curve((t, du.from_si(units, "moment", r.pitching_moment)), "time", "moment", label="pitching")
                   * hv.Curve((t, du.from_si(units, "moment", r.rolling_moment)), "time", "moment", label="rolling"))
        return moments.opts(curve_opts, hv.opts.Curve(ylabel=f"moment [{du.label(units, 'moment')}]")).opts(
            title="Moments about the patch centre", legend_position="right")
    raise ValueError(f"which: expected one of {GLOBAL_HISTORIES}, got {which!r}")


def global_histories(run, units):
    """P_avg, centre of pressure and moments against time, one above the other."""
    p, cop, moments = (global_history(run, units, which) for which in GLOBAL_HISTORIES)
    return (p + cop + moments).cols(1)


#: Colours of the spectrum markers, by the labels of :func:`core.spectra.spectrum_markers`.
MARKER_COLOURS = {spectra.PITCH_HARMONICS: "#ff9500", spectra.QUASI_STATIC_LIMIT: "#ff3b30",
                  spectra.NYQUIST: "#8e8e93"}


def readable_number(value, unit=""):
    """A number as people write it: 3 significant digits and an SI prefix from k up ("11.1 kHz", "0.05 N", "250").

    The Python twin of the plots' tick formatter (:func:`readable_ticks`), which runs in the browser.

    Examples
    --------
    >>> readable_number(11110.1, "Hz"), readable_number(738.81, "Hz"), readable_number(0.05, "N"), readable_number(30)
    ('11.1 kHz', '739 Hz', '0.05 N', '30')
    """
    magnitude = abs(float(value))
    scale, prefix = next(((s, p) for s, p in ((1e9, "G"), (1e6, "M"), (1e3, "k")) if magnitude >= s), (1.0, ""))
    digits = f"{float(f'{value / scale:.3g}'):g}"
    if unit:
        return f"{digits} {prefix}{unit}"
    return digits + prefix


#: The tick formatter's JavaScript: :func:`readable_number` in the browser (``unit`` is a template argument).
READABLE_TICK_JS = """
const unit = UNIT;
const magnitude = Math.abs(tick);
let scale = 1, prefix = "";
for (const [s, p] of [[1e9, "G"], [1e6, "M"], [1e3, "k"]]) {
    if (magnitude >= s) { scale = s; prefix = p; break; }
}
const digits = String(Number((tick / scale).toPrecision(3)));
return unit ? digits + " " + prefix + unit : digits + prefix;
"""


def readable_ticks(unit=""):
    """A Bokeh tick formatter that writes each tick as :func:`readable_number` does ("11.1 kHz", not "1.111e+04")."""
    import json

    from bokeh.models import CustomJSTickFormatter

    return CustomJSTickFormatter(code=READABLE_TICK_JS.replace("UNIT", json.dumps(unit)))


def _marker_layers(markers):
    layers = []
    for label, freqs in markers.items():
        freqs = [f for f in np.atleast_1d(freqs) if f > 0]
        if freqs:
            layers.append(hv.VLines(freqs, label=label).opts(color=MARKER_COLOURS.get(label, "#34c759"),
                                                            line_dash="dashed", line_width=1.5))
    return layers


def spectrum_plot(frequency, values, ylabel, title, markers, logy=True, xlabel="frequency [Hz]", xunit="Hz"):
    """A spectrum on log axes with labelled vertical markers {label: [frequencies]}, the legend below."""
    keep = frequency > 0
    curve = hv.Curve((frequency[keep], values[keep]), "frequency", "value", label="spectrum").opts(
        logx=True, logy=logy, xlabel=xlabel, ylabel=ylabel, responsive=True, height=380, tools=["hover"],
        title=title, framewise=True, xformatter=readable_ticks(xunit), yformatter=readable_ticks())
    return hv.Overlay([curve, *_marker_layers(markers)]).opts(legend_position="bottom")


#: Stems of a line spectrum on a log axis start this far below its largest line [-] (smaller lines are not drawn).
STEM_FLOOR = 1e-6


def line_spectrum_plot(frequency, values, ylabel, title, markers, logy=True, xlabel="frequency [Hz]", xunit="Hz"):
    """A periodic record's spectrum as what it is: a stem at each line, up to its Fourier amplitude.

    The stems are the segments of one curve, broken by NaN, so the element is a Curve as
    :func:`spectrum_plot`'s is: a DynamicMap that shows one and then the other keeps its plot.
    On a log axis a stem rises from :data:`STEM_FLOOR` × the largest line.
    """
    keep = frequency > 0
    f, v = frequency[keep], values[keep]
    base = 0.0
    if logy and np.any(v > 0):
        base = STEM_FLOOR * v.max()
        f, v = f[v > base], v[v > base]
    x = np.column_stack([f, f, np.full(f.size, np.nan)]).ravel()
    y = np.column_stack([np.full(f.size, base), v, np.full(f.size, np.nan)]).ravel()
    stems = hv.Curve((x, y), "frequency", "value", label="lines").opts(
        logx=True, logy=logy, xlabel=xlabel, ylabel=ylabel, responsive=True, height=380, tools=["hover"],
        title=title, framewise=True, line_width=2, xformatter=readable_ticks(xunit), yformatter=readable_ticks())
    return hv.Overlay([stems, *_marker_layers(markers)]).opts(legend_position="bottom")


def band_levels_plot(levels, title):
    """1/3-octave band levels as bars."""
    finite = np.isfinite(levels.level_db)
    centres = [f"{c:g}" for c in levels.centre[finite]]
    unit = f" re {levels.reference:g} {levels.unit}" if levels.unit else ""
    return hv.Bars((centres, levels.level_db[finite]), "band [Hz]", "level").opts(
        ylabel=f"{levels.weighting}-weighted level [dB{unit}]", xrotation=60, responsive=True, height=360,
        title=title, tools=["hover"], framewise=True)


def mesh_plot(field, units, title, height=300, max_width=420):
    """FE mesh (quad edges) with the vertical stress at the vertices, in display lengths, at its true aspect.

    The frame is ``height`` px tall, or less if it would then be wider than ``max_width`` px.
    """
    x, y = _len(units, field.vertices[0]), _len(units, field.vertices[1])
    spans = np.ptp(x), np.ptp(y)
    if spans[0] > 0 and spans[1] > 0:
        height = min(height, int(max_width * spans[1] / spans[0]))
    quads = field.quads.T
    pressure = du.from_si(units, "pressure", field.pressure)
    unit = _mm(units)
    edges = np.vstack([np.sort(quads[:, [a, b]], axis=1) for a, b in ((0, 1), (1, 2), (2, 3), (3, 0))])
    edges = np.unique(edges, axis=0)
    lines = hv.Segments((x[edges[:, 0]], y[edges[:, 0]], x[edges[:, 1]], y[edges[:, 1]]),
                        kdims=["x", "y", "x1", "y1"]).opts(color="#8e8e93", line_width=0.4)
    stress = hv.Points((x, y, pressure), kdims=["x", "y"], vdims=["stress"]).opts(
        color="stress", cmap="viridis", size=5, colorbar=True, tools=["hover"],
        clabel=f"−σ_yy [{du.label(units, 'pressure')}]")
    return (lines * stress).opts(
        hv.opts.Points(xlabel=f"x [{unit}]", ylabel=f"y above carcass line [{unit}]", data_aspect=1,
                       frame_height=height, title=title, framewise=True))


_CURVE = dict(responsive=True, height=260, tools=["hover"])


def carcass_stress(rib, units):
    """Carcass-line stress of the rib cell over its mean under contact, with the paper's five nodes (Fig. 9-11)."""
    mm = _mm(units)
    return (
        hv.Curve((_len(units, rib.carcass.x), rib.carcass.pressure / rib.mean_contact_pressure), "x", "stress",
                 label="rib cell")
        * hv.Scatter((_len(units, rib.node_x), rib.normalised_stress), "x", "stress",
                     label="the paper's 5 nodes (normalised to the least under contact)").opts(size=8, color="#ff3b30")
    ).opts(hv.opts.Curve(xlabel=f"x from rib centre [{mm}]", ylabel="stress / mean under contact", **_CURVE),
           hv.opts.Overlay(title=f"Carcass-line stress (Fig. 9-11): rib factor {rib.rib_factor:.3f}",
                           legend_position="bottom"))


def single_block(single, units):
    """Carcass-line stress under a single block over its centre value (Fig. 8)."""
    return hv.Curve((_len(units, single.carcass.x), single.carcass.pressure / single.centre_pressure),
                    "x", "stress").opts(
        xlabel=f"x from block centre [{_mm(units)}]", ylabel="stress / centre",
        title=f"Single block (Fig. 8): edge/centre {single.edge_to_centre_ratio:.3f}", **_CURVE)


def _nodes(count):
    return "ABCDEFGHIJKLMNOPQRSTUVWXYZ"[:count]


def stress_histories(frf, units):
    """Vertical stress at the driving point and the carcass nodes against time (Fig. 4)."""
    pressure = du.label(units, "pressure")
    curves = [hv.Curve((frf.time * 1e3, du.from_si(units, "pressure", frf.drive_stress)), "time", "stress",
                       label="driving point")]
    curves += [hv.Curve((frf.time * 1e3, du.from_si(units, "pressure", frf.carcass_stress[:, k])), "time", "stress",
                        label=f"carcass node {node}") for k, node in enumerate(_nodes(frf.carcass_stress.shape[1]))]
    return hv.Overlay(curves).opts(
        hv.opts.Curve(xlabel="time [ms]", ylabel=f"vertical stress [{pressure}]", **_CURVE),
        hv.opts.Overlay(title="Stress histories (Fig. 4)", legend_position="right"))


def frf_plot(frf, which):
    """FRF ``"magnitude"`` (Fig. 5) or ``"phase"`` (Fig. 6) at the carcass nodes, with the rod frequency C/(4H)."""
    values, ylabel = (frf.magnitude, "|FRF| [-]") if which == "magnitude" else (frf.phase_deg, "phase [deg]")
    title = (f"FRF magnitude (Fig. 5): peak {frf.peak_frequency:.0f} Hz, rod {frf.rod_frequency:.0f} Hz"
             if which == "magnitude" else "FRF phase (Fig. 6)")
    rod = hv.VLine(frf.rod_frequency, label="rod C/(4H)").opts(color="#ff3b30", line_dash="dashed")
    curves = [hv.Curve((frf.frequencies, values[:, k]), "frequency", which, label=f"node {node}")
              for k, node in enumerate(_nodes(values.shape[1]))]
    return hv.Overlay(curves + [rod]).opts(hv.opts.Curve(xlabel="frequency [Hz]", ylabel=ylabel, **_CURVE),
                                           hv.opts.Overlay(title=title, legend_position="right"))


#: SI unit of a sweep or comparison metric (core.sweep.SCALARS) → the display quantity it is shown in.
METRIC_QUANTITIES = {"N": "force", "Pa": "pressure", "m": "small_length"}


def metric_display(unit, units):
    """How a metric in SI ``unit`` is shown in ``units``: ``(label, SI values → display values)``.

    Forces, pressures and lengths take the display unit; a level re 1 N becomes a level
    re 1 of the display force (re 1 lbf is 20·log10(4.448) = 12.96 dB below re 1 N), as
    the Spectra tab gives it; frequencies and plain numbers stay.

    Examples
    --------
    >>> label, shown = metric_display("dB re 1 N", "US")
    >>> label, round(float(shown(0.0)), 2)
    ('dB re 1 lbf', -12.96)
    """
    if unit in METRIC_QUANTITIES:
        quantity = METRIC_QUANTITIES[unit]
        return du.label(units, quantity), lambda values: du.from_si(units, quantity, np.asarray(values, float))
    if unit.endswith("re 1 N"):
        force = du.label(units, "force")
        offset = 20 * np.log10(du.factor(units, "force"))
        return f"{unit[:-1]}{force}", lambda values: np.asarray(values, float) - offset
    return unit, lambda values: np.asarray(values, float)


#: Labels of the two designs of a comparison in its figures.
COMPARED = ("A (baseline)", "B (this design)")


def compared_spectra(comparison, zone, units):
    """A zone force's amplitude spectra of designs A and B of a :func:`core.sweep.compare` dataset, overlaid.

    On log axes: a line of zero amplitude (a constant force's whole spectrum) is left out.
    """
    force = du.label(units, "force")
    frequency = np.asarray(comparison["frequency"].values)
    keep = frequency > 0
    curves = []
    for label, name in zip(COMPARED, ("A", "B")):
        values = du.from_si(units, "force", comparison["amplitude"].sel(design=name, zone=zone).values)[keep]
        values = np.where(values > 0, values, np.nan)
        curves.append(hv.Curve((frequency[keep], values), "frequency", "amplitude", label=label))
    return hv.Overlay(curves).opts(
        hv.opts.Curve(logx=True, logy=True, xlabel="frequency [Hz]", ylabel=f"amplitude [{force}]",
                      responsive=True, height=320, tools=["hover"], framewise=True),
        hv.opts.Overlay(title=f"Amplitude spectra of zone {zone}: A and B", legend_position="right"))


def band_difference_plot(comparison, zone, title=None):
    """B − A of a zone force's 1/3-octave levels [dB] as bars, one slot for every band of the comparison.

    A band that is empty in either design (no spectral line in it) has no bar. Every band
    keeps its slot: bars that change in number between two frames of one figure break
    BokehJS's update (a "Size mismatch" error in the page).
    """
    difference = np.asarray(comparison["band_difference"].sel(zone=zone).values, float)
    centres = np.asarray(comparison["band"].values, float)
    bars = hv.Bars(([f"{c:g}" for c in centres], difference), "band [Hz]", "B − A").opts(
        ylabel="B − A [dB]", xrotation=60, responsive=True, height=300, tools=["hover"], framewise=True,
        title=title or f"1/3-octave level change B − A, zone {zone}", color="#4c78a8")
    return bars
