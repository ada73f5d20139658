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


# --------------------------------------------------------------------------- the library's drawings
def block_tiebar_pitch():
    """One 32 × 160 mm pitch of a block pattern (DXF): three circumferential grooves, shoulder slots, holes,
    two sipes and a tie-bar in the centre groove."""
    shapes = [("rect", "TREAD", 0.0, 0.0, 32.0, 160.0)]
    shapes += [("rect", "GROOVE", 0.0, c, 32.0, w) for c, w in ((30.0, 8.0), (76.0, 10.0), (122.0, 8.0))]
    shapes += [("rect", "GROOVE", 14.0, 0.0, 4.0, 30.0), ("rect", "GROOVE", 14.0, 130.0, 4.0, 30.0)]
    shapes += [("circle", "GROOVE", 6.0, 15.0, 2.0), ("circle", "GROOVE", 26.0, 145.0, 2.0)]
    shapes += [("sipe", "SIPE", [(8.0, 40.0), (8.0, 74.0)], 0.4), ("sipe", "SIPE", [(24.0, 40.0), (24.0, 74.0)], 0.4)]
    shapes += [("rect", "TIEBAR", 10.0, 76.0, 6.0, 10.0)]
    return shapes, (32.0, 160.0), "dxf", "A block pitch with a tie-bar (0.6 of the tread height) in its centre groove."


def directional_pitch():
    """One 30 × 150 mm pitch of slanted blocks (SVG), each with a round hole."""
    shapes = []
    for k in range(4):
        c0 = 5.0 + 36.0 * k
        shapes.append(("polygon", "TREAD", [(0.0, c0), (0.0, c0 + 28.0), (30.0, c0 + 34.0), (30.0, c0 + 6.0)]))
        shapes.append(("circle", "GROOVE", 15.0, c0 + 17.0, 2.5))
    return shapes, (30.0, 150.0), "svg", "A directional pitch of four slanted blocks, each with a round hole."


DRAWINGS = {"block-tiebar-pitch": block_tiebar_pitch, "directional-pitch": directional_pitch}


def drawing_truth(shapes, pitch):
    """The role areas of a library drawing from its shapes, by closed forms [mm²].

    The library's shapes are laid out so that these add: grooves, holes and sipes lie inside the rubber
    without overlapping one another, and a tie-bar lies inside its groove.
    """
    rib = sum(shape_area(s) for s in shapes if s[1] == "TIEBAR")
    void = sum(shape_area(s) for s in shapes if s[1] in ("GROOVE", "SIPE")) - rib
    rubber = sum(shape_area(s) for s in shapes if s[1] == "TREAD")
    return {"contact": rubber - void - rib, "void": void, "rib:0.6": rib} if rib else {"contact": rubber - void,
                                                                                      "void": void}


def generate_drawings(out_dir):
    """Write every library drawing and its truth (``<name>.json``) into ``out_dir``; returns the names."""
    import json
    from pathlib import Path

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name, make in DRAWINGS.items():
        shapes, pitch, kind, description = make()
        filename = f"{name}.{kind}"
        (write_dxf if kind == "dxf" else write_svg)(out / filename, shapes, pitch)
        record = {"name": name, "drawing": filename, "description": description, "pitch_mm": list(pitch),
                  "role_areas_mm2": drawing_truth(shapes, pitch),
                  "provenance": {"generator": "patterns/generate.py", "function": f"patterns.drawings.{make.__name__}",
                                 "synthetic": True}}
        (out / f"{name}.json").write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    return list(DRAWINGS)
