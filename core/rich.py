"""What a notebook shows of a treadex object: a compact table of what matters, in HTML and as text.

Each summary is a title and rows ``(name, value, unit)`` (:func:`summary`), written once and
rendered two ways: :func:`html_table` for ``_repr_html_`` (Jupyter) and :func:`text_table`
for ``repr``. A tread's table carries a small image of T as an inline PNG (a data URI).
The values are shown in the units a designer reads (mm, km/h, kN·…), converted here at the
edge with the exact constants of :mod:`core.units`; the objects themselves stay SI.

Pure: numpy and imageio only; nothing here imports a plotting library.

Examples
--------
>>> from core.design import Design
>>> print(text_table(*summary(Design())).splitlines()[0])
Design
"""

import base64
import html

import numpy as np

from .errors import TreadexError
from .units import KMH, MILLIMETRE

#: Tallest and widest the image of T in a tread's table may be [px].
T_IMAGE_PIXELS = 160
#: Hex digits of a design key shown (the whole key is in the cell's title).
KEY_DIGITS = 12


def number(value, digits=4):
    """A figure as shown: an integer whole, a float to ``digits`` significant digits, "—" for None or NaN."""
    if value is None:
        return "—"
    if isinstance(value, (int, np.integer)):
        return f"{int(value)}"
    value = float(value)
    return f"{value:.{digits}g}" if np.isfinite(value) else "—"


# --------------------------------------------------------------------------- the summaries
def design_rows(design):
    """The design's key and its main settings."""
    tread, footprint, road, operating = design.tread, design.footprint, design.road, design.operating
    source = tread.pattern or (tread.image.filename if tread.image is not None else
                               tread.saved.filename if tread.saved is not None else "—")
    rows = [("design key", design.key[:KEY_DIGITS], ""),
            ("tread", source, ""),
            ("element size", number(tread.element_size / MILLIMETRE), "mm"),
            ("footprint", f"{footprint.kind} {number(footprint.length / MILLIMETRE)} × "
                          f"{number(footprint.width / MILLIMETRE)}", "mm"),
            ("load", number(operating.load), "N"),
            ("speed", number(operating.speed / KMH), "km/h"),
            ("road", road.kind + (f", seed {road.seed}" if road.kind in ("random", "aggregate") else ""), ""),
            ("contact model", road.contact, ""),
            ("run length", ", ".join(f"{k} {number(v)}" for k, v in operating.run_length.items()), ""),
            ("units shown", design.units, "")]
    return "Design", rows


def tread_rows(result):
    """A tread analysis (:class:`~core.tread.pipeline.TreadImageResult`): its grid, land/sea and pitches."""
    pattern = result.pattern
    rows = [("pattern", pattern.name or "tread", ""),
            ("grid", f"{pattern.shape[0]} × {pattern.shape[1]}", "elements"),
            ("element", f"{number(pattern.dx / MILLIMETRE)} × {number(pattern.dy / MILLIMETRE)}", "mm"),
            ("band", f"{number(pattern.circumferential_length / MILLIMETRE)} × "
                     f"{number(pattern.width / MILLIMETRE)}", "mm"),
            ("land/sea (contact ratio)", number(pattern.contact_ratio), "-"),
            ("mean T", number(pattern.t_mean), "-"),
            ("pitches", number(pattern.pitch_count), ""),
            ("segmentation", result.method, "")]
    return "Tread", rows


def footprint_rows(footprint):
    """A :class:`~core.contact.footprint.Footprint`: its grid, contact area, centre of pressure and G."""
    rows = [("grid", f"{footprint.shape[0]} × {footprint.shape[1]}", "elements"),
            ("element", f"{number(footprint.dx / MILLIMETRE)} × {number(footprint.dy / MILLIMETRE)}", "mm"),
            ("contact area", number(footprint.contact_area / MILLIMETRE**2), "mm²"),
            ("centre of pressure x", f"{round(footprint.cop_x / MILLIMETRE, 3) + 0.0:g}", "mm"),  # no round-off digits
            ("G max", number(footprint.g_max), "-"),
            ("model", str(footprint.parameters.get("model", "—")), "")]
    return "Footprint", rows


def road_rows(road):
    """A :class:`~core.road.surface.RoadSurface`: its grid, size and texture (ISO 13473-1)."""
    try:
        statistics = road.statistics()
        mpd, rms = statistics.mpd / MILLIMETRE, statistics.rms / MILLIMETRE
    except TreadexError:  # a road shorter than one 100 mm baseline
        mpd = rms = None
    rows = [("grid", f"{road.shape[0]} × {road.shape[1]}", "elements"),
            ("size", f"{number(road.length / MILLIMETRE)} × {number(road.width / MILLIMETRE)}", "mm"),
            ("MPD", number(mpd), "mm"),
            ("RMS height", number(rms), "mm"),
            ("kind", str(road.parameters.get("kind", "—")), "")]
    return "Road", rows


def run_rows(run):
    """A :class:`~core.rolling.run.RollingRun`: its sampling, the pitch tone and the mean force."""
    k = run.kinematics
    peak = run.dominant_peak("leading")
    rows = [("steps", number(k.steps), ""),
            ("time step", number(k.time_step * 1e6), "µs"),
            ("duration", number(k.duration * 1e3), "ms"),
            ("speed", number(k.speed / KMH), "km/h"),
            ("pitch frequency", number(run.pitch_frequency), "Hz"),
            ("leading-zone peak", number(peak.frequency), "Hz"),
            ("quasi-static limit C/(4h)", number(run.tread_natural_frequency), "Hz"),
            ("Nyquist", number(k.nyquist), "Hz"),
            ("mean total force", number(float(np.mean(run.result.total_force))), "N"),
            ("zones", ", ".join(run.result.zone_force), ""),
            ("contact model", run.contact, "")]
    return "Rolling run", rows


def simulation_rows(simulation):
    """A :class:`~core.simulation.Simulation`: its design key, tread and the run's figures."""
    _, run = run_rows(simulation.run)
    rows = [("design key", simulation.design.key[:KEY_DIGITS], ""),
            ("tread", simulation.pattern.name or "tread", ""),
            *run,
            ("notes", str(len(simulation.notes)), "")]
    return "Simulation", rows


def response_rows(response):
    """A :class:`~core.response.response.BeltResponse`: the belt, its modes and the spindle force's peak."""
    line = int(np.argmax(np.abs(response.spindle_force))) if response.frequency.size else None
    rows = [("belt model", response.belt.model, ""),
            ("modes summed", number(int(np.count_nonzero(response.modes.kept))), ""),
            ("upper frequency", number(response.upper_frequency), "Hz"),
            ("lines", number(int(response.frequency.size)), ""),
            ("output points", ", ".join(response.points), ""),
            ("spindle force peak", "—" if line is None else number(response.frequency[line]), "Hz"),
            ("rotating", "yes" if response.rotation_speed else "no", "")]
    return "Belt response", rows


def summary(obj):
    """``(title, rows)`` of a treadex object: a Design, Simulation, tread, footprint, road, run or response.

    Dispatched on the class's name: the classes bind this module's functions as their
    ``repr``, so it imports none of them. A sweep's dataset is summarised by its accessor
    (:mod:`core.sweep.accessor`).
    """
    rows = SUMMARIES.get(type(obj).__name__)
    if rows is None:
        raise TypeError(f"summary: no summary of a {type(obj).__name__}")
    return rows(obj)


#: The summary of each class, by its name.
SUMMARIES = {"Design": design_rows, "Simulation": simulation_rows, "TreadImageResult": tread_rows,
             "Footprint": footprint_rows, "RoadSurface": road_rows, "RollingRun": run_rows,
             "BeltResponse": response_rows}


# --------------------------------------------------------------------------- rendering
def text_table(title, rows):
    """The summary as aligned text: the title, then ``name  value unit`` a line."""
    width = max((len(name) for name, _, _ in rows), default=0)
    lines = [title] + [f"  {name.ljust(width)}  {value}{' ' + unit if unit else ''}" for name, value, unit in rows]
    return "\n".join(lines)


def html_table(title, rows, image=None):
    """The summary as a small HTML table (escaped text); ``image`` a ``data:`` URI shown above it."""
    escape = html.escape
    body = "".join(f"<tr><th style='text-align:left'>{escape(name)}</th><td style='text-align:left'>"
                   f"{escape(str(value))}</td><td style='text-align:left'>{escape(unit)}</td></tr>"
                   for name, value, unit in rows)
    picture = (f"<img class='treadex-image' alt='T' src='{image}' style='image-rendering:pixelated'/>"
               if image is not None else "")
    return (f"<div class='treadex-summary'><strong>{escape(title)}</strong>{picture}"
            f"<table><tbody>{body}</tbody></table></div>")


def t_image(pattern, pixels=T_IMAGE_PIXELS):
    """The first square stretch of T (white = contact, T = 1) as grey uint8, at most ``pixels`` on a side."""
    rows = min(pattern.shape[0], max(1, int(np.ceil(pattern.width / pattern.dx))))
    T = np.asarray(pattern.T[:rows], float)
    step = max(1, int(np.ceil(max(T.shape) / pixels)))
    return np.round(np.clip(T[::step, ::step], 0.0, 1.0) * 255).astype(np.uint8)


def png_data_uri(image):
    """A uint8 image (grey or RGB) as a ``data:image/png;base64,…`` URI."""
    import imageio.v3 as iio

    return "data:image/png;base64," + base64.b64encode(iio.imwrite("<bytes>", image, extension=".png")).decode()


def html_of(obj):
    """``_repr_html_`` of a treadex object: its :func:`summary` table, a tread's with its image of T."""
    title, rows = summary(obj)
    image = png_data_uri(t_image(obj.pattern)) if title == "Tread" else None
    return html_table(title, rows, image)


def text_of(obj):
    """``repr`` of a treadex object: its :func:`summary` as text."""
    return text_table(*summary(obj))

