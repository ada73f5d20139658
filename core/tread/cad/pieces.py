"""What a drawing reader returns: the drawn pieces (point lists) of each layer, and the drawing's unit.

Both readers (:mod:`~core.tread.cad.dxf`, :mod:`~core.tread.cad.svg`) flatten every curve
to :data:`CHORD_TOLERANCE` and hand on plain point lists; :mod:`~core.tread.cad.outlines`
joins, checks and classifies them.
"""

import math
from dataclasses import dataclass

import numpy as np

#: Largest distance between a flattened curve and its chords [m]: 1 µm, so a 5 mm hole's area is exact to
#: about 1e-4 of itself (the area lost to chords is about 2/3 · tolerance · perimeter).
CHORD_TOLERANCE = 1e-6
#: Largest gap between the ends of two lines, arcs or open polylines that are joined into one outline [m].
JOIN_TOLERANCE = 10e-6


@dataclass(frozen=True)
class Piece:
    """One drawn line or outline, flattened.

    Attributes
    ----------
    layer : str
        Its layer (DXF layer; SVG top-level group).
    entity : str
        What it is, for messages: ``"LWPOLYLINE #1A3"`` (DXF handle) or ``"path id=groove-3"``.
    points : numpy.ndarray
        (n, 2) points in drawing coordinates [m] (DXF: y up; SVG: y down).
    closed : bool
        A closed outline (the last point joins the first).
    width : float
        Its stroke or constant width [m] (a sipe drawn as a line); 0 for none.
    """

    layer: str
    entity: str
    points: np.ndarray
    closed: bool
    width: float = 0.0


@dataclass(frozen=True)
class DrawnPieces:
    """Every piece of a drawing, in metres, with what the reader found.

    Attributes
    ----------
    pieces : tuple of Piece
    kind : str
        ``"dxf"`` or ``"svg"``.
    y_down : bool
        The drawing's y axis points down (SVG): the top of the sheet is its smallest y.
    layers : tuple of str
        Every layer that holds a piece, in the order found.
    unit : float
        Size of the drawing's unit [m].
    source : str
        The file, for messages.
    """

    pieces: tuple
    kind: str
    y_down: bool
    layers: tuple
    unit: float
    source: str


def arc_points(centre, radius, start, end, sagitta):
    """Points of a circular arc from angle ``start`` to ``end`` [rad] (counter-clockwise when end > start).

    The step keeps every chord within ``sagitta`` of the arc [same unit as ``radius``].

    Examples
    --------
    >>> arc_points((0.0, 0.0), 1.0, 0.0, math.pi / 2, 1e-3).shape[1]
    2
    """
    span = end - start
    step = 2.0 * math.acos(max(-1.0, 1.0 - sagitta / radius)) if sagitta < radius else math.pi / 2
    count = max(2, math.ceil(abs(span) / step))
    angle = start + span * np.linspace(0.0, 1.0, count + 1)
    return np.column_stack([centre[0] + radius * np.cos(angle), centre[1] + radius * np.sin(angle)])
