"""Reading an SVG drawing with svgpathtools: path, rect, circle, ellipse, polygon, polyline and line, in metres.

The layers are the root's top-level groups, named by ``inkscape:label`` or, failing that,
by ``id`` (elements outside every group are on layer ``""``). Every transform is applied
(:func:`svgpathtools.document.flattened_paths`). The unit is the root's ``width`` and
``height`` in mm, cm, in, pt or pc over its ``viewBox`` (without a viewBox a user unit is
a CSS pixel, 1/96 in); a root sized in pixels or not at all takes ``unit`` for its user
unit. Curves (Bézier, arcs) are flattened to
:data:`~core.tread.cad.pieces.CHORD_TOLERANCE`; an open path's ``stroke-width`` is its
width (a sipe drawn as a line).
"""

import re
import xml.etree.ElementTree as ElementTree

import numpy as np

from ...errors import TreadexError
from ...units import INCH, MILLIMETRE
from .dxf import DRAWING_UNITS, unit_size
from .pieces import CHORD_TOLERANCE, DrawnPieces, Piece

_SVG = "{http://www.w3.org/2000/svg}"
_INKSCAPE_LABEL = "{http://www.inkscape.org/namespaces/inkscape}label"
#: Physical lengths of the root's width and height [m per unit].
_LENGTH_UNITS = {"mm": MILLIMETRE, "cm": 10 * MILLIMETRE, "in": INCH, "pt": INCH / 72, "pc": INCH / 6}
_LENGTH = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([a-z%]*)\s*$")
#: A CSS pixel [m]: the user unit of an SVG without a viewBox.
CSS_PIXEL = INCH / 96


def read_svg(path, unit=None, source=None):
    """The pieces of an SVG file, in metres (:class:`~core.tread.cad.pieces.DrawnPieces`).

    Parameters
    ----------
    path : str or path-like
        The SVG file.
    unit : str, optional
        The size of a user unit when the root has no physical width and height (``mm``, ``cm``, ``m``, ``in``).
    source : str, optional
        The file's name in messages (default: the path).

    Raises
    ------
    TreadexError
        A malformed file; no physical size and no unit given.
    """
    from svgpathtools.document import CONVERSIONS, flattened_paths

    source = source or str(path)
    try:
        root = ElementTree.parse(str(path)).getroot()
    except (ElementTree.ParseError, OSError, ValueError) as exc:
        raise TreadexError(f"drawing: {source} is not a readable SVG file ({exc})") from None
    if root.tag != f"{_SVG}svg":
        raise TreadexError(f"drawing: {source} is not an SVG file (its root is <{root.tag}>, not <svg>)")
    sx, sy = _user_unit(root, unit, source)
    groups = [child for child in root if child.tag == f"{_SVG}g"]
    pieces, layers = [], []

    def add(layer, paths):
        for index, path in enumerate(paths):
            element = path.element
            tag = element.tag.replace(_SVG, "")
            name = f"{tag} id={element.get('id')}" if element.get("id") else f"{tag} #{index + 1} of layer {layer!r}"
            det = abs(np.linalg.det(path.transform[:2, :2]))
            width = _stroke_width(element) * np.sqrt(det) * np.sqrt(sx * sy)
            try:
                parts = path.continuous_subpaths()
            except Exception as exc:  # a path svgpathtools read but cannot split: name it
                raise TreadexError(f"drawing: {source}: {name} on layer {layer!r} cannot be read ({exc})") from None
            for number, part in enumerate(parts):
                if len(part) == 0:
                    continue
                points = _flatten(part, CHORD_TOLERANCE / min(sx, sy))
                points = points * np.array([sx, sy])
                label = name if len(parts) == 1 else f"{name} subpath {number + 1}"
                closed = bool(part.isclosed()) or tag in ("rect", "circle", "ellipse", "polygon")
                pieces.append(Piece(layer, label, points, closed, width))
                if layer not in layers:
                    layers.append(layer)

    try:
        # elements outside every group: the root without its groups
        bare = ElementTree.Element(root.tag, root.attrib)
        bare.extend(child for child in root if child.tag != f"{_SVG}g")
        add("", flattened_paths(bare, path_conversions=CONVERSIONS))
        for group in groups:
            layer = group.get(_INKSCAPE_LABEL) or group.get("id") or ""
            add(layer, flattened_paths(group, path_conversions=CONVERSIONS))
    except TreadexError:
        raise
    except Exception as exc:  # svgpathtools raises ValueError, IndexError… on malformed path data
        raise TreadexError(f"drawing: {source} holds malformed SVG geometry ({exc})") from None
    return DrawnPieces(pieces=tuple(pieces), kind="svg", y_down=True, layers=tuple(layers),
                       unit=float(np.sqrt(sx * sy)), source=source)


def _length(text):
    """(value, unit) of an SVG length ('160mm' → (160.0, 'mm')), None when absent or unreadable."""
    match = _LENGTH.match(text or "")
    return (float(match[1]), match[2]) if match else None


def _user_unit(root, unit, source):
    """The size of a user unit along x and y [m]."""
    width, height = _length(root.get("width")), _length(root.get("height"))
    box = root.get("viewBox")
    physical = width is not None and height is not None and width[1] in _LENGTH_UNITS and height[1] in _LENGTH_UNITS
    if physical:
        w_m, h_m = width[0] * _LENGTH_UNITS[width[1]], height[0] * _LENGTH_UNITS[height[1]]
        if box is None:
            return CSS_PIXEL, CSS_PIXEL
        try:
            values = [float(v) for v in re.split(r"[\s,]+", box.strip())]
        except ValueError:
            values = []
        if len(values) != 4 or values[2] <= 0 or values[3] <= 0:
            raise TreadexError(f"drawing: {source} has a malformed viewBox {box!r}")
        return w_m / values[2], h_m / values[3]
    if unit is not None:
        size = unit_size(unit, "tread.unit")
        return size, size
    found = f"width {root.get('width')!r}, height {root.get('height')!r}"
    raise TreadexError(f"drawing: {source} states no physical size ({found}; give the root's width and height in mm "
                       f"or in with a viewBox), or give its unit (--unit {'|'.join(DRAWING_UNITS)})")


def _stroke_width(element):
    """The element's stroke-width in user units (attribute or style), 0 without a stroke."""
    style = dict(part.split(":", 1) for part in (element.get("style") or "").split(";") if ":" in part)
    style = {k.strip(): v.strip() for k, v in style.items()}
    if (style.get("stroke") or element.get("stroke")) == "none":
        return 0.0
    value = _length(style.get("stroke-width") or element.get("stroke-width") or "")
    return value[0] if value is not None and value[1] in ("", "px") else 0.0


def _flatten(path, tolerance):
    """The points of a continuous svgpathtools path, each curve cut until its chords lie within ``tolerance``."""
    from svgpathtools import Line

    out = [np.array([path[0].start])]
    for segment in path:
        if isinstance(segment, Line):
            out.append(np.array([segment.end]))
            continue
        count = 8
        while True:
            t = np.linspace(0.0, 1.0, count + 1)
            points = np.array([segment.point(v) for v in t])
            middle = np.array([segment.point(v) for v in 0.5 * (t[:-1] + t[1:])])
            if np.abs(middle - 0.5 * (points[:-1] + points[1:])).max() <= tolerance or count >= 2**16:
                break
            count *= 2
        out.append(points[1:])
    points = np.concatenate(out)
    return np.column_stack([points.real, points.imag])
