"""Corrections of a segmentation: brush strokes that paint or erase contact, kept as vectors.

A stroke is a polyline of points [along, across] in metres from the top-left corner of
the analysed image (after deskew and crop, as annotation points), a brush width in
metres and a mode: ``paint`` makes the pixels it covers contact, ``erase`` makes them
groove. The strokes are part of the design (``tread.strokes``) and are applied in
order, after the segmentation and its cleanup and before the groove regions, so a
project or a script reproduces the same T whatever drew them.

A pixel is covered when its centre lies within half the width of the polyline (a
round brush); a stroke of one point is a dot.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError, describe
from ..units import MILLIMETRE

#: Stroke modes: ``paint`` sets contact, ``erase`` sets groove.
STROKE_MODES = ("paint", "erase")
#: Most points a design's strokes may hold together (a guard on project files).
MAX_STROKE_POINTS = 100_000


@dataclass(frozen=True)
class Stroke:
    """One brush stroke on the analysed image.

    Attributes
    ----------
    mode : str
        ``paint`` (contact) or ``erase`` (groove).
    width : float
        Brush width (diameter) [m].
    points : tuple of tuple of float
        Polyline points (along, across) from the analysed image's top-left corner [m].
    """

    mode: str
    width: float
    points: tuple

    def to_dict(self):
        """The record of a design (SI, metres)."""
        return {"mode": self.mode, "width": self.width, "points": [list(p) for p in self.points]}


def _finite(value, where):
    number = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    if not number or not math.isfinite(value):
        raise TreadexError(f"{where}: expected a finite number, got {describe(value)}")
    return float(value)


def parse_strokes(data, source="strokes"):
    """Strokes from JSON values: a list of ``{"mode", "width", "points"}`` records (metres) or Stroke objects.

    Examples
    --------
    >>> parse_strokes([{"mode": "erase", "width": 1e-3, "points": [[0.01, 0.02], [0.01, 0.03]]}])[0].points
    ((0.01, 0.02), (0.01, 0.03))
    >>> parse_strokes([{"mode": "rub", "width": 1e-3, "points": [[0, 0]]}])
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: strokes[0].mode: 'rub' is not one of paint, erase
    """
    if isinstance(data, (str, bytes, dict)) or not isinstance(data, (list, tuple)):
        raise TreadexError(f"{source}: expected a list of strokes, got {describe(data)}")
    strokes, total = [], 0
    for index, record in enumerate(data):
        where = f"{source}[{index}]"
        if isinstance(record, Stroke):
            record = record.to_dict()
        if not isinstance(record, dict):
            raise TreadexError(f"{where}: expected an object with mode, width and points, got {describe(record)}")
        unknown = sorted(set(record) - {"mode", "width", "points"})
        if unknown or not {"mode", "width", "points"} <= set(record):
            raise TreadexError(f"{where}: needs exactly 'mode', 'width' [m] and 'points' [[along, across] in m]"
                               + (f", got {unknown[0]!r}" if unknown else ""))
        mode = record["mode"]
        if mode not in STROKE_MODES:
            raise TreadexError(f"{where}.mode: {describe(mode) if not isinstance(mode, str) else repr(mode)} is not "
                               f"one of {', '.join(STROKE_MODES)}")
        width = _finite(record["width"], f"{where}.width")
        if width <= 0:
            raise TreadexError(f"{where}.width: must be > 0, got {width!r} m")
        points = record["points"]
        if isinstance(points, (str, bytes)) or not isinstance(points, (list, tuple)) or not points:
            raise TreadexError(f"{where}.points: expected a non-empty list of [along, across] in m, got "
                               f"{describe(points)}")
        total += len(points)
        if total > MAX_STROKE_POINTS:
            raise TreadexError(f"{source}: more than {MAX_STROKE_POINTS} points in all")
        parsed = []
        for i, point in enumerate(points):
            if isinstance(point, (str, bytes)) or not isinstance(point, (list, tuple)) or len(point) != 2:
                raise TreadexError(f"{where}.points[{i}]: expected [along, across] in m, got {describe(point)}")
            parsed.append(tuple(_finite(v, f"{where}.points[{i}]") for v in point))
        strokes.append(Stroke(mode=mode, width=width, points=tuple(parsed)))
    return tuple(strokes)


def stroke_mask(shape, pixel_size, stroke):
    """Pixels whose centre lies within half the stroke's width of its polyline.

    Parameters
    ----------
    shape : tuple of int
        (rows, cols) of the analysed image.
    pixel_size : tuple of float
        (dx, dy) along the rows and across the columns [m].
    stroke : Stroke

    Returns
    -------
    numpy.ndarray of bool

    Examples
    --------
    >>> line = Stroke("erase", 1e-3, ((2.5e-3, 0.0), (2.5e-3, 10e-3)))
    >>> stroke_mask((5, 10), (1e-3, 1e-3), line).sum(axis=1).tolist()
    [0, 0, 10, 0, 0]
    """
    dx, dy = pixel_size
    rows, cols = shape
    mask = np.zeros(shape, dtype=bool)
    radius = stroke.width / 2
    points = np.asarray(stroke.points, dtype=float)
    starts, ends = points[:-1] if len(points) > 1 else points, points[1:] if len(points) > 1 else points
    for (a0, c0), (a1, c1) in zip(starts, ends):
        # the pixel window of this segment's capsule, then each centre's distance to the segment
        r_lo = max(int(math.floor((min(a0, a1) - radius) / dx)), 0)
        r_hi = min(int(math.ceil((max(a0, a1) + radius) / dx)), rows)
        c_lo = max(int(math.floor((min(c0, c1) - radius) / dy)), 0)
        c_hi = min(int(math.ceil((max(c0, c1) + radius) / dy)), cols)
        if r_lo >= r_hi or c_lo >= c_hi:
            continue
        along = ((np.arange(r_lo, r_hi) + 0.5) * dx)[:, None]
        across = ((np.arange(c_lo, c_hi) + 0.5) * dy)[None, :]
        da, dc = a1 - a0, c1 - c0
        length2 = da * da + dc * dc
        # a segment shorter than a picometre is a point (and its squared length cannot underflow a division)
        t = 0.0 if length2 <= 1e-24 else np.clip(((along - a0) * da + (across - c0) * dc) / length2, 0, 1)
        distance2 = (along - a0 - t * da) ** 2 + (across - c0 - t * dc) ** 2
        mask[r_lo:r_hi, c_lo:c_hi] |= distance2 <= radius * radius
    return mask


def apply_strokes(contact, pixel_size, strokes):
    """The contact with the strokes applied in order (paint: contact, erase: groove).

    Parameters
    ----------
    contact : numpy.ndarray of bool
        Contact of the analysed image.
    pixel_size : tuple of float
        (dx, dy) [m].
    strokes : sequence of Stroke

    Returns
    -------
    numpy.ndarray of bool
        A new array (``contact`` is not changed).

    Raises
    ------
    TreadexError
        A stroke that covers no pixel of the image (it lies outside it).
    """
    contact = np.array(contact, dtype=bool, copy=True)
    mm = 1 / MILLIMETRE
    for index, stroke in enumerate(strokes):
        covered = stroke_mask(contact.shape, pixel_size, stroke)
        if not covered.any():
            first = stroke.points[0]
            length, width = contact.shape[0] * pixel_size[0] * mm, contact.shape[1] * pixel_size[1] * mm
            raise TreadexError(f"strokes[{index}]: the {stroke.mode} stroke from ({first[0] * mm:g}, "
                               f"{first[1] * mm:g}) mm covers no pixel of the image ({length:g} x {width:g} mm)")
        contact[covered] = stroke.mode == "paint"
    return contact
