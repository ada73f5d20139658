"""CAD drawings (DXF, SVG) on the element grid: exact areas against independent oracles, units, formats, pitches."""

import math

import numpy as np
import pytest
import shapely

from core.tread.cad.band import drawing_layout, drawing_on_grid
from core.tread.cad.coverage import cell_areas, ring_edges
from core.tread.cad.drawing import analyse_tread_drawing, read_drawing
from core.tread.cad.outlines import pitch_outlines
from core.tread.rib_factor import rib_factor_law
from patterns.drawings import shape_area, write_dxf, write_svg

MM = 1e-3


def supersampled(geometry, shape, cell, n):
    """Brute-force oracle: the fraction of n × n sample points (cell-centred) of each cell inside ``geometry``."""
    rows, cols = shape
    offsets = (np.arange(n) + 0.5) / n
    x = (np.arange(rows)[:, None] + offsets[None, :]).ravel() * cell[0]
    y = (np.arange(cols)[:, None] + offsets[None, :]).ravel() * cell[1]
    inside = shapely.contains_xy(geometry, x[:, None], y[None, :])
    return inside.reshape(rows, n, cols, n).mean(axis=(1, 3))


def exact_by_shapely(geometry, shape, cell):
    """Independent exact oracle: shapely 2's vectorised intersection of every cell box with the geometry."""
    rows, cols = shape
    i, j = np.indices(shape)
    boxes = shapely.box(i * cell[0], j * cell[1], (i + 1) * cell[0], (j + 1) * cell[1])
    return shapely.area(shapely.intersection(boxes, geometry)) / (cell[0] * cell[1])


# --------------------------------------------------------------------------- the exact coverage
def test_lattice_rectangles_match_the_supersampled_oracle_within_one_over_n_squared():
    """Rectangles whose edges lie on the sample lattice (off the element grid): every fraction within 1/N²."""
    n, cell = 8, (1.0, 1.0)
    rng = np.random.default_rng(3)
    boxes = []
    for _ in range(6):  # corners on the 1/N lattice, at least one sample step wide
        (x0, x1), (y0, y1) = np.sort(rng.integers(0, 10 * n, 2)) / n, np.sort(rng.integers(0, 8 * n, 2)) / n
        boxes.append(shapely.box(x0, y0, x1 + 1 / n, y1 + 1 / n))
    geometry = shapely.union_all(boxes)
    fraction = cell_areas(ring_edges(geometry), (10, 8), cell) / 1.0
    assert ((fraction > 0) & (fraction < 1)).any()  # edges cross elements
    assert np.abs(fraction - supersampled(geometry, (10, 8), cell, n)).max() <= 1 / n**2


def test_any_polygon_matches_the_oracles():
    """A rotated, holed polygon: equal to shapely's exact cell intersections to round-off, and within the
    supersampling bound of the brute-force oracle (the boundary crosses at most 4N + 4 of a cell's N² samples)."""
    outer = shapely.affinity.rotate(shapely.box(1.3, 1.2, 8.9, 6.7), 17.0, origin="centroid")
    geometry = outer.difference(shapely.Point(5.1, 3.8).buffer(1.7, quad_segs=64))
    shape, cell, n = (12, 10), (0.9, 0.8), 48
    fraction = cell_areas(ring_edges(geometry), shape, cell) / (cell[0] * cell[1])
    assert np.abs(fraction - exact_by_shapely(geometry, shape, cell)).max() < 1e-12
    assert np.abs(fraction - supersampled(geometry, shape, cell, n)).max() <= (4 * n + 4) / n**2
    assert abs(fraction.sum() * cell[0] * cell[1] - geometry.area) < 1e-12 * geometry.area


# --------------------------------------------------------------------------- through the files
BLOCKS = [("rect", "TREAD", 1.0, 2.0, 12.0, 9.0),  # edges on the 1 mm grid
          ("rect", "TREAD", 14.37, 3.61, 11.29, 7.77),  # off it
          ("polygon", "TREAD", [(2.2, 14.1), (27.9, 15.3), (26.4, 27.8), (4.1, 25.2)]),
          ("rect", "GROOVE", 5.0, 17.0, 3.3, 6.6)]  # a hole in the polygon
PITCH = (30.0, 30.0)


def drawn_contact_area():
    return sum(shape_area(s) for s in BLOCKS if s[1] == "TREAD") - shape_area(BLOCKS[3])


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("drawings")
    paths = {"mm.dxf": folder / "mm.dxf", "in.dxf": folder / "in.dxf", "mm.svg": folder / "mm.svg",
             "in.svg": folder / "in.svg"}
    write_dxf(paths["mm.dxf"], BLOCKS, PITCH, unit="mm")
    write_dxf(paths["in.dxf"], BLOCKS, PITCH, unit="in")
    write_svg(paths["mm.svg"], BLOCKS, PITCH, unit="mm")
    write_svg(paths["in.svg"], BLOCKS, PITCH, unit="in")
    return paths


@pytest.mark.parametrize("name", ["mm.dxf", "in.dxf", "mm.svg", "in.svg"])
def test_total_area_of_t_is_the_drawn_contact_area(files, name):
    result = analyse_tread_drawing(files[name], element_size=1e-3)
    pattern = result.pattern
    area = pattern.T.sum() * pattern.dx * pattern.dy
    assert abs(area - drawn_contact_area() * MM**2) <= 1e-9 * area
    assert pattern.shape == (30, 30)


def test_same_t_in_millimetres_inches_dxf_and_svg(files):
    results = [analyse_tread_drawing(files[name], element_size=1.5e-3).pattern.T for name in files]
    for other in results[1:]:
        np.testing.assert_allclose(other, results[0], rtol=0, atol=1e-9)


def test_circular_holes_within_a_thousandth_of_pi_r_squared(tmp_path):
    holes = [(6.0, 6.0, 3.0), (18.3, 7.7, 4.4), (10.5, 20.2, 2.5)]
    shapes = [("rect", "TREAD", 0.0, 0.0, 30.0, 30.0)] + [("circle", "GROOVE", a, c, r) for a, c, r in holes]
    for suffix, write in ((".dxf", write_dxf), (".svg", write_svg)):
        path = tmp_path / f"holes{suffix}"
        write(path, shapes, PITCH)
        outlines = pitch_outlines(read_drawing(path))
        for a, c, r in holes:
            hole = outlines.void.intersection(shapely.Point(a * MM, c * MM).buffer(1.01 * r * MM))
            assert hole.area == pytest.approx(math.pi * (r * MM) ** 2, rel=1e-3)
        pattern = analyse_tread_drawing(path, element_size=1e-3).pattern
        void = (1 - pattern.T).sum() * pattern.dx * pattern.dy
        assert void == pytest.approx(sum(math.pi * (r * MM) ** 2 for _, _, r in holes), rel=1e-3)


def test_lines_and_arcs_join_and_a_sipe_is_its_width(tmp_path):
    square = [(2.0, 2.0), (2.0, 20.0), (20.0, 20.0), (20.0, 2.0)]
    shapes = [("lines", "TREAD", square), ("sipe", "SIPE", [(10.0, 4.0), (10.0, 18.0)], 0.4)]
    path = tmp_path / "lines.dxf"
    write_dxf(path, shapes, (24.0, 24.0))
    pattern = analyse_tread_drawing(path, element_size=1e-3).pattern
    area = pattern.T.sum() * pattern.dx * pattern.dy
    assert area == pytest.approx((18 * 18 - 14 * 0.4) * MM**2, rel=1e-9)
    # the 0.4 mm sipe is narrower than an element and still takes its area from the elements it crosses
    assert pattern.T[9, 8] == pytest.approx(0.8, abs=1e-9) and pattern.T[10, 8] == pytest.approx(0.8, abs=1e-9)


def test_rib_region_takes_the_rib_law(tmp_path):
    shapes = [("rect", "TREAD", 0.0, 0.0, 20.0, 8.0), ("rect", "TREAD", 0.0, 12.0, 20.0, 8.0),
              ("rect", "TIEBAR", 6.0, 8.0, 6.0, 4.0)]
    path = tmp_path / "tiebar.svg"
    write_svg(path, shapes, (20.0, 20.0))
    result = analyse_tread_drawing(path, element_size=1e-3)
    law = rib_factor_law("paper")
    ((ratio, width, factor),) = result.drawing.rib_factors
    assert ratio == 0.6 and width == pytest.approx(4e-3, rel=1e-6)
    assert factor == float(law.factor(0.6, 4e-3))
    T = result.pattern.T
    assert np.all(T[6:12, 8:12] == pytest.approx(factor)) and np.all(T[:6, 8:12] == 0)
    assert np.all(result.pattern.IT[6:12, 8:12] == 0)


# --------------------------------------------------------------------------- one pitch, then the sequence
def test_one_pitch_repeated_by_a_five_pitch_sequence(files):
    from core.cli import main
    from core.tread.pitch import pitch_lengths

    sequence = "SMLMS"
    result = analyse_tread_drawing(files["mm.dxf"], element_size=1e-3, pitch_sequence=sequence)
    band = result.drawing
    ratios = {"S": 0.8, "M": 1.0, "L": 1.2}
    circumference = PITCH[0] * MM * sum(ratios[c] for c in sequence) / ratios["M"]
    assert result.pattern.circumferential_length == pytest.approx(circumference, rel=1e-12)
    lengths = pitch_lengths(sequence, circumference)
    np.testing.assert_allclose(band.pitch_starts, np.concatenate([[0], np.cumsum(lengths)[:-1]]), rtol=1e-12)
    # each pitch holds the drawn contact scaled by its ratio
    per_pitch = drawn_contact_area() * MM**2
    assert result.pattern.T.sum() * result.pattern.dx * result.pattern.dy == pytest.approx(
        per_pitch * sum(ratios[c] for c in sequence), rel=1e-9)
    # the band's c_h from its pitch starts, against `treadex pitch analyse`
    import contextlib
    import io
    import json

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["pitch", "analyse", sequence, "--json"]) == 0
    analysed = json.loads(out.getvalue())
    orders = np.array(analysed["orders"])
    c_h = np.abs(np.exp(-2j * np.pi * orders[:, None] * band.pitch_starts[None, :] / circumference).mean(axis=1))
    np.testing.assert_allclose(c_h, analysed["amplitudes"], atol=1e-12)


def test_a_full_band_drawing_is_read_as_it_is(tmp_path):
    shapes = [("rect", "TREAD", 0.0, 0.0, 100.0, 10.0), ("rect", "GROOVE", 40.0, 0.0, 5.0, 10.0)]
    path = tmp_path / "band.svg"
    write_svg(path, shapes, (100.0, 10.0))
    outlines = pitch_outlines(read_drawing(path))
    layout = drawing_layout(outlines)
    assert layout.count == 1 and layout.circumference_m == pytest.approx(0.1)
    band = drawing_on_grid(outlines, layout, 1e-3, rib_factor_law("paper"), 0.5)
    assert band.T.shape == (100, 10) and np.all(band.T[40:45] == 0) and np.all(band.T[:40] == 1)


def test_a_pitch_length_instead_of_a_pitch_rectangle(tmp_path):
    shapes = [("rect", "TREAD", 0.0, 0.0, 20.0, 10.0), ("rect", "GROOVE", 8.0, 0.0, 2.0, 10.0)]
    path = tmp_path / "nopitch.dxf"
    write_dxf(path, shapes, None)
    drawn = pitch_outlines(read_drawing(path))
    assert drawn.full_band and drawn.length == pytest.approx(0.02)
    # the drawn rubber runs 20 mm; a 25 mm pitch leaves 5 mm of groove at its end
    result = analyse_tread_drawing(path, pitch_length=25e-3, pitch_sequence="MM", element_size=1e-3)
    T = result.pattern.T
    assert T.shape == (50, 10) and not result.drawing.outlines.full_band
    np.testing.assert_allclose(T[:, 0], np.tile([1] * 8 + [0] * 2 + [1] * 10 + [0] * 5, 2), atol=1e-12)


def test_outline_rings_are_the_band_s_outlines(files):
    """The rings drawn over T (report, app, docs): each pitch's, scaled; their signed areas add to the role's."""
    result = analyse_tread_drawing(files["mm.svg"], element_size=1e-3, pitch_sequence="SML")
    rings = result.drawing.outline_rings()

    def signed(points):
        x, y = points[:, 0], points[:, 1]
        return 0.5 * np.sum(x[:-1] * y[1:] - x[1:] * y[:-1])

    contact = [signed(p) for role, p in rings if role == "contact"]
    assert len(contact) % 3 == 0 and min(contact) < 0 < max(contact)  # exteriors and a hole, in each pitch
    assert sum(contact) == pytest.approx(drawn_contact_area() * MM**2 * 3.0, rel=1e-9)
    last = max(p[:, 0].max() for _, p in rings)  # the L pitch's polygon reaches 27.9 of its 30 mm, scaled by 1.2
    assert last == pytest.approx(result.pattern.circumferential_length - 2.1e-3 * 1.2, rel=1e-12)


# --------------------------------------------------------------------------- every entity kind, against closed forms
def test_dxf_entities_bulges_ellipse_spline_hatch_and_blocks(tmp_path):
    import ezdxf

    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    space = doc.modelspace()
    space.add_lwpolyline([(0, 0), (100, 0), (100, -100), (0, -100)], close=True, dxfattribs={"layer": "PITCH"})
    # a slot: two 10 mm straight sides and two half circles of radius 2 bulging out of the clockwise outline
    # (bulge -1), 10 × 4 + π·2², as ezdxf's own path of it
    space.add_lwpolyline([(5, -5, 0, 0, 0), (15, -5, 0, 0, -1), (15, -9, 0, 0, 0), (5, -9, 0, 0, -1)], format="xyseb",
                         close=True, dxfattribs={"layer": "TREAD"})
    space.add_ellipse((40, -20), major_axis=(8, 0), ratio=0.5, dxfattribs={"layer": "TREAD"})  # π·8·4
    hatch = space.add_hatch(dxfattribs={"layer": "TREAD"})
    hatch.paths.add_polyline_path([(60, -5), (80, -5), (80, -15), (60, -15)], is_closed=True)  # 200
    angles = np.linspace(0, 2 * np.pi, 33)[:-1]
    space.add_spline_control_frame([(20 + 6 * np.cos(a), -60 + 6 * np.sin(a)) for a in angles] + [(26, -60)],
                                   dxfattribs={"layer": "TREAD"})  # a closed fit through a circle: ≈ π·6²
    block = doc.blocks.new("LUG")
    block.add_lwpolyline([(0, 0), (6, 0), (6, -3), (0, -3)], close=True)  # layer 0: takes the INSERT's
    space.add_blockref("LUG", (60, -50), dxfattribs={"layer": "TREAD", "xscale": 2.0})  # 12 × 3
    space.add_blockref("LUG", (60, -70), dxfattribs={"layer": "TREAD", "rotation": 90})  # 6 × 3, turned
    path = tmp_path / "entities.dxf"
    doc.saveas(path)
    drawn = read_drawing(path)
    names = {p.entity.split(" #")[0].split(" > ")[-1] for p in drawn.pieces}
    assert {"LWPOLYLINE", "ELLIPSE", "HATCH", "SPLINE"} <= names
    assert sum("INSERT" in p.entity and p.layer == "TREAD" for p in drawn.pieces) == 2
    contact = pitch_outlines(read_drawing(path)).contact
    parts = sorted(shapely.get_parts(contact), key=lambda p: p.area)
    areas = sorted([10 * 4 + math.pi * 4, math.pi * 32, 200, math.pi * 36, 36, 18])
    assert len(parts) == len(areas)
    for part, area in zip(parts, areas):  # polygons exactly, curves within their chords (0.1 %)
        assert part.area / MM**2 == pytest.approx(area, rel=1e-9 if area in (200, 36, 18) else 1e-3)


def test_svg_transforms_arcs_beziers_and_ellipses(tmp_path):
    svg = """<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="50mm" viewBox="0 0 200 100">
<g id="TREAD">
  <g transform="translate(10,10) scale(2)"><rect id="r" x="0" y="0" width="10" height="5"/></g>
  <path id="circle" d="M 100 50 A 10 10 0 1 0 120 50 A 10 10 0 1 0 100 50 Z"/>
  <ellipse id="e" cx="160" cy="30" rx="12" ry="6" transform="rotate(30 160 30)"/>
  <path id="quarter" d="M 40 80 L 60 80 C 60 91.0457 51.0457 100 40 100 Z"/>
</g></svg>"""
    path = tmp_path / "shapes.svg"
    path.write_text(svg)
    contact = pitch_outlines(read_drawing(path)).contact
    unit = 0.5 * MM  # 100 mm over 200 user units
    parts = sorted(shapely.get_parts(contact), key=lambda p: p.area)
    # the rect scaled by 2; a circle of arcs; a turned ellipse; a quarter disc drawn as a cubic Bézier
    expected = sorted([20 * 10, math.pi * 100, math.pi * 72, 0.5 * 20 * 20 + math.pi * 400 / 4 - 20 * 20 / 2])
    for part, area in zip(parts, expected):
        assert part.area / unit**2 == pytest.approx(area, rel=1e-3)
    assert parts[0].area / unit**2 == pytest.approx(200, rel=1e-12)


def test_it_is_the_contact_fraction_at_the_threshold(files):
    low = analyse_tread_drawing(files["mm.dxf"], element_size=1e-3, it_threshold=0.2).drawing
    high = analyse_tread_drawing(files["mm.dxf"], element_size=1e-3, it_threshold=0.9).drawing
    np.testing.assert_array_equal(low.IT, low.contact >= 0.2 - 1e-6)
    np.testing.assert_array_equal(high.IT, high.contact >= 0.9 - 1e-6)
    assert high.IT.sum() < low.IT.sum()
