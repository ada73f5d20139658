"""The element grid: cell centres, the patch ↔ band row mapping, tapped cells and area averaging.

Conventions (every stage uses these; nothing else restates them):

* the **contact patch** has n rows and m columns; row 0 is the leading edge. Row i's
  centre lies ``x_i = (n/2 − i − 1/2)·dx`` ahead of the patch centre, column j's
  ``y_j = (j + 1/2 − m/2)·dy`` to the side;
* a **band** (the periodic tread band, the road) counts rows from its row 0 at
  ``s_i = (i + 1/2)·dx`` along it, with the same lateral centres;
* at time step k, patch row i holds **material row** ``k − i + n − 1`` of the band
  and of the road (see :mod:`core.rolling.kinematics`).

Area averaging is conservative: each destination cell takes the area-weighted mean
of the source cells it overlaps, with the overlaps computed exactly; parts of a
destination cell outside the source count as 0, so Σ value·cell area is kept for
destination grids that cover the source. The 1-D overlap operators are sparse
(cost linear in the cells); the tread pipeline (:mod:`core.tread.grid`,
:mod:`core.tread.pitch`) applies the same operator on stretched pitch coordinates.
"""

import numpy as np

from . import _checks
from .errors import TreadexError


def overlap_matrix(out_edges, cell_lo, cell_hi, cell_source, n_source):
    """Sparse area-average weights of source cells in output cells.

    Parameters
    ----------
    out_edges : array_like
        Increasing edges of the output cells (n_out + 1 values), any length unit.
    cell_lo, cell_hi : array_like
        Extent of each (placed) source cell in the same unit, covering the
        output range without gaps.
    cell_source : array_like of int
        Source pixel index of each placed cell (a pixel may be placed several times).
    n_source : int
        Number of source pixels.

    Returns
    -------
    scipy.sparse.csr_matrix
        W of shape (n_out, n_source); ``W[k, j]`` is the fraction of output cell k
        covered by source pixel j, so each row sums to 1.

    Examples
    --------
    >>> W = overlap_matrix([0, 1.5, 3], [0, 1, 2], [1, 2, 3], [0, 1, 2], 3)
    >>> W.toarray().round(4).tolist()
    [[0.6667, 0.3333, 0.0], [0.0, 0.3333, 0.6667]]
    """
    from scipy.sparse import csr_matrix

    edges = np.asarray(out_edges, dtype=float)
    lo, hi = np.asarray(cell_lo, dtype=float), np.asarray(cell_hi, dtype=float)
    source = np.asarray(cell_source, dtype=np.int64)
    first = np.clip(np.searchsorted(edges, lo, side="right") - 1, 0, edges.size - 2)
    last = np.clip(np.searchsorted(edges, hi, side="left") - 1, 0, edges.size - 2)
    spans = last - first + 1
    cell = np.repeat(np.arange(lo.size), spans)
    out = np.repeat(first, spans) + (np.arange(cell.size) - np.repeat(np.cumsum(spans) - spans, spans))
    overlap = np.minimum(hi[cell], edges[out + 1]) - np.maximum(lo[cell], edges[out])
    keep = overlap > 0
    cell, out, overlap = cell[keep], out[keep], overlap[keep]
    weights = overlap / np.diff(edges)[out]
    return csr_matrix((weights, (out, source[cell])), shape=(edges.size - 1, n_source))


def uniform_overlap_matrix(n_source, source_step, n_target, target_step, offset=0.0):
    """Sparse weights W[j, i] = |target cell j ∩ source cell i| / target_step, for uniform grids.

    Source cell i spans [i·source_step, (i+1)·source_step]; target cell j spans
    [offset + j·target_step, offset + (j+1)·target_step] (all in the same unit,
    e.g. m). Parts of a target cell outside the source get no weight.

    Returns
    -------
    scipy.sparse.csr_matrix
        Shape (n_target, n_source).

    Examples
    --------
    >>> uniform_overlap_matrix(4, 1.0, 2, 2.0).toarray().tolist()
    [[0.5, 0.5, 0.0, 0.0], [0.0, 0.0, 0.5, 0.5]]
    """
    cells = np.arange(n_source)
    edges = offset + np.arange(n_target + 1) * target_step
    return overlap_matrix(edges, cells * source_step, (cells + 1) * source_step, cells, n_source)


def area_average(values, row_weights, col_weights, dtype=np.float64):
    """``row_weights @ values @ col_weights.T``: the area average of a grid through two overlap operators.

    Parameters
    ----------
    values : array_like
        Source grid [any unit], shape (rows, cols).
    row_weights, col_weights : scipy.sparse matrix
        Overlap operators of the two axes (:func:`overlap_matrix`), shapes
        (rows_out, rows) and (cols_out, cols).
    dtype : numpy dtype, default float64
        Precision of the large product (rows first, on the contiguous array);
        float32 is six times faster on images, with a relative error of ~1e-7.

    Returns
    -------
    numpy.ndarray
        Destination grid (float64), shape (rows_out, cols_out).

    Examples
    --------
    >>> w = uniform_overlap_matrix(2, 1.0, 1, 2.0)
    >>> area_average([[1.0, 3.0], [5.0, 7.0]], w, w).tolist()
    [[4.0]]
    """
    values = np.asarray(values)
    if values.dtype != dtype:
        values = values.astype(dtype)
    along = row_weights.astype(dtype) @ values
    return np.asarray((col_weights @ np.asarray(along, float).T).T, dtype=float)


def resample(values, source_dx, source_dy, target_dx, target_dy, target_shape, offset=(0.0, 0.0)):
    """Area-weighted average of a uniform grid ``values[row, col]`` on another uniform grid.

    Parameters
    ----------
    values : array_like
        Source grid [any unit]; rows along x.
    source_dx, source_dy : float
        Source cell size [m].
    target_dx, target_dy : float
        Target cell size [m].
    target_shape : tuple of int
        (rows, cols) of the target grid.
    offset : tuple of float, default (0, 0)
        Position of the target grid's first corner relative to the source's [m].

    Returns
    -------
    numpy.ndarray
        Target grid, shape ``target_shape``.

    Examples
    --------
    >>> resample([[1.0, 3.0], [5.0, 7.0]], 1.0, 1.0, 2.0, 2.0, (1, 1)).tolist()
    [[4.0]]
    """
    values = _checks.as_finite_array("values", values)
    if values.ndim != 2:
        raise TreadexError(f"values: must be a 2-D grid, got shape {values.shape}")
    rows, cols = (int(n) for n in target_shape)
    if rows < 1 or cols < 1:
        raise TreadexError(f"target_shape: must be at least (1, 1), got {tuple(target_shape)}")
    wx = uniform_overlap_matrix(values.shape[0], source_dx, rows, target_dx, offset[0])
    wy = uniform_overlap_matrix(values.shape[1], source_dy, cols, target_dy, offset[1])
    return area_average(values, wx, wy)


def centred_offset(source_extent, target_extent):
    """Offset [m] that centres a target extent on a source extent (see :func:`resample`)."""
    return 0.5 * (source_extent - target_extent)


def patch_row_centres(rows, dx):
    """Centre of each patch row ahead of the patch centre, ``x_i = (n/2 − i − 1/2)·dx`` [m].

    Row 0 is the leading edge (largest x).

    Examples
    --------
    >>> patch_row_centres(4, 1.0).tolist()
    [1.5, 0.5, -0.5, -1.5]
    """
    return (rows / 2 - np.arange(rows) - 0.5) * dx


def lateral_centres(cols, dy):
    """Centre of each column from the centre line, ``y_j = (j + 1/2 − m/2)·dy`` [m].

    Examples
    --------
    >>> lateral_centres(3, 2.0).tolist()
    [-2.0, 0.0, 2.0]
    """
    return (np.arange(cols) + 0.5 - cols / 2) * dy


def band_row_centres(rows, dx):
    """Centre of each band (tread or road) row from the band's row 0, ``s_i = (i + 1/2)·dx`` [m]."""
    return (np.arange(rows) + 0.5) * dx


def patch_coordinates(shape, dx, dy):
    """Element centres x (forward from the patch centre) and y (lateral) [m] of an (n, m) patch."""
    n, m = shape
    return patch_row_centres(n, dx), lateral_centres(m, dy)


def material_rows(steps, patch_rows):
    """Material (band and road) row under each patch row, ``k − i + n − 1``, shape (steps, n) [-].

    Parameters
    ----------
    steps : array_like of int
        Time steps k.
    patch_rows : int
        Rows n of the patch.

    Examples
    --------
    >>> material_rows([0, 1], 3).tolist()
    [[2, 1, 0], [3, 2, 1]]
    """
    steps = np.asarray(steps, int)
    return steps[:, None] - np.arange(patch_rows)[None, :] + patch_rows - 1


def patch_cell(x, y, shape, dx, dy):
    """(row, column) of the patch element whose cell holds the point (x forward, y lateral) [m], or None.

    The inverse of :func:`patch_coordinates`.

    Examples
    --------
    >>> patch_cell(1.2, -0.1, (4, 2), 1.0, 1.0)
    (0, 0)
    >>> patch_cell(9.0, 0.0, (4, 2), 1.0, 1.0) is None
    True
    """
    n, m = shape
    row = int(np.floor((n * dx / 2 - x) / dx))
    col = int(np.floor((y + m * dy / 2) / dy))
    if 0 <= row < n and 0 <= col < m:
        return row, col
    return None


class GridCoordinates:
    """The coordinates of a value on the element grid: its shape, cell centres and extents (a mixin).

    The road surface, the tread pattern, the footprint and a half-space solve are all
    arrays on a grid of ``dx`` × ``dy`` cells; this is where their coordinates are
    written once. A class that uses it has ``dx`` and ``dy`` [m] and names the array
    that spans the grid (``grid_array``) and where its rows count from
    (``rows_from``): ``"band"`` (a tread band, a road: row centres ``s_i`` from row 0,
    :func:`band_row_centres`) or ``"patch"`` (the contact patch: row centres ``x_i``
    forward of the patch centre, row 0 the leading edge, :func:`patch_row_centres`).
    Columns are centred on the centre line in both (:func:`lateral_centres`).

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Patch(GridCoordinates):
    ...     grid_array = "values"
    ...     rows_from = "patch"
    ...     values: np.ndarray
    ...     dx: float
    ...     dy: float
    >>> patch = Patch(np.zeros((4, 3)), 1.0, 2.0)
    >>> patch.shape, patch.x.tolist(), patch.y.tolist(), patch.length, patch.width, patch.element_area
    ((4, 3), [1.5, 0.5, -0.5, -1.5], [-2.0, 0.0, 2.0], 4.0, 6.0, 2.0)
    """

    grid_array = None  #: name of the attribute holding an array that spans the grid
    rows_from = "band"  #: "band" (rows from row 0) or "patch" (rows from the patch centre, row 0 leading)

    @property
    def shape(self):
        """(rows, cols) of the element grid."""
        return getattr(self, self.grid_array).shape[:2]

    @property
    def x(self):
        """Row centres along the rows [m]: from row 0 on a band, forward of the centre on a patch (decreasing)."""
        centres = patch_row_centres if self.rows_from == "patch" else band_row_centres
        return centres(self.shape[0], self.dx)

    @property
    def y(self):
        """Column centres across, from the centre line [m]."""
        return lateral_centres(self.shape[1], self.dy)

    @property
    def length(self):
        """Extent along the rows, rows·dx [m]."""
        return self.shape[0] * self.dx

    @property
    def width(self):
        """Extent across, cols·dy [m]."""
        return self.shape[1] * self.dy

    @property
    def element_area(self):
        """Area of one cell, dx·dy [m²]."""
        return self.dx * self.dy
