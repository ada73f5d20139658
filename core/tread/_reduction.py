"""Reduced copies of a tread image: block means by a whole factor, for the steps that need no full resolution.

The deskew's edges, the crop's shares, the segmentation's illumination, ridge filter and
quality, and the groove widths all work on a copy of at most a few million pixels; the
factor is the smallest whole k that brings rows × cols / k² within that.
"""

import math

import numpy as np


def whole_factor(shape, max_pixels):
    """Smallest whole factor k by which an image of ``shape`` is reduced to at most ``max_pixels`` (1: not reduced).

    Examples
    --------
    >>> whole_factor((1400, 1400), 2**21), whole_factor((2048, 2048), 2**21), whole_factor((4096, 4096), 2**20)
    (1, 2, 4)
    """
    return max(1, int(math.ceil(math.sqrt(shape[0] * shape[1] / max_pixels) - 1e-9)))


def block_mean(values, k):
    """Means of ``k`` × ``k`` blocks (edge blocks padded with their last row and column), float32.

    Examples
    --------
    >>> block_mean(np.arange(16.0).reshape(4, 4), 2).tolist()
    [[2.5, 4.5], [10.5, 12.5]]
    """
    values = np.asarray(values)
    if k == 1:
        return values.astype(np.float32, copy=False)
    if values.dtype != bool:
        values = values.astype(np.float32, copy=False)
    rows, cols = values.shape
    if rows % k or cols % k:
        values = np.pad(values, ((0, -rows % k), (0, -cols % k)), mode="edge")
    # a mask is counted in whole numbers (no float copy of the image), grey levels in float32
    counted = np.uint16 if values.dtype == bool else np.float32
    total = np.zeros((values.shape[0] // k, values.shape[1] // k), dtype=counted)
    for i in range(k):  # k² strided views: no copy of the image
        for j in range(k):
            total += values[i::k, j::k]
    return total.astype(np.float32) / np.float32(k * k)
