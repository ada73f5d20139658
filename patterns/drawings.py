"""Tread drawings written as DXF (ezdxf) and SVG from one list of shapes, and their drawn areas (the truth).

A shape is given in tread coordinates, millimetres: ``along`` from the top of the pitch
(the rolling direction, entering first) and ``across`` from its left edge. A DXF sheet has
y up, so a shape lands at X = across, Y = -along; an SVG sheet has y down: X = across,
Y = along. The same shapes so make the same tread in both formats and in any unit.

Shapes (tuples): ``("rect", layer, along, across, length, width)``,
``("circle", layer, along, across, radius)``, ``("polygon", layer, [(along, across), …])``,
``("sipe", layer, [(along, across), …], width)`` (an open line with a width),
``("lines", layer, [(along, across), …])`` (a closed outline drawn as separate LINEs).
"""

import math

#: Size of the units a drawing may be written in [mm].
UNIT_MM = {"mm": 1.0, "in": 25.4, "cm": 10.0}
_INSUNITS = {"mm": 4, "in": 1, "cm": 5}


def write_dxf(path, shapes, pitch=None, unit="mm", insunits=True):
    """Write ``shapes`` (mm) as a DXF in ``unit``; ``pitch`` = (length, width) mm adds the PITCH rectangle."""
    import ezdxf

    scale = 1.0 / UNIT_MM[unit]
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = _INSUNITS[unit] if insunits else 0
    space = doc.modelspace()

    def sheet(points):
        return [(c * scale, -a * scale) for a, c in points]

    if pitch is not None:
        space.add_lwpolyline(sheet([(0, 0), (0, pitch[1]), (pitch[0], pitch[1]), (pitch[0], 0)]), close=True,
                             dxfattribs={"layer": "PITCH"})
    for shape in shapes:
        kind, layer = shape[0], shape[1]
        attributes = {"layer": layer}
        if kind == "rect":
            a, c, length, width = shape[2:]
            space.add_lwpolyline(sheet([(a, c), (a, c + width), (a + length, c + width), (a + length, c)]),
                                 close=True, dxfattribs=attributes)
        elif kind == "circle":
            a, c, r = shape[2:]
            space.add_circle((c * scale, -a * scale), r * scale, dxfattribs=attributes)
        elif kind == "polygon":
            space.add_lwpolyline(sheet(shape[2]), close=True, dxfattribs=attributes)
        elif kind == "sipe":
            space.add_lwpolyline(sheet(shape[2]), dxfattribs=dict(attributes, const_width=shape[3] * scale))
        elif kind == "lines":
            points = sheet(shape[2])
            for start, end in zip(points, points[1:] + points[:1]):
                space.add_line(start, end, dxfattribs=attributes)
        else:
            raise ValueError(f"unknown shape {kind!r}")
    doc.saveas(path)


def svg_text(shapes, pitch, unit="mm", physical=True):
    """The SVG of ``shapes`` (mm) in a sheet of ``pitch`` = (length, width) mm, one group per layer."""
    scale = 1.0 / UNIT_MM[unit]
    length, width = pitch[0] * scale, pitch[1] * scale
    size = f'width="{width:.12g}{unit}" height="{length:.12g}{unit}" ' if physical else ""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
             f'{size}viewBox="0 0 {width:.12g} {length:.12g}">']
    layers = {}
    for number, shape in enumerate(shapes):
        layers.setdefault(shape[1], []).append((number, shape))
    lines.append(f'<g inkscape:label="PITCH" id="layer-pitch"><rect id="pitch" x="0" y="0" width="{width:.12g}" '
                 f'height="{length:.12g}" fill="none"/></g>')
    for layer, items in layers.items():
        lines.append(f'<g inkscape:label="{layer}" id="layer-{layer.lower()}">')
        for number, shape in items:
            kind, ident = shape[0], f'id="{layer.lower()}-{number}"'
            if kind == "rect":
                a, c, h, w = (v * scale for v in shape[2:])
                lines.append(f'<rect {ident} x="{c:.12g}" y="{a:.12g}" width="{w:.12g}" height="{h:.12g}"/>')
            elif kind == "circle":
                a, c, r = (v * scale for v in shape[2:])
                lines.append(f'<circle {ident} cx="{c:.12g}" cy="{a:.12g}" r="{r:.12g}"/>')
            elif kind in ("polygon", "lines"):
                points = " ".join(f"{c * scale:.12g},{a * scale:.12g}" for a, c in shape[2])
                lines.append(f'<polygon {ident} points="{points}"/>')
            elif kind == "sipe":
                points = " ".join(f"{c * scale:.12g},{a * scale:.12g}" for a, c in shape[2])
                lines.append(f'<polyline {ident} points="{points}" fill="none" stroke="black" '
                             f'stroke-width="{shape[3] * scale:.12g}"/>')
            else:
                raise ValueError(f"unknown shape {kind!r}")
        lines.append("</g>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"


def write_svg(path, shapes, pitch, unit="mm", physical=True):
    """Write :func:`svg_text` to ``path``."""
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(svg_text(shapes, pitch, unit, physical))


def shape_area(shape):
    """The drawn area of one shape [mm²] (a circle's exact πr²; a sipe's length × width)."""
    kind = shape[0]
    if kind == "rect":
        return shape[4] * shape[5]
    if kind == "circle":
        return math.pi * shape[4] ** 2
    if kind in ("polygon", "lines"):
        points = shape[2]
        return 0.5 * abs(sum(a0 * c1 - a1 * c0 for (a0, c0), (a1, c1) in zip(points, points[1:] + points[:1])))
    if kind == "sipe":
        points = shape[2]
        return shape[3] * sum(math.dist(p, q) for p, q in zip(points, points[1:]))
    raise ValueError(f"unknown shape {kind!r}")
