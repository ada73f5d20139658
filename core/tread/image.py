"""Tread images: decoding, contact segmentation, depth maps and physical scale.

Orientation (shared convention): image rows are the rolling (circumferential)
direction and the top row (row 0) enters the contact patch first when rolling
forward; image columns are lateral, column 0 at the image left. The band is
periodic along the rows.

* **Image mode**: bright is the contacting surface. The grey level (RGB is
  converted with :func:`skimage.color.rgb2gray`: Y = 0.2125 R + 0.7154 G + 0.0721 B,
  the ITU-R BT.709 luma)
  is thresholded with Otsu's method or a given level; ``invert`` swaps bright
  and dark first (ink footprints). Transparent pixels (alpha < 50 %) are groove.
  Contact specks and groove holes smaller than :data:`CLEANUP_AREA` are removed.
* **Depth-map mode** (tread scanners, often 16-bit): the grey level is the local
  rubber height as a fraction of the full tread depth; 1 is the contacting
  surface, 0 the groove floor, values between are non-contacting ribs of that
  height ratio. Ratios are quantised to :data:`DEPTH_STEP` (scanner noise), so
  contact is grey ≥ 1 − DEPTH_STEP/2 unless another contact level is given.

Decoding uses imageio (Pillow plugin for PNG, JPEG, BMP) and tifffile (TIFF).
The pixel count is read from the file header and checked against
:data:`MAX_PIXELS` *before* the pixels are decoded, which guards against
decompression bombs.
"""

import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import _checks
from .._warnings import captured
from ..errors import TreadexError, describe

#: Largest accepted image, in pixels (6000 × 6000). Checked on the file header
#: before decoding; Pillow's own bomb limit (89.5 Mpx) is far above it.
MAX_PIXELS = 36_000_000
#: Largest decoded image accepted [bytes]: the pixels at 4 channels of 16 bits. Every dimension of
#: the decoded array counts (TIFF planes, volumes), read from the header before decoding.
MAX_DECODED_BYTES = MAX_PIXELS * 4 * 2
#: Contact specks and groove holes with an area at or below this are cleaned away [m²].
CLEANUP_AREA = 0.25e-6
#: Height-ratio step to which depth maps are quantised [-].
DEPTH_STEP = 0.05
#: Histogram bins for Otsu's threshold.
OTSU_BINS = 1024
#: Pixels sampled (evenly strided) for Otsu's histogram on large images.
OTSU_SAMPLE = 2**20
#: Alpha (fraction of opaque) below which a pixel is transparent, i.e. groove [-].
ALPHA_CUTOFF = 0.5

_TIFF_SUFFIXES = {".tif", ".tiff"}
_PILLOW_FORMATS = {"PNG", "JPEG", "BMP", "TIFF", "MPO"}


@dataclass(frozen=True)
class DecodedImage:
    """A tread image decoded to grey levels.

    Attributes
    ----------
    grey : numpy.ndarray
        Grey level in [0, 1], float32, shape (rows, cols); rows are the rolling direction.
    opaque : numpy.ndarray
        True where the pixel is opaque (alpha ≥ 50 %); all True without alpha.
    bit_depth : int
        Bits per channel of the file (1, 8, 16 or 32).
    source : str
        Path of the file.
    """

    grey: np.ndarray
    opaque: np.ndarray
    bit_depth: int
    source: str = ""

    @property
    def shape(self):
        """(rows, cols) in pixels."""
        return self.grey.shape


def image_shape(path):
    """(rows, cols) of an image read from its header only, without decoding pixels.

    Raises
    ------
    TreadexError
        If the file is missing, empty or not a supported image.
    """
    return decoded_layout(path)[0]


def decoded_layout(path):
    """The image plane (rows, cols) and the bytes its first image decodes to, from the header only.

    The bytes count every dimension of the decoded array (a TIFF's planar samples,
    a volume's depth, the channels) at its bit depth, so that a file that would
    decode to more than :data:`MAX_DECODED_BYTES` is refused before decoding.

    Returns
    -------
    tuple
        ((rows, cols), decoded bytes, the decoded shape).

    Raises
    ------
    TreadexError
        If the file is missing, empty or not a supported image.
    """
    path = Path(path)
    if not path.is_file():
        raise TreadexError(f"image: file not found: {path}")
    if path.stat().st_size == 0:
        raise TreadexError(f"image: empty file: {path}")
    with open(path, "rb") as handle:
        magic = handle.read(4)
    if magic[:4] in (b"II*\x00", b"MM\x00*", b"II+\x00", b"MM\x00+"):
        import tifffile

        try:
            with tifffile.TiffFile(path) as tif:
                page = tif.pages[0]
                shape, itemsize = tuple(int(n) for n in page.shape), int(np.dtype(page.dtype).itemsize)
                rows, cols = int(page.imagelength), int(page.imagewidth)
        except Exception as exc:  # tifffile raises many types for broken files
            raise TreadexError(f"image: cannot read TIFF {path}: {_first_line(exc)}") from None
        return (rows, cols), int(np.prod(shape, dtype=object)) * itemsize, shape
    from PIL import Image, UnidentifiedImageError

    try:
        with captured():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            with Image.open(path) as image:  # lazy: reads the header only
                if image.format not in _PILLOW_FORMATS:
                    raise TreadexError(
                        f"image: unsupported format {image.format} in {path} (use PNG, JPEG, TIFF or BMP)"
                    )
                width, height = image.size
                bands = len(image.getbands())
                itemsize = 2 if image.mode.startswith("I;16") else 4 if image.mode in ("I", "F") else 1
    except Image.DecompressionBombError as exc:
        raise TreadexError(f"image: {path} is too large: {_first_line(exc)}") from None
    except UnidentifiedImageError:
        raise TreadexError(f"image: not an image (PNG, JPEG, TIFF or BMP): {path}") from None
    except (OSError, SyntaxError, ValueError) as exc:
        if isinstance(exc, TreadexError):
            raise
        raise TreadexError(f"image: cannot read {path}: {_first_line(exc)}") from None
    shape = (int(height), int(width)) + ((bands,) if bands > 1 else ())
    return (int(height), int(width)), int(height) * int(width) * bands * itemsize, shape


def check_decoded_size(path, max_bytes=None):
    """Raise unless the image at ``path`` decodes to at most ``max_bytes`` (:data:`MAX_DECODED_BYTES`); return its (rows, cols)."""
    max_bytes = MAX_DECODED_BYTES if max_bytes is None else max_bytes
    plane, size, shape = decoded_layout(path)
    if size > max_bytes:
        raise TreadexError(
            f"image: {path} decodes to {' x '.join(map(str, shape))} values = {size / 2**20:,.0f} MB, above the "
            f"limit of {max_bytes / 2**20:,.0f} MB (guard against decompression bombs)"
        )
    return plane


def _first_line(exc):
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def check_pixel_limit(shape, max_pixels=MAX_PIXELS, source="image"):
    """Raise unless rows × cols ≤ ``max_pixels``."""
    pixels = int(shape[0]) * int(shape[1])
    if pixels > max_pixels:
        raise TreadexError(
            f"image: {source} has {shape[0]} x {shape[1]} = {pixels} pixels, above the limit of "
            f"{max_pixels} (guard against decompression bombs)"
        )
    if pixels == 0:
        raise TreadexError(f"image: {source} has no pixels ({shape[0]} x {shape[1]})")


def decode_tread_image(path, max_pixels=MAX_PIXELS):
    """Decode a PNG, JPEG, TIFF or BMP tread image to grey levels and opacity.

    Parameters
    ----------
    path : str or path-like
        Image file.
    max_pixels : int
        Largest accepted rows × cols [pixels]; checked on the header before decoding.

    Returns
    -------
    DecodedImage

    Raises
    ------
    TreadexError
        Missing, empty, corrupt or non-image file; too many pixels; an unsupported layout.
    """
    import imageio.v3 as iio

    path = Path(path)
    check_pixel_limit(check_decoded_size(path), max_pixels, str(path))
    try:
        if path.suffix.lower() in _TIFF_SUFFIXES:
            import tifffile

            pixels = tifffile.imread(path, key=0)
        else:
            pixels = iio.imread(path, index=0)
    except TreadexError:
        raise
    except Exception as exc:  # decoders raise OSError, ValueError, SyntaxError, zlib.error...
        raise TreadexError(f"image: cannot decode {path}: {_first_line(exc)}") from None
    return image_to_grey(pixels, source=str(path))


def image_to_grey(pixels, source="image"):
    """Grey level in [0, 1] and opacity of a decoded pixel array.

    Accepts (rows, cols) grey, (rows, cols, 2) grey + alpha, (rows, cols, 3) RGB
    and (rows, cols, 4) RGBA, as bool, unsigned integers (full scale = 1),
    non-negative signed integers (type maximum = 1) or floats in [0, 1].

    Examples
    --------
    >>> image = image_to_grey(np.array([[0, 255]], dtype=np.uint8))
    >>> image.grey.tolist(), image.bit_depth
    ([[0.0, 1.0]], 8)
    """
    from skimage.color import rgb2gray

    pixels = np.asarray(pixels)
    if pixels.ndim == 3 and pixels.shape[-1] == 1:
        pixels = pixels[..., 0]
    if pixels.ndim not in (2, 3) or (pixels.ndim == 3 and pixels.shape[-1] not in (2, 3, 4)):
        raise TreadexError(
            f"image: {source} has pixel layout {pixels.shape}; expected grey, grey+alpha, RGB or RGBA"
        )
    values, bit_depth = _unit_range(pixels, source)
    if values.ndim == 2:
        grey, alpha = values, None
    elif values.shape[-1] == 2:
        grey, alpha = values[..., 0], values[..., 1]
    else:
        grey = rgb2gray(values[..., :3]).astype(np.float32, copy=False)
        # float32 luma weights sum to 1 − 6e-8: make full white exactly 1 again
        grey[grey > 1 - 2**-20] = 1.0
        alpha = values[..., 3] if values.shape[-1] == 4 else None
    opaque = np.ones(grey.shape, dtype=bool) if alpha is None else alpha >= ALPHA_CUTOFF
    grey = np.ascontiguousarray(grey, dtype=np.float32)
    return DecodedImage(grey=grey, opaque=opaque, bit_depth=bit_depth, source=str(source))


def _unit_range(pixels, source):
    """Scale integer pixels by their type's full scale to [0, 1] (float32)."""
    if pixels.dtype == bool:
        return pixels.astype(np.float32), 1
    if np.issubdtype(pixels.dtype, np.unsignedinteger):
        bits = pixels.dtype.itemsize * 8
        return np.multiply(pixels, np.float32(1 / (2**bits - 1)), dtype=np.float32), bits
    if np.issubdtype(pixels.dtype, np.signedinteger):
        if pixels.size and pixels.min() < 0:
            raise TreadexError(f"image: {source} holds negative {pixels.dtype} values")
        full = np.iinfo(pixels.dtype).max
        return np.multiply(pixels, np.float32(1 / full), dtype=np.float32), pixels.dtype.itemsize * 8
    if np.issubdtype(pixels.dtype, np.floating):
        values = pixels.astype(np.float32)
        finite = np.isfinite(values)
        if not finite.all():
            bad = values.size - int(finite.sum())
            raise TreadexError(f"image: {source} holds {bad:,} of {values.size:,} pixels that are not numbers "
                               "(NaN or infinite); a float image's grey levels must lie in [0, 1]")
        if values.size and (values.min() < 0 or values.max() > 1):
            raise TreadexError(f"image: {source} holds floats outside [0, 1] (range {values.min():g}..{values.max():g})")
        return values, 32
    raise TreadexError(f"image: {source} has unsupported pixel type {pixels.dtype}")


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
        threshold = _unit_threshold(threshold)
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


def _unit_threshold(value, name="threshold"):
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
    >>> image = image_to_grey(np.array([[0, 16384, 49151, 65535]], dtype=np.uint16))
    >>> ratios, contact = depth_ratios(image)
    >>> ratios.tolist(), contact.tolist()
    ([[0.0, 0.25, 0.75, 1.0]], [[False, False, False, True]])
    """
    step = _checks.positive_scalar("depth_step", step)
    contact_level = _unit_threshold(contact_level, "contact_level")
    ratios = np.where(image.opaque, image.grey, 0).astype(np.float32)
    ratios = (np.round(ratios / step) * step).clip(0, 1).astype(np.float32)
    contact = (ratios >= contact_level - 1e-6) & image.opaque
    ratios[contact] = 1.0
    return ratios, contact


def pixel_size(shape, width=None, length=None, resolution=None):
    """Pixel size (along rows dx, across columns dy) from the image's physical scale.

    Parameters
    ----------
    shape : tuple of int
        (rows, columns) of the image [-].
    width : float, optional
        Lateral width of the image [m].
    length : float, optional
        Circumferential length of the image [m]; without it the pixels are square.
    resolution : float, optional
        Pixels per metre (square pixels) [1/m], instead of ``width``/``length``.

    Returns
    -------
    tuple of float
        (dx, dy): pixel size along the rolling direction and lateral [m].

    Examples
    --------
    >>> [round(v * 1e3, 6) for v in pixel_size((100, 200), width=0.05)]
    [0.25, 0.25]
    """
    rows, cols = int(shape[0]), int(shape[1])
    if resolution is not None:
        if width is not None or length is not None:
            raise TreadexError("resolution: give either the pixels per length or the image width/length, not both")
        size = _plausible_pixel("resolution", 1.0 / _checks.positive_scalar("resolution", resolution, "px/m"))
        return size, size
    if width is None:
        if length is None:
            raise TreadexError("scale: give the image width, length or resolution")
        dx = _plausible_pixel("length", _checks.positive_scalar("length", length, "m") / rows, rows)
        return dx, dx
    dy = _plausible_pixel("width", _checks.positive_scalar("width", width, "m") / cols, cols)
    if length is None:
        return dy, dy
    dx = _plausible_pixel("length", _checks.positive_scalar("length", length, "m") / rows, rows)
    return dx, dy


#: Smallest and largest pixel of a tread image [m]: a microscope's and a thumbnail's.
PIXEL_RANGE = (1e-6, 0.05)


def _plausible_pixel(name, size, pixels=None):
    low, high = PIXEL_RANGE
    if not low <= size <= high:
        given = f"{size * pixels:.6g} m over {pixels} pixels gives" if pixels else "gives"
        raise TreadexError(f"{name}: {given} a {size * 1e3:.3g} mm pixel; a tread image's pixel must lie "
                           f"between {low * 1e3:g} and {high * 1e3:g} mm")
    return size
