"""Reading a DXF drawing with ezdxf: every outline of the modelspace, blocks expanded, in metres.

LWPOLYLINE and 2-D POLYLINE (their bulges as exact arcs), LINE, ARC, CIRCLE, ELLIPSE and
SPLINE (ezdxf's own flattening of the entity), HATCH boundary paths
(:func:`ezdxf.path.from_hatch`; their arc edges are ezdxf's cubic Bézier curves, within about
3e-4 of their radius) and INSERT (the block's entities, recursively; an entity
on layer ``0`` takes the INSERT's layer, as CAD programs draw it). Curves are flattened
to :data:`~core.tread.cad.pieces.CHORD_TOLERANCE`. The unit is the header's
``$INSUNITS``, or ``unit`` when the file has none.
"""

import math

import numpy as np

from ...errors import TreadexError
from ...units import INCH, MILLIMETRE
from .pieces import CHORD_TOLERANCE, DrawnPieces, Piece, arc_points

#: Size of the $INSUNITS codes a tread is drawn in [m] (exact; other codes from ezdxf.units).
_INSUNITS = {1: INCH, 2: 12 * INCH, 4: MILLIMETRE, 5: 10 * MILLIMETRE, 6: 1.0, 13: 1e-6, 14: 0.1}
#: Units a drawing without $INSUNITS may be given in, and their size [m].
DRAWING_UNITS = {"mm": MILLIMETRE, "cm": 10 * MILLIMETRE, "m": 1.0, "in": INCH}


def unit_size(unit, where="unit"):
    """The size of a drawing unit named ``mm``, ``cm``, ``m`` or ``in`` [m]."""
    if unit not in DRAWING_UNITS:
        raise TreadexError(f"{where}: {unit!r} is not one of {', '.join(DRAWING_UNITS)}")
    return DRAWING_UNITS[unit]


def read_dxf(path, unit=None, source=None):
    """The pieces of a DXF file's modelspace, in metres (:class:`~core.tread.cad.pieces.DrawnPieces`).

    Parameters
    ----------
    path : str or path-like
        The DXF file.
    unit : str, optional
        The drawing's unit when its header has no ``$INSUNITS`` (``mm``, ``cm``, ``m``, ``in``).
    source : str, optional
        The file's name in messages (default: the path).

    Raises
    ------
    TreadexError
        A file that is not a readable DXF; no unit in the file and none given.
    """
    import ezdxf

    source = source or str(path)
    try:
        doc = ezdxf.readfile(str(path))
    except Exception as exc:  # ezdxf raises IOError, DXFStructureError, UnicodeDecodeError, ValueError…
        text = str(exc).strip().splitlines()
        raise TreadexError(f"drawing: {source} is not a readable DXF file ({text[0] if text else type(exc).__name__})"
                           ) from None
    code = int(doc.header.get("$INSUNITS", 0) or 0)
    if code:
        size = _INSUNITS.get(code)
        if size is None:
            size = ezdxf.units.conversion_factor(code, ezdxf.units.M)
    elif unit is not None:
        size = unit_size(unit, "tread.unit")
    else:
        raise TreadexError(f"drawing: {source} states no unit ($INSUNITS is 0, unitless); give its unit "
                           f"(--unit {'|'.join(DRAWING_UNITS)})")
    sagitta = CHORD_TOLERANCE / size
    pieces, layers = [], []
    for entity in doc.modelspace():
        for piece in _pieces(entity, entity.dxf.layer, "", sagitta, source):
            pieces.append(Piece(piece.layer, piece.entity, piece.points * size, piece.closed, piece.width * size))
            if piece.layer not in layers:
                layers.append(piece.layer)
    return DrawnPieces(pieces=tuple(pieces), kind="dxf", y_down=False, layers=tuple(layers), unit=size, source=source)


def _name(entity, within):
    handle = entity.dxf.handle
    own = f"{entity.dxftype()} #{handle}" if handle else entity.dxftype()
    return f"{within} > {own}" if within else own


def _pieces(entity, layer, within, sagitta, source):
    """The pieces of one entity in drawing units (an INSERT's recursively)."""
    kind = entity.dxftype()
    name = _name(entity, within)
    try:
        if kind == "INSERT":
            inner = f"{name} (block {entity.dxf.name})"
            for child in entity.virtual_entities():
                child_layer = child.dxf.layer if child.dxf.layer != "0" else layer
                yield from _pieces(child, child_layer, inner, sagitta, source)
            return
        if kind in ("LWPOLYLINE", "POLYLINE"):
            yield from _polyline(entity, layer, name, sagitta)
        elif kind == "LINE":
            start, end = entity.dxf.start, entity.dxf.end
            yield Piece(layer, name, np.array([[start.x, start.y], [end.x, end.y]]), False)
        elif kind in ("ARC", "CIRCLE"):
            if tuple(entity.dxf.extrusion) == (0.0, 0.0, 1.0):  # in the plane: its points at once
                centre, radius = entity.dxf.center, entity.dxf.radius
                start, end = ((0.0, 2 * math.pi) if kind == "CIRCLE" else
                              (math.radians(entity.dxf.start_angle), math.radians(entity.dxf.end_angle)))
                end = end + 2 * math.pi if end <= start else end
                points = arc_points((centre.x, centre.y), radius, start, end, sagitta)
            else:
                points = _xy(entity.flattening(sagitta))
            yield Piece(layer, name, points, kind == "CIRCLE")
        elif kind in ("ELLIPSE", "SPLINE"):
            points = _xy(entity.flattening(sagitta))
            closed = bool(len(points) > 2 and np.allclose(points[0], points[-1], rtol=0, atol=sagitta))
            yield Piece(layer, name, points, closed)
        elif kind == "HATCH":
            from ezdxf import path as ezpath

            for number, boundary in enumerate(ezpath.from_hatch(entity)):
                points = _xy(boundary.flattening(sagitta))
                if len(points) >= 3:
                    yield Piece(layer, f"{name} boundary {number}", points, True)
    except TreadexError:
        raise
    except Exception as exc:  # a broken entity: name it
        raise TreadexError(f"drawing: {source}: {name} on layer {layer!r} cannot be read ({exc})") from None


def _polyline(entity, layer, name, sagitta):
    """An LWPOLYLINE or 2-D POLYLINE, its bulges as arcs flattened to ``sagitta``."""
    from ezdxf.math import bulge_to_arc

    if entity.dxftype() == "LWPOLYLINE":
        rows = list(entity.get_points("xyb"))
        closed = bool(entity.closed)
        width = float(entity.dxf.const_width) if entity.dxf.hasattr("const_width") else 0.0
    else:
        if not entity.is_2d_polyline:
            return
        rows = [(v.dxf.location.x, v.dxf.location.y, v.dxf.bulge) for v in entity.vertices]
        closed = bool(entity.is_closed)
        width = float(entity.dxf.default_start_width) if entity.dxf.hasattr("default_start_width") else 0.0
    if len(rows) < 2:
        return
    vertices = np.array([(x, y) for x, y, _ in rows], dtype=float)
    bulges = [b for _, _, b in rows]
    count = len(rows) if closed else len(rows) - 1
    out = [vertices[:1]]
    for k in range(count):
        start, end, bulge = vertices[k], vertices[(k + 1) % len(rows)], bulges[k]
        if bulge:
            centre, a0, a1, radius = bulge_to_arc(tuple(start), tuple(end), bulge)
            arc = arc_points((centre.x, centre.y), radius, a0, a1 + (2 * math.pi if a1 < a0 else 0.0), sagitta)
            if np.hypot(*(arc[0] - start)) > np.hypot(*(arc[0] - end)):  # ezdxf's arc runs counter-clockwise
                arc = arc[::-1]
            arc[0], arc[-1] = start, end  # the vertices exactly
            out.append(arc[1:])
        else:
            out.append(end[None, :])
    points = np.concatenate(out)
    if entity.dxf.hasattr("extrusion") and tuple(entity.dxf.extrusion) != (0.0, 0.0, 1.0):
        ocs = entity.ocs()
        points = _xy(ocs.points_to_wcs([(x, y, 0.0) for x, y in points]))
    yield Piece(layer, name, points, closed, width)


def _xy(vertices):
    return np.array([(v.x, v.y) for v in vertices], dtype=float).reshape(-1, 2)
