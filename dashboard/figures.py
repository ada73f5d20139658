"""The figures of a simulation's results: what the app's tabs draw, and what ``simulation.plot`` returns.

``core.plotting`` (the accessor ``simulation.plot``) imports this module by name when a
figure is asked for; the views of :mod:`dashboard.views` call the same functions, so a
figure in a notebook or a script is the figure of the app's tab. Each function takes a
core result and the display units ("SI" or "US") and returns a HoloViews object built
with :mod:`dashboard.plots`; a tab adds only its own interaction (zoom kept, taps, ink).

The figures need HoloViews' Bokeh backend: the first figure of a process that has no
backend loaded loads it (:func:`dashboard.plots.configure`), so ``hv.save(figure, "f.html")``
works in a plain script.
"""

import holoviews as hv
import numpy as np

from core import spectra
from core.errors import TreadexError

from . import plots
from . import units as du

#: The spectrum kinds of :func:`spectrum`, by the lower-case name a script gives → the Spectra tab's name.
SPECTRUM_KINDS = {"amplitude": "amplitude", "psd": "PSD", "orders": "orders"}
#: The weightings of :func:`third_octave`: A-weighted, or none (Z).
WEIGHTINGS = ("A", "Z")
#: The Tire response tab's figures, in the order of :func:`response`'s layout.
RESPONSE_FIGURES = ("dispersion", "excitation", "velocity", "levels", "spindle")


def ready():
    """:func:`dashboard.plots.configure` unless this process has it (a script, a notebook: the app has)."""
    import bokeh.core.validation.check as check
    from bokeh.core.validation.warnings import FIXED_SIZING_MODE

    if hv.Store.current_backend != "bokeh" or not hv.Store.renderers or FIXED_SIZING_MODE not in check.__silencers__:
        plots.configure()


def _units(units):
    if units not in du.SYSTEMS:
        raise TreadexError(f"units: expected one of {', '.join(du.SYSTEMS)}, got {units!r}")
    return units


# --------------------------------------------------------------------------- the Tread tab
def pattern_window(pattern):
    """Rows of the band shown in the T and IT maps: a square stretch, or the whole of a shorter band."""
    return min(pattern.shape[0], int(np.ceil(pattern.width / pattern.dx)))


def tread(tread_result, design, units="SI", backdrop="image", selected=None, interactive=True):
    """The tread image with its segmentation and groove outlines, and the design's brush strokes over it."""
    ready()
    image = plots.tread_image(tread_result, _units(units), selected, backdrop=backdrop, interactive=interactive)
    title = hv.Store.lookup_options("bokeh", image, "plot").kwargs["title"]
    return (image * strokes_layer(design, units)).opts(title=title)  # a product drops the title


#: Colours of the brush modes (ink and applied strokes).
BRUSH_COLOURS = {"paint": "#34c759", "erase": "#ff2d55"}


def strokes_layer(design, units):
    """The design's strokes as paths, one layer per mode (always both: empty without strokes)."""
    strokes = () if design is None else design.tread.strokes
    layers = []
    for mode, colour in BRUSH_COLOURS.items():
        paths = [(du.from_si(units, "small_length", np.array([p[1] for p in s.points])),
                  du.from_si(units, "small_length", np.array([p[0] for p in s.points])))
                 for s in strokes if s.mode == mode]
        layers.append(hv.Path([np.column_stack(p) for p in paths], kdims=["across", "along"], label=mode).opts(
            color=colour, line_width=4, alpha=0.5, show_legend=False))
    return hv.Overlay(layers)


def pattern(tread_result, units="SI", which="T"):
    """T or IT over the first square stretch of the band."""
    ready()
    if which not in ("T", "IT"):
        raise TreadexError(f"which: expected 'T' or 'IT', got {which!r}")
    pattern = tread_result.pattern
    window = pattern_window(pattern)
    array = (pattern.T if which == "T" else pattern.IT)[:window]
    title = "T (Eq. 4-7)" if which == "T" else "IT (contact)"
    return plots.band_image(array, pattern.dx, pattern.dy, _units(units),
                            f"{title}: first {window} of {pattern.shape[0]} rows", f"{which} [-]", cmap="viridis")


# --------------------------------------------------------------------------- the Footprint tab
#: Frame height and largest frame width of the P map and of the G and R maps [px]: the G and R maps sit
#: side by side in a 1366 px wide window.
P_HEIGHT, P_WIDTH = 400, 560
MAP_HEIGHT, MAP_WIDTH = 260, 300


def _step(run, step):
    if isinstance(step, bool) or not isinstance(step, (int, np.integer)) or not 0 <= step:
        raise TreadexError(f"step: expected a time step 0..{run.kinematics.steps - 1}, got {step!r}")
    return min(int(step), run.kinematics.steps - 1)


def pressure(run, units="SI", step=0, fixed_colours=True):
    """P on the patch at a time step (Eq. 7), its colour range fixed over the run or not, the probes marked."""
    ready()
    units = _units(units)
    step = _step(run, step)
    frame = du.from_si(units, "pressure", run.result.frame(step))
    label = du.label(units, "pressure")
    clim = None
    if fixed_colours:
        clim = (0, float(du.from_si(units, "pressure", np.max(run.result.p_avg)) * run.footprint.g_max * 1.2))
    t = run.result.time[step]
    image = plots.patch_image(frame, run.footprint.dx, run.footprint.dy, units,
                              f"P at step {step} (t = {t * 1e3:.2f} ms), Eq. 7 · tap adds a probe",
                              f"P [{label}]", cmap="inferno", clim=clim, height=P_HEIGHT, max_width=P_WIDTH)
    probes = run.result.setup.probes
    if probes:
        n, m = run.footprint.shape
        x = [du.from_si(units, "small_length", (n / 2 - i - 0.5) * run.footprint.dx) for i, _ in probes]
        y = [du.from_si(units, "small_length", (j + 0.5 - m / 2) * run.footprint.dy) for _, j in probes]
        return image * hv.Points((y, x)).opts(color="cyan", size=9, marker="x")
    return image


def footprint(footprint, units="SI"):
    """G on the patch (mean 1 over the contact), leading edge up."""
    ready()
    return plots.patch_image(footprint.G, footprint.dx, footprint.dy, _units(units),
                             "G (global distribution, mean 1)", "G [-]", height=MAP_HEIGHT, max_width=MAP_WIDTH)


def road(run, units="SI", step=0):
    """The road pressure R under the patch at a time step."""
    ready()
    units = _units(units)
    step = _step(run, step)
    R = run.result.road_under_patch(step) * run.footprint.mask
    return plots.patch_image(du.from_si(units, "pressure", R), run.footprint.dx, run.footprint.dy, units,
                             f"R (road texture) at step {step}", f"R [{du.label(units, 'pressure')}]",
                             cmap="magma", height=MAP_HEIGHT, max_width=MAP_WIDTH)


# --------------------------------------------------------------------------- the Histories tab
def history_names(run):
    """The zones, ribs and probes of a run whose force histories can be drawn."""
    result = run.result
    return list(result.zone_force) + [f"probe {i},{j}" for i, j in result.setup.probes]


def histories(run, units="SI", zones=("leading", "trailing")):
    """Force histories of zones, ribs and probes against time; TreadexError for a name the run has not."""
    ready()
    names = history_names(run)
    unknown = [z for z in zones if z not in names]
    if unknown:
        raise TreadexError(f"zones: {unknown[0]!r} is not one of {', '.join(names)}")
    return plots.histories(run, _units(units), list(zones))


def global_history(run, units="SI", which="p_avg"):
    """One of P_avg, the centre of pressure and the moments against time (``which`` of plots.GLOBAL_HISTORIES)."""
    ready()
    if which not in plots.GLOBAL_HISTORIES:
        raise TreadexError(f"which: expected one of {', '.join(plots.GLOBAL_HISTORIES)}, got {which!r}")
    return plots.global_history(run, _units(units), which)


# --------------------------------------------------------------------------- the Spectra tab
def _signal(run, units, zone):
    if zone not in run.result.zone_force:
        raise TreadexError(f"zone: {zone!r} is not one of {', '.join(run.result.zone_force)}")
    return du.from_si(units, "force", run.result.zone_force[zone])


def spectrum(run, units="SI", zone="leading", kind="amplitude", window="hann", harmonics=5):
    """A zone force's amplitude, PSD (Welch) or order spectrum with the pitch harmonics, the quasi-static limit
    and Nyquist marked (:func:`core.spectra.spectrum_markers`)."""
    ready()
    units = _units(units)
    if str(kind).lower() not in SPECTRUM_KINDS:
        raise TreadexError(f"kind: expected one of {', '.join(SPECTRUM_KINDS)}, got {kind!r}")
    kind = SPECTRUM_KINDS[str(kind).lower()]
    signal = _signal(run, units, zone)
    dt = run.kinematics.time_step
    label = du.label(units, "force")

    def markers(maximum):
        return spectra.spectrum_markers(run, maximum, harmonics)

    if kind == "PSD":
        s = spectra.power_spectral_density(signal, dt, unit=label)
        return plots.spectrum_plot(s.frequency, s.values, f"PSD [{s.unit}]", f"PSD of zone {zone} (Welch)",
                                   markers(s.frequency[-1]))
    # a run of whole revolutions: its exact lines (rectangular window), drawn as stems
    s = spectra.amplitude_spectrum(signal, dt, window=None if run.periodic else window, unit=label,
                                   periodic=run.periodic)
    draw = plots.line_spectrum_plot if s.periodic else plots.spectrum_plot
    how = "exact lines, whole revolutions" if s.periodic else f"{s.window} window"
    if kind == "orders":
        rotation = run.kinematics.rotation_frequency
        marks = {k: spectra.frequency_to_order(np.asarray(v), rotation)
                 for k, v in markers(s.frequency[-1]).items()}
        return draw(spectra.frequency_to_order(s.frequency, rotation), s.values, f"amplitude [{label}]",
                    f"Order spectrum of zone {zone} ({how})", marks, xlabel="order [events per revolution]",
                    xunit="")
    return draw(s.frequency, s.values, f"amplitude [{label}]", f"Amplitude spectrum of zone {zone} ({how})",
                markers(s.frequency[-1]))


def third_octave(run, units="SI", zone="leading", weighting="A"):
    """A zone force's 1/3-octave band levels, A-weighted (``weighting`` "A") or not ("Z")."""
    ready()
    units = _units(units)
    if weighting not in WEIGHTINGS:
        raise TreadexError(f"weighting: expected 'A' or 'Z' (none), got {weighting!r}")
    signal = _signal(run, units, zone)
    levels = spectra.third_octave_levels(signal, run.kinematics.time_step, a_weighted=weighting == "A",
                                         unit=du.label(units, "force"))
    return plots.band_levels_plot(levels, f"1/3-octave levels of zone {zone}")


# --------------------------------------------------------------------------- the Tire response and Sweep tabs
def response(response, units=None, which=None):
    """The belt response's figures of the Tire response tab: one (``which``) or all five in a layout."""
    from .views.response import dispersion_plot, excitation_plot, levels_plot, spindle_plot, velocity_plot

    ready()
    functions = {"dispersion": dispersion_plot, "excitation": excitation_plot, "velocity": velocity_plot,
                 "levels": levels_plot, "spindle": spindle_plot}
    if which is None:
        return hv.Layout([functions[name](response) for name in RESPONSE_FIGURES]).cols(2)
    if which not in functions:
        raise TreadexError(f"which: expected one of {', '.join(RESPONSE_FIGURES)}, got {which!r}")
    return functions[which](response)


def campbell(dataset, units="SI", at=None):
    """The Campbell diagram of a speed sweep run with spectra (the Sweep tab's)."""
    from .views.sweep import campbell_plot

    ready()
    return campbell_plot(dataset, _units(units), at)
