"""Conservative (area-weighted) resampling of a regular 2-D grid onto another.

Each destination cell takes the area-weighted mean of the source cells it
overlaps, with the overlaps computed exactly; parts of a destination cell that
lie outside the source count as 0. The integral Σ value·cell area is therefore
kept for destination grids that cover the source. The two 1-D overlap
operators are sparse, so the cost is linear in the number of cells.
"""

import numpy as np

from . import _checks
from .errors import TreadexError


def overlap_matrix(n_source, source_step, n_target, target_step, offset=0.0):
    """Sparse weights W[j, i] = |target cell j ∩ source cell i| / target_step.

    Source cell i spans [i·source_step, (i+1)·source_step]; target cell j spans
    [offset + j·target_step, offset + (j+1)·target_step] (all in the same unit,
    e.g. m).

    Returns
    -------
    scipy.sparse.csr_array
        Shape (n_target, n_source).

    Examples
    --------
    >>> overlap_matrix(4, 1.0, 2, 2.0).toarray().tolist()
    [[0.5, 0.5, 0.0, 0.0], [0.0, 0.0, 0.5, 0.5]]
    """
    from scipy.sparse import csr_array

    lo = offset + np.arange(n_target) * target_step
    hi = lo + target_step
    first = np.floor(lo / source_step).astype(int)
    span = int(np.ceil(target_step / source_step)) + 1
    rows, cols, weights = [], [], []
    for k in range(span):
        i = first + k
        overlap = np.minimum(hi, (i + 1) * source_step) - np.maximum(lo, i * source_step)
        ok = (overlap > 0) & (i >= 0) & (i < n_source)
        rows.append(np.nonzero(ok)[0])
        cols.append(i[ok])
        weights.append(overlap[ok] / target_step)
    return csr_array(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(n_target, n_source)
    )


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
    wx = overlap_matrix(values.shape[0], source_dx, rows, target_dx, offset[0])
    wy = overlap_matrix(values.shape[1], source_dy, cols, target_dy, offset[1])
    return np.asarray(wx @ values @ wy.T)


def centred_offset(source_extent, target_extent):
    """Offset [m] that centres a target extent on a source extent (see :func:`area_average`)."""
    return 0.5 * (source_extent - target_extent)
