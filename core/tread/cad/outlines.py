"""From a drawing's pieces to the outlines of one pitch, by role: contact, void and ribs, as shapely polygons.

* **Roles.** The layer table (the design's ``tread.layers``, :data:`DEFAULT_LAYERS`) gives each
  layer a role: ``contact`` (raised tread), ``void`` (groove or sipe) or ``rib:R`` (a
  non-contacting rib whose height ratio is R). Layer names match case-insensitively; the
  ``PITCH`` layer marks the pitch (:data:`PITCH_LAYER`); other layers are ignored.
* **Outlines.** A closed piece is an outline. Open lines, arcs and polylines of a layer are
  joined end to end into closed outlines when their ends lie within
  :data:`~core.tread.cad.pieces.JOIN_TOLERANCE`; an open piece with a width on a void layer
  is a sipe, buffered to that width (flat ends). Outlines nested in an outline of the same
  layer are its holes (an island in a hole is rubber again).
* **Precedence.** Ribs cut void and contact, void cuts contact: a groove drawn over a block
  is a groove, a tie-bar drawn in its groove is a rib. Without any contact outline the
  pitch rectangle is the contact (a drawing of grooves only).
* **Frame.** The pitch is the bounding rectangle of the ``PITCH`` layer, else the outlines'
  bounding box; ``pitch_length`` sets its length from the top. Coordinates become the
  tread's: x along the rolling direction from the top of the sheet (which enters the
  patch first, as an image's top row), y across from its left edge. Outlines are clipped
  to the pitch.
"""

import math
from dataclasses import dataclass

import numpy as np

from ...errors import TreadexError, describe
from .pieces import JOIN_TOLERANCE

#: Roles a layer may have: contact, void, or rib:R with R in (0, 1).
ROLE_NAMES = ("contact", "void", "rib:R")
#: The layer table of a new design: common layer names of tread drawings.
DEFAULT_LAYERS = {"TREAD": "contact", "CONTACT": "contact", "BLOCK": "contact", "GROOVE": "void", "VOID": "void",
                  "SIPE": "void", "TIEBAR": "rib:0.6"}
#: The layer whose bounding rectangle is one pitch.
PITCH_LAYER = "PITCH"


def parse_role(role, where="tread.layers"):
    """The (kind, ratio) of a role: ``contact`` → ("contact", 1), ``void`` → ("void", 0), ``rib:0.6`` → ("rib", 0.6).

    Examples
    --------
    >>> parse_role("rib:0.6"), parse_role("void")
    (('rib', 0.6), ('void', 0.0))
    """
    text = str(role).strip().lower()
    if text == "contact":
        return "contact", 1.0
    if text == "void":
        return "void", 0.0
    if text.startswith("rib:"):
        try:
            ratio = float(text[4:])
        except ValueError:
            ratio = math.nan
        if 0.0 < ratio < 1.0:
            return "rib", ratio
        raise TreadexError(f"{where}: rib role {role!r} needs a height ratio in (0, 1), like rib:0.6")
    raise TreadexError(f"{where}: unknown role {describe(role)}; valid: {', '.join(ROLE_NAMES)}")


def check_layers(layers, where="tread.layers"):
    """Refuse a layer table with an unknown role or a role for the PITCH layer; return it."""
    for layer, role in layers.items():
        if layer.upper() == PITCH_LAYER:
            raise TreadexError(f"{where}: layer {layer!r} marks the pitch and takes no role")
        parse_role(role, f"{where}.{layer}")
    return layers


@dataclass(frozen=True)
class PitchOutlines:
    """One drawn pitch by role, in tread coordinates (x along from the pitch's top, y across) [m].

    Attributes
    ----------
    contact : shapely geometry
        The contacting tread (void and ribs cut out).
    void : shapely geometry
        Grooves and sipes (ribs cut out).
    ribs : tuple of (float, shapely.Polygon)
        Each rib polygon with its height ratio.
    length, width : float
        The pitch's length along the rolling direction and its width [m].
    full_band : bool
        No PITCH rectangle and no pitch length: the drawing is the whole band.
    layers : tuple of str
        Every layer found in the drawing.
    source, kind : str
        The file and ``"dxf"`` or ``"svg"``.
    """

    contact: object
    void: object
    ribs: tuple
    length: float
    width: float
    full_band: bool
    layers: tuple
    source: str
    kind: str

    def role_areas(self):
        """The area of each role in the pitch as drawn {role: m²} (ribs by ratio, ``rib:0.6``)."""
        areas = {"contact": float(self.contact.area), "void": float(self.void.area)}
        for ratio, polygon in self.ribs:
            key = f"rib:{ratio:g}"
            areas[key] = areas.get(key, 0.0) + float(polygon.area)
        return areas


def pitch_outlines(drawn, layers=None, pitch_length=None):
    """The outlines of a drawing's pitch by role (:class:`PitchOutlines`).

    Parameters
    ----------
    drawn : DrawnPieces
        From :func:`~core.tread.cad.dxf.read_dxf` or :func:`~core.tread.cad.svg.read_svg`.
    layers : mapping, optional
        Layer → role (default :data:`DEFAULT_LAYERS`).
    pitch_length : float, optional
        Length of the pitch from the top of the drawing [m], instead of a PITCH rectangle.

    Raises
    ------
    TreadexError
        No outline on a known layer (the layers found are listed); an open outline whose gap
        exceeds the join tolerance (entity, layer, gap in mm, where); a self-intersecting
        outline (entity, layer, where).
    """
    import shapely

    table = {str(k).upper(): parse_role(v, f"tread.layers.{k}") for k, v in check_layers(
        dict(DEFAULT_LAYERS if layers is None else layers)).items()}
    source = drawn.source
    by_layer, frame_points = {}, []
    for piece in drawn.pieces:
        key = piece.layer.upper()
        if key == PITCH_LAYER:
            frame_points.append(piece.points)
        elif key in table:
            by_layer.setdefault(piece.layer, []).append(piece)
    if not by_layer:
        found = ", ".join(repr(layer) for layer in drawn.layers) or "none"
        raise TreadexError(f"drawing: {source} has no outline on a known layer (layers found: {found}; "
                           f"known: {', '.join(sorted(table))}; give the roles with --layers LAYER=ROLE,…)")
    flip = 1.0 if drawn.y_down else -1.0  # x grows from the top of the sheet down
    geometry = {}
    for layer, pieces in by_layer.items():
        geometry[layer] = _layer_geometry(layer, pieces, table[layer.upper()][0] == "void", source)
    all_points = np.concatenate([p.points for pieces in by_layer.values() for p in pieces])
    box_points = np.concatenate(frame_points) if frame_points else all_points
    left, top = box_points[:, 0].min(), (box_points[:, 1] * flip).min()
    width = box_points[:, 0].max() - left
    length = (box_points[:, 1] * flip).max() - top
    if pitch_length is not None:
        length = float(pitch_length)
    if not (width > 0 and length > 0):
        raise TreadexError(f"drawing: {source}: its pitch is {length * 1e3:.6g} × {width * 1e3:.6g} mm; it needs a "
                           "length and a width")

    def to_tread(coords):  # sheet (X, Y) → tread (x along from the top, y across from the left)
        return np.column_stack([coords[:, 1] * flip - top, coords[:, 0] - left])

    box = shapely.box(0.0, 0.0, length, width)
    placed = {layer: shapely.intersection(shapely.transform(g, to_tread), box) for layer, g in geometry.items()}
    by_role = {"contact": [], "void": [], "rib": {}}
    for layer, g in placed.items():
        kind, ratio = table[layer.upper()]
        if kind == "rib":
            by_role["rib"].setdefault(ratio, []).append(g)
        else:
            by_role[kind].append(g)
    rib_union = shapely.Polygon()
    ribs = []
    for ratio in sorted(by_role["rib"], reverse=True):  # a higher rib wins where two overlap
        region = shapely.difference(shapely.union_all(by_role["rib"][ratio]), rib_union)
        rib_union = shapely.union(rib_union, region)
        ribs.extend((ratio, part) for part in shapely.get_parts(region)
                    if part.geom_type == "Polygon" and part.area > 0)
    void = shapely.union_all(by_role["void"]) if by_role["void"] else shapely.Polygon()
    void = shapely.difference(void, rib_union)  # a tie-bar is drawn inside its groove
    contact = shapely.union_all(by_role["contact"]) if by_role["contact"] else box
    contact = shapely.difference(shapely.difference(contact, void), rib_union)
    return PitchOutlines(contact=_polygons(contact), void=_polygons(void), ribs=tuple(ribs), length=float(length),
                         width=float(width), full_band=not frame_points and pitch_length is None,
                         layers=drawn.layers, source=source, kind=drawn.kind)


def _polygons(geometry):
    """Only the polygonal parts of a geometry (an intersection may leave lines and points)."""
    import shapely

    parts = [p for p in shapely.get_parts(geometry) if p.geom_type == "Polygon" and not p.is_empty]
    return shapely.MultiPolygon(parts) if parts else shapely.MultiPolygon()


def _where(point):
    return f"at ({point[0] * 1e3:.4g}, {point[1] * 1e3:.4g}) mm"


def _layer_geometry(layer, pieces, void, source):
    """The region a layer's pieces enclose: outlines (joined chains, buffered sipes), nested ones as holes."""
    import shapely

    rings, sipes, open_pieces = [], [], []
    for piece in pieces:
        if piece.closed:
            rings.append((piece.entity, piece.points))
        elif void and piece.width > 0:
            sipes.append(shapely.buffer(shapely.LineString(piece.points), piece.width / 2, cap_style="flat"))
        else:
            open_pieces.append(piece)
    rings.extend(_join(layer, open_pieces, source))
    polygons = []
    for entity, points in rings:
        if len(points) < 3:
            continue
        polygon = shapely.Polygon(points)
        if not polygon.is_valid:
            reason = shapely.is_valid_reason(polygon)
            match = [float(v) for v in reason[reason.find("[") + 1 : reason.find("]")].split()] if "[" in reason else []
            where = _where(match) if len(match) >= 2 else ""
            raise TreadexError(f"drawing: {source}: {entity} on layer {layer!r} is a self-intersecting outline "
                               f"{where}".rstrip() + f" ({reason.split('[')[0].strip().lower()})")
        if polygon.area > 0:
            polygons.append(polygon)
    region = _nested(polygons)
    if sipes:
        region = shapely.union(region, shapely.union_all(sipes))
    return region


def _nested(polygons):
    """The region of outlines where one nested in another is its hole: by depth, added and cut in turn."""
    import shapely

    if not polygons:
        return shapely.Polygon()
    polygons = np.array(polygons, dtype=object)
    tree = shapely.STRtree(polygons)
    inner, outer = tree.query(polygons, predicate="within")
    keep = inner != outer
    depth = np.bincount(inner[keep], minlength=len(polygons))
    region = shapely.Polygon()
    for level in range(int(depth.max()) + 1):
        layer = shapely.union_all(polygons[depth == level])
        region = shapely.union(region, layer) if level % 2 == 0 else shapely.difference(region, layer)
    return region


def _join(layer, pieces, source):
    """Open pieces joined end to end into closed outlines (entity name, points); refused at a gap too wide."""
    rings = []
    remaining = list(pieces)
    while remaining:
        first = remaining.pop(0)
        chain, names = [first.points], [first.entity]
        while True:
            start, end = chain[0][0], chain[-1][-1]
            if len(names) > 1 or len(chain[0]) > 2:
                if np.hypot(*(end - start)) <= JOIN_TOLERANCE:
                    break  # closed
            if not remaining:
                gap = float(np.hypot(*(end - start)))
                raise TreadexError(f"drawing: {source}: {names[-1]} on layer {layer!r} leaves an open outline: "
                                   f"a gap of {gap * 1e3:.4g} mm {_where(end)}, above the "
                                   f"{JOIN_TOLERANCE * 1e3:g} mm join tolerance")
            heads = np.array([p.points[0] for p in remaining])
            tails = np.array([p.points[-1] for p in remaining])
            to_head, to_tail = np.hypot(*(heads - end).T), np.hypot(*(tails - end).T)
            k_head, k_tail = int(np.argmin(to_head)), int(np.argmin(to_tail))
            best = min(to_head[k_head], to_tail[k_tail])
            closing = float(np.hypot(*(end - start)))
            if best > JOIN_TOLERANCE:
                gap = min(best, closing)
                raise TreadexError(f"drawing: {source}: {names[-1]} on layer {layer!r} leaves an open outline: "
                                   f"a gap of {gap * 1e3:.4g} mm {_where(end)}, above the "
                                   f"{JOIN_TOLERANCE * 1e3:g} mm join tolerance")
            if to_head[k_head] <= to_tail[k_tail]:
                nxt = remaining.pop(k_head)
                chain.append(nxt.points[1:])
            else:
                nxt = remaining.pop(k_tail)
                chain.append(nxt.points[::-1][1:])
            names.append(nxt.entity)
        points = np.concatenate(chain)
        rings.append((names[0] if len(names) == 1 else f"{names[0]} (joined with {len(names) - 1} more)", points))
    return rings
