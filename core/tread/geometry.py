"""Tread image geometry: the rotation of the image to the rolling direction, and the crop to the tread band.

* **Deskew** (:func:`estimate_rotation`): the circumferential grooves are long straight
  lines along the rolling direction, so the angle between the image columns and them
  is the angle at which the edges of the image line up best. Canny edges of a reduced
  copy go into a Hough transform (:func:`skimage.transform.hough_line`) over angles
  within :data:`MAX_ROTATION` of the columns; the angle whose accumulator is sharpest
  (largest sum of squared votes: many edge pixels on few lines) wins, refined by a
  parabola through its neighbours. :func:`deskew` turns the image back by it.
* **Auto crop** (:func:`auto_crop_box`): the background around the tread (a table, the
  paper) is the level of the image's outer frame; a frame of which more than
  :data:`FRAME_SHARE` differs from it is no margin, and nothing is cropped. A pixel is
  tread when it lies farther from that level than half the tread's level nearby (the
  half maximum, so a blurred edge is cut in its middle, in uneven light too); the
  rows and columns in which at least :data:`CROP_SHARE` of the pixels are tread make
  the band, and the box runs from the first to the last of them.

Angles are in degrees, counter-clockwise positive: ``rotation_deg`` is the angle by
which the tread appears turned in the image, as :func:`skimage.transform.rotate` would
turn a straight one.

References
----------
.. [1] J. Canny, "A computational approach to edge detection", IEEE Trans. Pattern
   Analysis and Machine Intelligence 8 (1986) 679-698.
.. [2] R. O. Duda, P. E. Hart, "Use of the Hough transformation to detect lines and curves
   in pictures", Communications of the ACM 15 (1972) 11-15.
"""

import numpy as np

from ..errors import TreadexError
from ._reduction import block_mean, whole_factor

#: Largest rotation looked for [deg].
MAX_ROTATION = 10.0
#: Step of the coarse angle search [deg] (then refined between neighbours).
ROTATION_STEP = 0.1
#: Smallest image side on which a rotation is measured; a smaller image is not turned [pixels].
MIN_DESKEW_SIZE = 32
#: Largest copy the edges are found on [pixels].
GEOMETRY_PIXELS = 2**20
#: Share of a row or column that must differ from the background for it to be tread [-].
CROP_SHARE = 0.3
#: Largest share of the outer frame that may differ from its level for it to be a background margin [-].
FRAME_SHARE = 0.05
#: Rows or columns around one within which the tread's level is looked up for its half maximum [pixels].
EDGE_REACH = 5
#: Crop modes.
CROP_MODES = ("none", "auto")


def estimate_rotation(grey, max_rotation=MAX_ROTATION, step=ROTATION_STEP):
    """Counter-clockwise angle of the circumferential grooves from the image columns [deg].

    Parameters
    ----------
    grey : numpy.ndarray
        Grey image in [0, 1] (rows = rolling direction).
    max_rotation : float
        Largest angle looked for [deg].
    step : float
        Step of the coarse search [deg].

    Returns
    -------
    float
        ``rotation_deg`` in [−max_rotation, max_rotation]; 0 for an image without edges or
        smaller than :data:`MIN_DESKEW_SIZE` on a side.

    Examples
    --------
    >>> from skimage.transform import rotate
    >>> bars = np.tile(np.repeat([1.0, 0.0, 1.0], 20), (200, 2))
    >>> abs(estimate_rotation(rotate(bars, 3.0, order=1, mode="edge")) - 3.0) < 0.2
    True
    """
    from skimage.feature import canny
    from skimage.transform import hough_line

    grey = np.asarray(grey, dtype=np.float32)
    if min(grey.shape) < MIN_DESKEW_SIZE:
        return 0.0  # too few pixels along a groove to measure its angle
    small = block_mean(grey, whole_factor(grey.shape, GEOMETRY_PIXELS))
    if float(small.max() - small.min()) < 1e-6:
        return 0.0
    edges = canny(small, sigma=1.5, mode="nearest")
    if not edges.any():
        return 0.0
    count = int(round(2 * max_rotation / step)) + 1
    angles = np.linspace(-max_rotation, max_rotation, count)
    space, _, _ = hough_line(edges, theta=np.deg2rad(angles))
    sharpness = (space.astype(np.float64) ** 2).sum(axis=0)
    best = int(np.argmax(sharpness))
    offset = 0.0
    if 0 < best < count - 1:  # a parabola through the peak and its neighbours
        left, centre, right = sharpness[best - 1 : best + 2]
        curvature = left - 2 * centre + right
        offset = 0.5 * (left - right) / curvature if curvature < 0 else 0.0
    # hough's theta is the angle of a line's normal from the columns' axis, clockwise on screen
    return float(-(angles[best] + offset * step))


def turned_shape(shape, rotation_deg):
    """(rows, cols) of an image of ``shape`` turned by ``rotation_deg`` and grown to hold it all [pixels].

    The bounding box of the turned corners, as :func:`skimage.transform.rotate` with
    ``resize=True`` sizes its output (to within a pixel): what :func:`deskew` will allocate.

    Examples
    --------
    >>> turned_shape((100, 200), 0.0), turned_shape((100, 200), 90.0)
    ((100, 200), (200, 100))
    """
    angle = np.deg2rad(rotation_deg)
    cos, sin = abs(np.cos(angle)), abs(np.sin(angle))
    rows, cols = shape
    return int(np.ceil(rows * cos + cols * sin - 1e-9)), int(np.ceil(rows * sin + cols * cos - 1e-9))


def deskew(grey, opaque, rotation_deg):
    """The image turned back by ``rotation_deg`` (grown to hold it all), and its opacity.

    The corners that turn in are filled with the median of the image's outer frame
    (the background) and are opaque.

    Returns
    -------
    grey : numpy.ndarray
        float32 in [0, 1].
    opaque : numpy.ndarray of bool
    """
    from skimage.transform import rotate

    if not rotation_deg:
        return grey, opaque
    frame = np.concatenate([grey[0], grey[-1], grey[:, 0], grey[:, -1]])
    turned = rotate(grey, -rotation_deg, resize=True, order=1, mode="constant", cval=float(np.median(frame)),
                    preserve_range=True).astype(np.float32)
    if opaque.all():
        return turned, np.ones(turned.shape, dtype=bool)
    seen = rotate(opaque.astype(np.float32), -rotation_deg, resize=True, order=0, mode="constant", cval=1.0,
                  preserve_range=True) >= 0.5
    return turned, seen


def _span(active):
    where = np.flatnonzero(active)
    return (int(where[0]), int(where[-1]) + 1) if where.size else None


def auto_crop_box(grey):
    """The box (row0, row1, col0, col1) of the tread band inside a background margin, in pixels.

    Returns the whole image when its outer frame is not a uniform background (the
    tread reaches the edges).

    Examples
    --------
    >>> image = np.full((60, 80), 0.1); image[10:50, 20:70] = 0.9; image[10:50, 40:44] = 0.3
    >>> auto_crop_box(image)
    (10, 50, 20, 70)
    """
    from scipy import ndimage

    grey = np.asarray(grey, dtype=np.float32)
    rows, cols = grey.shape
    k = whole_factor(grey.shape, GEOMETRY_PIXELS)
    small = block_mean(grey, k)  # the shares average the noise out along each row and column
    frame = np.concatenate([small[0], small[-1], small[:, 0], small[:, -1]])
    level = float(np.median(frame))
    spread = 1.4826 * float(np.median(np.abs(frame - level)))
    contrast = float(np.percentile(small, 98) - np.percentile(small, 2))
    whole = (0, rows, 0, cols)
    tolerance = max(3 * spread, 0.15 * contrast)
    if contrast < 1e-6 or np.mean(np.abs(frame - level) > tolerance) > FRAME_SHARE:
        return whole  # the frame is not one background level: the tread reaches the edges
    apart = np.abs(small - level)

    def band(axis):
        # a pixel is tread beyond half the tread's level nearby (its 90th percentile across the
        # image, the largest within EDGE_REACH rows or columns): a blurred edge is cut in its middle
        typical = ndimage.maximum_filter1d(np.percentile(apart, 90, axis=axis), 2 * EDGE_REACH + 1, mode="nearest")
        limit = np.maximum(tolerance, 0.5 * typical)
        share = (apart > (limit[None, :] if axis == 0 else limit[:, None])).mean(axis=axis)
        return _span(share >= CROP_SHARE)

    along, across = band(1), band(0)
    if along is None or across is None:
        return whole
    return (min(along[0] * k, rows), min(along[1] * k, rows), min(across[0] * k, cols), min(across[1] * k, cols))


def check_crop(crop):
    """A crop mode in :data:`CROP_MODES`, or TreadexError naming it."""
    if crop not in CROP_MODES:
        raise TreadexError(f"crop: {crop!r} is not one of {', '.join(CROP_MODES)}")
    return crop

