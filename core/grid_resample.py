"""Conservative (area-weighted) resampling of a regular 2-D grid onto another.

Each destination cell takes the area-weighted mean of the source cells it
overlaps, with the overlaps computed exactly; parts of a destination cell that
lie outside the source count as 0. The integral Σ value·cell area is therefore
kept for destination grids that cover the source. The two 1-D overlap
operators are sparse, so the cost is linear in the number of cells. The tread
pipeline (:mod:`core.tread_grid`, :mod:`core.pitch`) uses the same overlap
operator on stretched pitch coordinates.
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


def area_average(values, source_dx, source_dy, target_dx, target_dy, target_shape, offset=(0.0, 0.0)):
    """Area-weighted average of a grid ``values[row, col]`` on a new grid.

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
    >>> area_average([[1.0, 3.0], [5.0, 7.0]], 1.0, 1.0, 2.0, 2.0, (1, 1)).tolist()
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
    return np.asarray(wx @ values @ wy.T)


def centred_offset(source_extent, target_extent):
    """Offset [m] that centres a target extent on a source extent (see :func:`area_average`)."""
    return 0.5 * (source_extent - target_extent)
