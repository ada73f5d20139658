"""Contact segmentation of tread images: global Otsu, flattened adaptive, ridge-supported, the choice among them,
the cleanup of specks and holes, and the contact of depth maps.

Bright is contact (after ``invert`` for ink prints); transparent pixels are groove. Four methods:

* ``otsu``: one global threshold (:func:`otsu_threshold`), right for
  clean CAD exports and even scans.
* ``local``: the illumination is flattened first, then an adaptive (Sauvola)
  threshold follows the remaining local contrast (blotchy ink, soft shadows).
* ``ridge``: for photographs, where grooves are dark lines: a ridge filter
  (:func:`skimage.filters.sato`) on the flattened image finds the groove lines, and
  the dark regions of the flattened image that lie on them are the grooves; dark
  spots off every line (dirt, shadows, stray ink) stay contact.
* ``auto``: all three, keeping the one of highest :func:`segmentation_quality`
  (the simpler one when two are within :data:`QUALITY_TIE`).

**Cleanup.** Contact specks and groove holes of at most :data:`CLEANUP_AREA` are
removed (:func:`remove_small_components`; 4-connected land, 8-connected groove).

**Depth maps** (tread scanners, often 16-bit, :func:`depth_ratios`): the grey level
is the local rubber height as a fraction of the full tread depth; 1 is the contacting
surface, 0 the groove floor, values between are non-contacting ribs of that height
ratio. Ratios are quantised to :data:`DEPTH_STEP` (scanner noise), so contact is
grey ≥ 1 − DEPTH_STEP/2 unless another contact level is given.

**Flattening.** The illumination is the smooth surface under the contact: a
polynomial of degree :data:`ILLUMINATION_DEGREE` in the image coordinates, fitted
by least squares to the bright class and refitted to the pixels above it
(:func:`illumination`). A polynomial, unlike a large Gaussian or a morphological
closing, does not sink into voids wider than its window (off-road lugs). The
flattened grey is grey / illumination.

**Quality** (:func:`segmentation_quality`) is the squared correlation between the
contact share of each pixel of a reduced copy and the flattened grey smoothed by a
Gaussian of :data:`QUALITY_SIGMA` pixels: the share of the image's large-scale
contrast that the segmentation explains. 1 for a clean two-tone image; near 0 for
pure noise (a threshold of noise does not follow its smoothed values) and for a
uniform image. Below :data:`QUALITY_FLOOR` nothing tread-like was found, and the
image is refused.

The filters work on a copy reduced to at most :data:`ANALYSIS_PIXELS` pixels (block
means); the thresholds they give are smooth and are brought back to the full
image by bilinear interpolation, so the contact keeps the image's own resolution.

References
----------
.. [1] N. Otsu, "A threshold selection method from gray-level histograms", IEEE Trans.
   Systems, Man and Cybernetics 9 (1979) 62-66.
.. [2] J. Sauvola, M. Pietikäinen, "Adaptive document image binarization", Pattern
   Recognition 33 (2000) 225-236.
.. [3] Y. Sato et al., "Three-dimensional multi-scale line filter for segmentation and
   visualization of curvilinear structures in medical images", Medical Image Analysis 2
   (1998) 143-168.
"""

from dataclasses import dataclass, field

import numpy as np

from .. import _checks
from ..errors import TreadexError, describe
from ._reduction import block_mean, whole_factor

#: Contact specks and groove holes with an area at or below this are cleaned away [m²].
CLEANUP_AREA = 0.25e-6
#: Height-ratio step to which depth maps are quantised [-].
DEPTH_STEP = 0.05
#: Histogram bins for Otsu's threshold.
OTSU_BINS = 1024
#: Pixels sampled (evenly strided) for Otsu's histogram on large images.
OTSU_SAMPLE = 2**20
#: Segmentation methods (``auto`` chooses among the other three).
METHODS = ("auto", "otsu", "local", "ridge")
#: Quality below which an image holds no groove structure and is refused [-].
QUALITY_FLOOR = 0.25
#: ``auto`` keeps the simpler method (otsu, then local, then ridge) within this quality of the best [-].
QUALITY_TIE = 0.01
#: Gaussian smoothing of the flattened grey in the quality score [pixels of the reduced copy].
QUALITY_SIGMA = 3.0
#: Largest copy the background, ridge filter and quality work on [pixels].
ANALYSIS_PIXELS = 2**20
#: Degree of the illumination polynomial in the image coordinates.
ILLUMINATION_DEGREE = 3
#: Sauvola's window, as a share of the image's smaller side (it must hold both tread and groove) [-].
SAUVOLA_WINDOW = 0.25
#: Sauvola's k [-].
SAUVOLA_K = 0.2
#: Widest groove line the ridge filter looks for [m].
RIDGE_WIDTH = 12e-3
#: Largest copy the ridge filter works on [pixels]: the groove lines need no finer detail.
RIDGE_PIXELS = 2**17


@dataclass(frozen=True)
class Segmentation:
    """The contact found in an image, and how.

    Attributes
    ----------
    contact : numpy.ndarray of bool
        True on contact, the image's shape.
    groove_labels : tuple or None
        (labels, count): the 8-connected regions of the grooves, as the cleanup found them
        (None without a cleanup); :func:`core.tread.regions.label_grooves` takes them.
    method : str
        The method used (``auto`` resolved to the one it chose).
    threshold : float
        Grey threshold [-]: of the grey (``otsu``), or of the flattened grey (``local``:
        the median of its Sauvola thresholds; ``ridge``: the level that makes a dark region).
    quality : float
        :func:`segmentation_quality` of ``contact`` [-].
    scores : dict
        Quality of every method tried (``auto``: all three) [-].
    level_codes : numpy.ndarray or None
        A depth map's quantised height ratio per pixel, in steps of :data:`DEPTH_STEP`
        (uint8; None in image mode): a groove region holds one level.
    """

    contact: np.ndarray
    method: str
    threshold: float
    quality: float
    scores: dict = field(default_factory=dict)
    groove_labels: tuple = field(default=None, repr=False, compare=False)
    level_codes: np.ndarray = field(default=None, repr=False, compare=False)


def otsu_threshold(grey):
    """Otsu's threshold of a grey image in [0, 1]; 0.5 when it holds a single level.

    Computed on a :data:`OTSU_BINS`-bin histogram (of an evenly strided sample
    of about :data:`OTSU_SAMPLE` pixels for large images); the threshold is moved to the
    middle of the empty histogram gap it falls in (where Otsu's criterion is
    flat), so near-binary images split halfway between their two levels.

    Examples
    --------
    >>> otsu_threshold(np.array([[0.0, 0.0, 1.0, 1.0]]))
    0.5
    """
    from skimage.filters import threshold_otsu

    grey = np.asarray(grey, dtype=np.float32)
    if grey.size == 0:  # e.g. a fully transparent image: nothing to split
        return 0.5
    low, high = float(grey.min()), float(grey.max())
    if high - low < 1e-6:  # uniform (e.g. a slick): nothing to split
        return 0.5
    if np.count_nonzero((grey > low) & (grey < high)) == 0:
        return 0.5 * (low + high)  # two levels only: split halfway
    # Otsu on a 1024-bin histogram (finer than 8-bit) of at most ~2^20 evenly strided pixels
    stride = max(1, int(np.sqrt(grey.size / OTSU_SAMPLE)))
    sample = grey[::stride, ::stride] if grey.ndim == 2 else grey[::stride * stride]
    counts = np.bincount(np.rint(sample.ravel() * (OTSU_BINS - 1)).astype(np.int32), minlength=OTSU_BINS)
    centres = np.arange(OTSU_BINS) / (OTSU_BINS - 1)
    levels = centres[counts > 0]
    threshold = float(threshold_otsu(hist=(counts[counts > 0], levels)))
    # Otsu's criterion is flat across an empty gap of the histogram: take its middle
    above = np.searchsorted(levels, threshold, side="right")
    if 0 < above < levels.size:
        threshold = 0.5 * (levels[above - 1] + levels[above])
    return float(threshold)


def cleanup_pixels(area, pixel_area):
    """Speck/hole size in pixels for an area [m²] and a pixel area [m²] (0 disables cleanup)."""
    if not (np.isfinite(area) and area >= 0):
        raise TreadexError(f"cleanup_area: must be a finite number >= 0, got {area!r} m²")
    return int(np.floor(area / pixel_area))


def contact_mask(image, threshold=None, invert=False, cleanup_px=0):
    """Contacting pixels of a tread image (image mode).

    Parameters
    ----------
    image : DecodedImage
        Decoded image.
    threshold : float, optional
        Grey level in [0, 1] above which a pixel is contact; Otsu's when None.
        With ``invert`` it applies to the inverted grey level.
    invert : bool
        Dark is contact (ink footprints).
    cleanup_px : int
        Contact specks and groove holes of at most this many pixels are removed
        (8-connected groove, 4-connected land) [pixels].

    Returns
    -------
    mask : numpy.ndarray of bool
        True on contact.
    threshold : float
        Threshold used [-].
    """
    grey = 1.0 - image.grey if invert else image.grey
    if threshold is None:
        threshold = otsu_threshold(grey[image.opaque] if not image.opaque.all() else grey)
    else:
        threshold = check_threshold(threshold)
    mask = grey > threshold
    if not image.opaque.all():
        mask &= image.opaque
    if cleanup_px > 0:
        mask = remove_small_components(mask, cleanup_px, connectivity=1)  # contact specks
        mask = ~remove_small_components(~mask, cleanup_px, connectivity=2)  # groove holes
    return mask, float(threshold)


def remove_small_components(mask, max_size, connectivity=1):
    """``mask`` without its connected components of at most ``max_size`` pixels.

    Same result as :func:`skimage.morphology.remove_small_objects` (``max_size``
    semantics); component sizes come from one ``np.bincount`` of the labels, and the
    per-pixel lookup is skipped when nothing is small (the common case).

    Examples
    --------
    >>> mask = np.array([[1, 0, 0, 1, 1], [0, 0, 0, 1, 1]], dtype=bool)
    >>> remove_small_components(mask, 1).astype(int).tolist()
    [[0, 0, 0, 1, 1], [0, 0, 0, 1, 1]]
    """
    from scipy import ndimage

    structure = ndimage.generate_binary_structure(2, connectivity)
    labels, count = ndimage.label(mask, structure=structure)
    if count == 0:
        return mask
    sizes = np.bincount(labels.ravel(), minlength=count + 1)  # pixels of labels 0..count
    small = sizes <= max_size
    small[0] = False
    if not small.any():
        return mask
    return mask & ~small[labels]


def check_threshold(value, name="threshold"):
    """``value`` as a grey level or height ratio in [0, 1], or TreadexError naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise TreadexError(f"{name}: expected a number in [0, 1], got {describe(value)}") from None
    if not 0 <= number <= 1:  # also rejects NaN
        raise TreadexError(f"{name}: must lie in [0, 1], got {number!r}")
    return number


def depth_ratios(image, step=DEPTH_STEP, contact_level=1.0):
    """Rib-height ratios and contact of a depth-map image.

    Parameters
    ----------
    image : DecodedImage
        Decoded depth map; grey = rubber height / full tread depth.
    step : float
        Ratios are rounded to multiples of this [-] (scanner noise).
    contact_level : float
        Quantised ratio at or above which a pixel is the contacting surface [-]
        (default 1: grey ≥ 1 − step/2).

    Returns
    -------
    ratios : numpy.ndarray
        Quantised height ratio in [0, 1] (float32); transparent pixels are 0.
    contact : numpy.ndarray of bool
        True on the contacting surface.

    Examples
    --------
    >>> from core.tread.image import image_to_grey
    >>> image = image_to_grey(np.array([[0, 16384, 49151, 65535]], dtype=np.uint16))
    >>> ratios, contact = depth_ratios(image)
    >>> ratios.tolist(), contact.tolist()
    ([[0.0, 0.25, 0.75, 1.0]], [[False, False, False, True]])
    """
    step = _checks.positive_scalar("depth_step", step)
    contact_level = check_threshold(contact_level, "contact_level")
    ratios = np.where(image.opaque, image.grey, 0).astype(np.float32)
    ratios = (np.round(ratios / step) * step).clip(0, 1).astype(np.float32)
    contact = (ratios >= contact_level - 1e-6) & image.opaque
    ratios[contact] = 1.0
    return ratios, contact


def segment_depth_map(image, contact_level=None):
    """The contact of a depth map (:func:`depth_ratios`) as a :class:`Segmentation`, with its level codes.

    Parameters
    ----------
    image : DecodedImage
        Decoded depth map; grey = rubber height / full tread depth.
    contact_level : float, optional
        Height ratio at or above which a pixel is contact (default 1) [-].

    Returns
    -------
    Segmentation
        Method ``depth-map``, the contact level as its threshold, quality NaN.

    Examples
    --------
    >>> from core.tread.image import image_to_grey
    >>> found = segment_depth_map(image_to_grey(np.array([[0, 16384, 65535]], dtype=np.uint16)))
    >>> found.contact.tolist(), found.level_codes.tolist()
    ([[False, False, True]], [[0, 5, 20]])
    """
    level = 1.0 if contact_level is None else contact_level
    ratios, contact = depth_ratios(image, DEPTH_STEP, level)
    return Segmentation(contact=contact, method="depth-map", threshold=float(level), quality=float("nan"),
                        level_codes=np.rint(ratios / DEPTH_STEP).astype(np.uint8))


def reduction(shape, max_pixels=ANALYSIS_PIXELS):
    """Whole factor by which an image is reduced to at most ``max_pixels`` pixels (1: not reduced).

    Examples
    --------
    >>> reduction((1024, 1024)), reduction((4096, 4096))
    (1, 4)
    """
    return whole_factor(shape, max_pixels)


def _interpolation(size, k):
    """Sparse (size × ceil(size/k)) matrix: bilinear interpolation of block centres at pixel centres."""
    from scipy.sparse import csr_matrix

    blocks = -(-size // k)
    position = np.clip((np.arange(size) + 0.5) / k - 0.5, 0, blocks - 1)
    low = np.floor(position).astype(np.int64)
    high = np.minimum(low + 1, blocks - 1)
    weight = (position - low).astype(np.float32)
    rows = np.repeat(np.arange(size), 2)
    cols = np.stack([low, high], axis=1).ravel()
    data = np.stack([1 - weight, weight], axis=1).ravel()
    return csr_matrix((data, (rows, cols)), shape=(size, blocks))


def upsample(small, shape, k):
    """A field of block values brought back to the full image (``shape``) by bilinear interpolation, float32."""
    if k == 1:
        return np.asarray(small, dtype=np.float32)
    across = _interpolation(shape[1], k)
    along = _interpolation(shape[0], k)
    return np.asarray(along @ np.asarray((across @ np.asarray(small, dtype=np.float32).T).T), dtype=np.float32)


def _powers(size, degree):
    """(size × degree + 1) powers 0..degree of the normalised coordinate 0..1 of ``size`` pixels."""
    t = np.arange(size) / max(size - 1, 1)
    return t[:, None] ** np.arange(degree + 1)[None, :]


def illumination(grey, degree=ILLUMINATION_DEGREE, iterations=4):
    """The illumination under the contact of a (reduced) grey image: a smooth polynomial surface.

    Fitted by least squares to all pixels, then refitted ``iterations`` times to the
    pixels above the last fit (the bright class: the contact), so the dark grooves do
    not pull it down.

    Parameters
    ----------
    grey : numpy.ndarray
        Grey levels in [0, 1], bright = contact.
    degree : int
        Total degree of the polynomial in the row and column coordinates.
    iterations : int
        Refits on the bright class.

    Returns
    -------
    numpy.ndarray
        The illumination, ``grey``'s shape, float32, at least 1e-3.

    Examples
    --------
    >>> ramp = np.linspace(0.4, 1.0, 50)[None, :].repeat(20, axis=0)
    >>> float(np.abs(illumination(ramp) - ramp).max()) < 1e-3
    True
    """
    grey = np.asarray(grey, dtype=np.float64)
    rows, cols = grey.shape
    stride = max(1, int(np.sqrt(grey.size / 2**14)))  # the fit needs a few thousand points
    points = len(range(0, rows, stride)) * len(range(0, cols, stride))
    while degree > 0 and 4 * (degree + 1) * (degree + 2) // 2 > points:  # a tiny image: a lower degree
        degree -= 1
    along, across = _powers(rows, degree)[::stride], _powers(cols, degree)[::stride]
    terms = [(i, j) for i in range(degree + 1) for j in range(degree + 1 - i)]
    design = np.stack([np.outer(along[:, i], across[:, j]).ravel() for i, j in terms], axis=1)
    values = grey[::stride, ::stride].ravel()
    keep = np.ones(values.size, dtype=bool)
    for iteration in range(iterations + 1):
        if iteration and keep.sum() < design.shape[1]:
            break
        chosen = design[keep]  # the normal equations: a 10 x 10 least-squares solve (rank-safe on tiny images)
        coefficients = np.linalg.lstsq(chosen.T @ chosen, chosen.T @ values[keep], rcond=None)[0]
        keep = values >= design @ coefficients
    matrix = np.zeros((degree + 1, degree + 1))
    for (i, j), value in zip(terms, coefficients):
        matrix[i, j] = value
    surface = _powers(rows, degree) @ matrix @ _powers(cols, degree).T  # separable: no per-pixel design matrix
    return np.maximum(surface, 1e-3).astype(np.float32)


def segmentation_quality(contact_share, flat, sigma=QUALITY_SIGMA):
    """How well a segmentation explains an image's contrast: the squared correlation of contact and smoothed grey.

    Parameters
    ----------
    contact_share : numpy.ndarray
        Contact share of each pixel of the reduced copy, in [0, 1].
    flat : numpy.ndarray
        The flattened grey of the same copy.
    sigma : float
        Gaussian smoothing of ``flat`` [pixels].

    Returns
    -------
    float
        In [0, 1]; 0 when either is uniform.

    Examples
    --------
    >>> bars = np.tile(np.repeat([1.0, 0.0], 8), (32, 4))
    >>> round(segmentation_quality(bars, bars), 2)  # the smoothing blurs the 8-pixel bars' edges
    0.78
    >>> noise = np.random.default_rng(0).random((64, 64))
    >>> segmentation_quality(noise > 0.5, noise) < 0.1
    True
    """
    from scipy import ndimage

    smooth = ndimage.gaussian_filter(np.asarray(flat, dtype=np.float64), sigma, mode="nearest")
    share = np.asarray(contact_share, dtype=np.float64)
    a, b = smooth - smooth.mean(), share - share.mean()
    norm = np.sqrt((a * a).sum() * (b * b).sum())
    if not norm > 1e-12 * a.size:
        return 0.0
    return float(min(1.0, ((a * b).sum() / norm) ** 2))


def _cleaned(mask, cleanup_px, dotted=None):
    """Specks and holes removed by area; with ``dotted`` (the pixel size of an ink print), dotted sipes closed first.

    Returns the contact and the 8-connected labels of its grooves with their count (from
    the hole cleanup, so that the groove regions need not label them again), or None
    without a cleanup.
    """
    from scipy import ndimage

    if dotted is not None:
        from .print_cleanup import close_dotted_lines

        mask = close_dotted_lines(mask, dotted)
    if cleanup_px <= 0:
        return mask, None
    mask = remove_small_components(mask, cleanup_px, connectivity=1)  # contact specks
    labels, count = ndimage.label(~mask, structure=np.ones((3, 3), dtype=bool))  # groove holes
    small = np.bincount(labels.ravel(), minlength=count + 1) <= cleanup_px
    small[0] = False
    if small.any():
        mask = mask | small[labels]
        renumber = np.cumsum(~small) - 1  # the holes' ids go, the others close up; 0 stays 0
        renumber[small] = 0
        labels, count = renumber.astype(np.int32)[labels], int(count - small.sum())
    return mask, (labels.astype(np.int32, copy=False), int(count))


def _sauvola(flat_small, threshold):
    """Sauvola's threshold surface of the flattened copy (or the given level everywhere)."""
    from skimage.filters import threshold_sauvola

    if threshold is not None:
        return np.full(flat_small.shape, threshold, dtype=np.float32)
    window = max(3, int(SAUVOLA_WINDOW * min(flat_small.shape)) // 2 * 2 + 1)
    return threshold_sauvola(flat_small, window_size=window, k=SAUVOLA_K).astype(np.float32)


def _ridge_support(flat_small, pixel, k):
    """Pixels of the reduced copy on a dark groove line (Sato's filter above its Otsu threshold).

    The filter runs on a further reduced copy of at most :data:`RIDGE_PIXELS` pixels, at
    scales up to a quarter of :data:`RIDGE_WIDTH`.
    """
    from skimage.filters import sato

    k_ridge = reduction(flat_small.shape, RIDGE_PIXELS)
    coarse = block_mean(flat_small, k_ridge)
    # a groove line wider than the copy is none it can hold (and would only make the filter's kernels slow)
    widest = min(RIDGE_WIDTH / (pixel * k * k_ridge), float(min(coarse.shape)))
    sigmas = np.unique(np.round(np.geomspace(1.0, max(1.0, widest / 4), 3), 2))
    response = sato(coarse, sigmas=sigmas, black_ridges=True, mode="reflect")
    if not response.max() > 0:
        return np.zeros(flat_small.shape, dtype=bool)
    support = response > otsu_threshold(response / response.max()) * response.max()
    if k_ridge == 1:
        return support
    rows, cols = flat_small.shape
    return np.repeat(np.repeat(support, k_ridge, axis=0), k_ridge, axis=1)[:rows, :cols]


def _ridge_grooves(dark, support, k):
    """The 8-connected dark regions of ``dark`` that touch the ridge support (given on the reduced copy)."""
    from scipy import ndimage

    labels, count = ndimage.label(dark, structure=np.ones((3, 3), dtype=bool))
    if count == 0:
        return dark
    rows, cols = dark.shape
    on_line = np.repeat(np.repeat(support, k, axis=0), k, axis=1)[:rows, :cols] if k > 1 else support
    touched = np.bincount(labels[on_line & dark], minlength=count + 1) > 0
    touched[0] = False
    return touched[labels]


def _segment_one(method, grey, opaque, small, flat_small, light_small, k, threshold, pixel_size, cleanup_px,
                 dotted):
    """(contact, groove labels or None, threshold) of one method on the full image."""
    dots = pixel_size if dotted else None
    if method == "otsu":
        level = otsu_threshold(grey[opaque] if not opaque.all() else grey) if threshold is None else threshold
        return (*_cleaned((grey > level) & opaque, cleanup_px, dots), float(level))
    if method == "local":
        surface = _sauvola(flat_small, threshold)
        level = float(np.median(surface))
        contact = grey > upsample(surface * light_small, grey.shape, k)
        return (*_cleaned(contact & opaque, cleanup_px, dots), level)
    if threshold is None:  # dark both for the whole image and for its neighbourhood (a shadow is not a groove)
        surface = np.minimum(_sauvola(flat_small, None), otsu_threshold(flat_small))
    else:
        surface = np.full(small.shape, threshold, dtype=np.float32)
    level = float(np.median(surface))
    dark = grey <= upsample(surface * light_small, grey.shape, k)
    pixel = float(np.sqrt(pixel_size[0] * pixel_size[1]))
    grooves = _ridge_grooves(dark, _ridge_support(flat_small, pixel, k), k)
    return (*_cleaned(~grooves & opaque, cleanup_px, dots), float(level))


def segment(grey, method="otsu", threshold=None, opaque=None, cleanup_px=0, pixel_size=(1e-4, 1e-4), dotted=False,
            source="image"):
    """The contact of a tread image by one method, or the best of them (``auto``).

    Parameters
    ----------
    grey : numpy.ndarray
        Grey level in [0, 1], bright = contact (already inverted for ink prints).
    method : str
        One of :data:`METHODS`.
    threshold : float, optional
        A fixed level instead of the method's own: of the grey (``otsu``) or of the
        flattened grey (``local``, ``ridge``, each candidate of ``auto``) [-].
    opaque : numpy.ndarray of bool, optional
        False on transparent pixels (groove); default all opaque.
    cleanup_px : int
        Contact specks and groove holes of at most this many pixels are removed [pixels].
    pixel_size : tuple of float
        (dx, dy) of a pixel [m] (the ridge filter's scales, the dotted sipes).
    dotted : bool
        An ink print: close dotted sipes along their direction before the cleanup
        (:func:`core.tread.print_cleanup.close_dotted_lines`).
    source : str
        What the image is, for messages.

    Returns
    -------
    Segmentation

    Raises
    ------
    TreadexError
        An unknown method; an image with no groove structure (quality below
        :data:`QUALITY_FLOOR`, or uniform but not white).
    """
    if method not in METHODS:
        raise TreadexError(f"method: {method!r} is not one of {', '.join(METHODS)}")
    grey = np.asarray(grey, dtype=np.float32)
    opaque = np.ones(grey.shape, dtype=bool) if opaque is None else np.asarray(opaque, dtype=bool)
    seen = grey[opaque] if not opaque.all() else grey
    if seen.size == 0:
        raise TreadexError(f"image: {source} has no contacting area at all (every pixel is transparent)")
    low, high = float(seen.min()), float(seen.max())
    if high - low < 1e-6:  # uniform: a slick when white, else nothing at all
        if low >= 1 - 1e-6:
            contact = opaque.copy()
            return Segmentation(contact, "otsu" if method == "auto" else method, 0.5, 1.0, {})
        raise TreadexError(f"image: {source} has no contacting area at all and no groove structure found: it is "
                           f"uniform (grey {low:.3g}, quality 0)")
    k = reduction(grey.shape)
    small = block_mean(grey, k)
    light_small = illumination(small)
    flat_small = np.clip(small / light_small, 0, 1)
    candidates = ("otsu", "local", "ridge") if method == "auto" else (method,)

    def one(name):
        contact, labels, level = _segment_one(name, grey, opaque, small, flat_small, light_small, k, threshold,
                                              pixel_size, cleanup_px, dotted)
        return contact, labels, level, segmentation_quality(block_mean(contact, k), flat_small)

    found = {name: one(name) for name in candidates}
    best = max(entry[3] for entry in found.values())
    chosen = next(name for name in candidates if found[name][3] >= best - QUALITY_TIE)
    contact, labels, level, quality = found[chosen]
    scores = {name: round(entry[3], 6) for name, entry in found.items()}
    if quality < QUALITY_FLOOR:
        if len(found) == 1:  # the user's one method failed: say whether another would pass
            others = {name: one(name)[3] for name in METHODS[1:] if name != chosen}
            closest = max(others, key=others.get)
            tried = (f"with {chosen}; {closest} {others[closest]:.2f} would pass: `--method {closest}`"
                     if others[closest] >= QUALITY_FLOOR
                     else f"with {chosen}; at best {closest} {others[closest]:.2f}, below {QUALITY_FLOOR:g}")
        else:
            tried = ("at best: " + ", ".join(f"{n} {s:.2f}" for n, s in scores.items())
                     + f"; below {QUALITY_FLOOR:g}")
        raise TreadexError(f"image: no groove structure found in {source} (quality {quality:.2f} {tried}): "
                           "is it a tread image?")
    return Segmentation(contact=contact, method=chosen, threshold=float(level), quality=float(quality), scores=scores,
                        groove_labels=labels)


def segmentation_outline(contact):
    """Pixels on the boundary between contact and groove (for drawing the segmentation over the image).

    Examples
    --------
    >>> contact = np.ones((5, 5), dtype=bool); contact[:, 2] = False
    >>> segmentation_outline(contact).astype(int)[0].tolist()
    [0, 1, 1, 1, 0]
    """
    from skimage.segmentation import find_boundaries

    return find_boundaries(np.asarray(contact, dtype=bool), mode="thick")
