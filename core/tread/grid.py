"""Resampling of pixel-level tread values to the element grid (area averaging).

The element value of T is the exact area average of the pixel-level T over the
element (anti-aliased box averaging, not nearest pixel): each pixel contributes
the fraction of its area that lies in the element. The averaging is separable,
``T_el = W_rows @ T_px @ W_cols.T`` with sparse overlap matrices, so the mean of
T over the elements equals the pixel-level mean whenever the elements tile the
image.

Elements tile the image exactly: the element count per axis is the image
extent over the requested size, rounded (at least 1), and the element size is
adjusted to extent / count (reported back). IT of an element is 1 where its
contacting fraction is ≥ :data:`IT_THRESHOLD`.

Along the rolling direction the source may be stretched piecewise (pitch
sequences, :mod:`core.tread.pitch`): each output pitch maps linearly onto one source
pitch, and the same averaging holds in the stretched coordinate.
"""

import numpy as np

from .. import _checks
from ..budget import TREAD_BYTES_PER_ELEMENT, TREAD_BYTES_PER_ROW_PIXEL, check_grid
from ..errors import TreadexError
from ..grid import area_average, overlap_matrix

#: Contacting fraction at or above which an element's IT is 1 [-].
IT_THRESHOLD = 0.5
#: Default element size [m] (the paper's).
DEFAULT_ELEMENT_SIZE = 1e-3
#: Smallest plausible element [m]: six times finer than the finest sipe (0.3 mm) and about a 600 dpi
#: scan's pixel; a finer element resolves nothing the image holds and only costs memory.
MIN_ELEMENT_SIZE = 0.05e-3
#: Largest plausible element [m]: a car tread's blocks are 20-40 mm long; a coarser element averages
#: the pattern, and with it the excitation, away.
MAX_ELEMENT_SIZE = 20e-3


def element_count(extent, size, name="element size"):
    """Elements of size ≈ ``size`` that tile ``extent`` (both in m).

    Examples
    --------
    >>> element_count(0.0105, 0.001)
    10
    """
    extent = _checks.positive_scalar("extent", extent, "m")
    size = _checks.positive_scalar(name, size, "m")
    if size > extent * (1 + 1e-9):
        raise TreadexError(
            f"{name}: {size * 1e3:g} mm is larger than the image ({extent * 1e3:g} mm)"
        )
    count = extent / size
    _checks.grid_size(name, count, bytes_each=8.0)
    return max(1, int(round(count)))


def element_grid(extent, element_size, pixel_cols, n_rows=None):
    """The (rows, cols) of elements tiling a band of ``extent``, refused before allocation when too large.

    The counts are estimated in floating point first, so that an element of a micrometre is
    refused at once, by :func:`core.budget.check_grid`, at
    :data:`~core.budget.TREAD_BYTES_PER_ELEMENT` per element and
    :data:`~core.budget.TREAD_BYTES_PER_ROW_PIXEL` per element row and image column.

    Parameters
    ----------
    extent : tuple of float
        (along, across) length of the band: the circumference and the image width [m].
    element_size : float or tuple of float
        Requested element size [m], one value or (along, across).
    pixel_cols : int
        Columns of the image averaged onto the grid [-].
    n_rows : int, optional
        The element rows when already set (a pitch layout's); ``element_size`` then sets the columns.

    Returns
    -------
    tuple of int
        (rows, cols) of the element grid.

    Raises
    ------
    TreadexError
        An element larger than the band, or a grid above the memory budget.

    Examples
    --------
    >>> element_grid((0.3, 0.16), 1e-3, pixel_cols=640)
    (300, 160)
    >>> element_grid((2.0, 0.16), 1e-6, pixel_cols=640)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: element_size: 1e-06 m would need a 2,000,000 × 160,000 element grid over the ...
    """
    along, across = (element_size, element_size) if np.ndim(element_size) == 0 else element_size
    along = _checks.positive_scalar("element size (along)", along, "m")
    across = _checks.positive_scalar("element size (across)", across, "m")
    length, width = (_checks.positive_scalar("extent", v, "m") for v in extent)
    rows = float(n_rows) if n_rows is not None else max(1.0, round(length / along))
    cols = max(1.0, round(width / across))
    need = rows * (cols * TREAD_BYTES_PER_ELEMENT + float(pixel_cols) * TREAD_BYTES_PER_ROW_PIXEL)
    size = f"{along:g} m" if along == across else f"({along:g}, {across:g}) m"
    check_grid(f"element_size: {size}", (rows, cols), f"element grid over the {length * 1e3:.6g} × "
               f"{width * 1e3:.6g} mm band", need, "use a larger element")
    cols = element_count(width, across, "element size (across)")
    rows = int(n_rows) if n_rows is not None else element_count(length, along, "element size (along)")
    return rows, cols


def check_saved_grid(path):
    """Refuse a saved pattern (``.npz``) whose T and IT would exceed the memory budget, from their headers only.

    The arrays' shapes and types are read from the ``.npy`` headers inside the archive, so
    that a small file that decompresses to gigabytes is refused before it is decompressed.
    A file that is not such an archive is left to the reader to refuse.

    Parameters
    ----------
    path : str or path-like
        A file written by :meth:`core.tread.pattern.TreadPattern.to_npz`.
    """
    import zipfile

    shapes, itemsizes = {}, 0
    try:
        with zipfile.ZipFile(path) as archive:
            for name in ("T", "IT"):
                with archive.open(f"{name}.npy") as member:
                    fmt = np.lib.format
                    version = fmt.read_magic(member)
                    read = fmt.read_array_header_1_0 if version == (1, 0) else fmt.read_array_header_2_0
                    shape, _, dtype = read(member)
                shapes[name], itemsizes = shape, itemsizes + dtype.itemsize
    except (OSError, KeyError, ValueError, zipfile.BadZipFile):
        return
    rows, cols = (float(n) for n in (shapes["T"] + (1, 1))[:2])
    count = float(np.prod([float(n) for n in shapes["T"]]))
    check_grid(f"tread pattern: {path}", (rows, cols), "element grid", count * (TREAD_BYTES_PER_ELEMENT + itemsizes),
               "save the pattern at a larger element")


def axis_weights(n_pixels, n_elements):
    """Area-average weights of ``n_pixels`` equal pixels in ``n_elements`` equal elements.

    Returns a csr matrix of shape (n_elements, n_pixels) whose rows sum to 1.
    """
    pixels = np.arange(n_pixels, dtype=float)
    edges = np.linspace(0.0, float(n_pixels), n_elements + 1)
    return overlap_matrix(edges, pixels, pixels + 1, np.arange(n_pixels), n_pixels)


#: Float32 round-off allowance of :func:`pixel_average` [-].
ROUND_OFF = 1e-6


def pixel_average(values, row_weights, col_weights):
    """Element averages of a pixel array in [0, 1] (:func:`core.grid.area_average` in float32).

    The float32 product is six times faster than float64 on images; its relative
    error is ~1e-7, and results within :data:`ROUND_OFF` of 0 or 1 are set to
    exactly 0 or 1 (so a slick gives T = 1, not 0.99999994).
    """
    out = area_average(values, row_weights, col_weights, dtype=np.float32)
    snap = np.float32(ROUND_OFF)  # in the array's own precision: a mean of pixels at 1e-6 stays 1e-6, not 0
    out[np.abs(out) < snap] = 0.0
    out[np.abs(out - 1.0) < snap] = 1.0
    return out


def contact_to_it(contact_fraction, threshold=IT_THRESHOLD):
    """IT (int8, 0 or 1) from each element's contacting fraction ≥ ``threshold``.

    Examples
    --------
    >>> contact_to_it(np.array([0.2, 0.5, 0.9])).tolist()
    [0, 1, 1]
    """
    threshold = float(threshold)
    if not 0 < threshold <= 1:
        raise TreadexError(f"it_threshold: must lie in (0, 1], got {threshold!r}")
    return (np.asarray(contact_fraction) >= threshold - ROUND_OFF).astype(np.int8)


def resample_to_elements(t_pixels, contact, pixel_size, element_size=DEFAULT_ELEMENT_SIZE,
                         it_threshold=IT_THRESHOLD, row_weights=None):
    """Element-grid T and IT from pixel-level T and contact.

    Parameters
    ----------
    t_pixels : numpy.ndarray or None
        Pixel-level T [-], shape (rows, cols); None when T is the contact itself.
    contact : numpy.ndarray of bool
        Contacting pixels, same shape.
    pixel_size : tuple of float
        (dx, dy) pixel size [m].
    element_size : float or tuple of float
        Requested element size [m], one value or (along, across).
    it_threshold : float
        Contacting fraction at or above which IT = 1 [-].
    row_weights : scipy.sparse matrix, optional
        Precomputed row weights (pitch stretching); its row count sets the
        number of element rows, and ``element_size`` then only sets the columns.

    Returns
    -------
    T : numpy.ndarray
        Element T [-], float64.
    IT : numpy.ndarray
        Element IT, int8.
    element_size : tuple of float
        (dx, dy) actual element size [m] (tiles the image).

    Examples
    --------
    >>> contact = np.zeros((4, 4), dtype=bool); contact[:, :2] = True
    >>> T, IT, size = resample_to_elements(contact.astype(float), contact, (5e-4, 5e-4))
    >>> T.tolist(), IT.tolist()
    ([[1.0, 0.0], [1.0, 0.0]], [[1, 0], [1, 0]])
    """
    rows, cols = contact.shape
    dx, dy = pixel_size
    along = element_size if np.ndim(element_size) == 0 else element_size[0]
    band = rows * dx if row_weights is None else row_weights.shape[0] * float(along)  # a pitch layout's circumference
    n_rows, n_cols = element_grid((band, cols * dy), element_size, cols,
                                  None if row_weights is None else row_weights.shape[0])
    col_weights = axis_weights(cols, n_cols)
    if row_weights is None:
        row_weights = axis_weights(rows, n_rows)
        size_along = rows * dx / n_rows
    else:
        size_along = float(along)
    fraction = pixel_average(contact, row_weights, col_weights)
    if t_pixels is None:  # no ribs: T is the contacting fraction itself
        T = fraction.copy()
    else:
        T = pixel_average(t_pixels, row_weights, col_weights)
    np.clip(T, 0.0, 1.0, out=T)
    return T, contact_to_it(fraction, it_threshold), (size_along, cols * dy / n_cols)
