"""The exact area of polygons in every cell of a grid, by edge accumulation (Green's theorem).

This is the exact scan-line area of font rasterisers: every edge of the (consistently
oriented) rings is cut at the grid lines into pieces that each lie in one cell, and by
Green's theorem the area of the polygons in cell (i, j) is

    A[i, j] = -Σ_pieces in column strip i  Δx · clamp(ȳ - j, 0, 1)

(``x`` the row coordinate, ``y`` the column coordinate, both in cells; ``ȳ`` the mean
height of a piece, exact for a straight piece). A piece in cell (i, j*) gives
``-Δx (ȳ - j*)`` to its own cell and ``-Δx`` to every cell (i, j < j*): the second part
is a cumulative sum along the columns. Nothing is sampled, so an element that a block
edge crosses gets the covered fraction to round-off, and curves are exact to the chord
tolerance they were flattened to (:data:`core.tread.cad.outlines.CHORD_TOLERANCE`).

The rings' orientation must be consistent (exterior counter-clockwise, holes clockwise,
:func:`shapely.orient_polygons`) and the polygons must not overlap (a union), so that
the areas add.
"""

import numpy as np

from ...budget import check_memory

#: Peak bytes per edge piece of :func:`cell_areas` (its end points, parameters, cells and contributions).
BYTES_PER_PIECE = 160


def ring_edges(geometry):
    """The directed edges (x0, y0, x1, y1) of a polygonal geometry's rings, exterior CCW and holes CW [m].

    Parameters
    ----------
    geometry : shapely geometry
        A Polygon, MultiPolygon or collection (empty allowed); x along the rows, y across.

    Returns
    -------
    numpy.ndarray
        Shape (edges, 4) [m].

    Examples
    --------
    >>> import shapely
    >>> ring_edges(shapely.box(0, 0, 2, 1)).shape
    (4, 4)
    """
    import shapely

    parts = shapely.get_parts(geometry)
    polygons = parts[shapely.get_type_id(parts) == 3] if parts.size else parts
    if polygons.size == 0:
        return np.zeros((0, 4))
    rings = shapely.get_rings(shapely.orient_polygons(polygons, exterior_cw=False))
    coords, index = shapely.get_coordinates(rings, return_index=True)
    same = index[1:] == index[:-1]  # a ring is closed: its last point repeats the first
    return np.column_stack([coords[:-1][same], coords[1:][same]])


def cell_areas(edges, shape, cell, what="drawing"):
    """The area of the polygons bounded by ``edges`` in every cell of a grid starting at (0, 0) [m²].

    Parameters
    ----------
    edges : numpy.ndarray
        Directed edges (x0, y0, x1, y1) of oriented rings [m] (:func:`ring_edges`), x along the rows.
    shape : tuple of int
        (rows, cols) of the grid.
    cell : tuple of float
        (dx, dy) of a cell [m].
    what : str
        The input, for the memory budget's message.

    Returns
    -------
    numpy.ndarray
        Area in each cell [m²], float64, shape ``shape``; parts outside the grid are left out.

    Examples
    --------
    >>> import shapely
    >>> areas = cell_areas(ring_edges(shapely.box(0.5, 0.25, 1.5, 1.0)), (2, 2), (1.0, 1.0))
    >>> areas.tolist()
    [[0.375, 0.0], [0.375, 0.0]]
    """
    rows, cols = (int(n) for n in shape)
    dx, dy = (float(v) for v in cell)
    edges = np.asarray(edges, dtype=float).reshape(-1, 4)
    x0, y0, x1, y1 = (edges[:, k] / s for k, s in ((0, dx), (1, dy), (2, dx), (3, dy)))
    keep = x0 != x1  # an edge along the columns adds nothing (its Δx is 0)
    x0, y0, x1, y1 = x0[keep], y0[keep], x1[keep], y1[keep]
    # where each edge crosses a grid line: its pieces lie in one cell each
    fx0, fx1, fy0, fy1 = np.floor(x0), np.floor(x1), np.floor(y0), np.floor(y1)
    nx, ny = np.abs(fx1 - fx0).astype(np.int64), np.abs(fy1 - fy0).astype(np.int64)
    pieces = float(nx.sum() + ny.sum() + x0.size)
    check_memory(what, pieces, "edge pieces on the element grid", BYTES_PER_PIECE)
    t = [np.zeros(x0.size), np.ones(x0.size)]
    owner = [np.arange(x0.size), np.arange(x0.size)]
    for a0, a1, f0, f1, n in ((x0, x1, fx0, fx1, nx), (y0, y1, fy0, fy1, ny)):
        edge = np.repeat(np.arange(a0.size), n)
        if edge.size:
            step = np.arange(edge.size) - np.repeat(np.cumsum(n) - n, n)  # 0, 1, … within each edge
            up = a1[edge] > a0[edge]
            line = np.where(up, f0[edge] + 1 + step, f0[edge] - step)  # the grid lines crossed, in order
            t.append(np.clip((line - a0[edge]) / (a1[edge] - a0[edge]), 0.0, 1.0))
            owner.append(edge)
    t, owner = np.concatenate(t), np.concatenate(owner)
    order = np.lexsort((t, owner))
    t, owner = t[order], owner[order]
    inner = owner[1:] == owner[:-1]
    ta, tb, e = t[:-1][inner], t[1:][inner], owner[:-1][inner]
    ex, ey = x1[e] - x0[e], y1[e] - y0[e]
    xa, xb = x0[e] + ta * ex, x0[e] + tb * ex
    ya, yb = y0[e] + ta * ey, y0[e] + tb * ey
    i = np.floor(0.5 * (xa + xb)).astype(np.int64)
    j = np.floor(0.5 * (ya + yb)).astype(np.int64)
    step_x = xb - xa
    inside = (i >= 0) & (i < rows)
    i, j, step_x, ya, yb = i[inside], j[inside], step_x[inside], ya[inside], yb[inside]
    own = j >= 0  # a piece left of the grid covers none of it
    width = cols + 1  # an extra column takes the pieces right of the grid, which cover whole rows
    jc = np.minimum(j, cols)
    partial = np.bincount(i[own] * width + jc[own], weights=(-step_x * (0.5 * (ya + yb) - j))[own],
                          minlength=rows * width).reshape(rows, width)
    partial[:, cols] = 0.0
    cover = np.bincount(i[own] * width + jc[own], weights=-step_x[own], minlength=rows * width).reshape(rows, width)
    # a piece in column j* covers every column j < j* in full: the sum of the covers to the right
    behind = np.cumsum(cover[:, ::-1], axis=1)[:, ::-1]
    area = partial[:, :cols] + behind[:, 1:]
    return area * (dx * dy)
