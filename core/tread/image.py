"""Tread images: decoding to grey levels and opacity, and the physical size of a pixel.

Orientation (shared convention): image rows are the rolling (circumferential)
direction and the top row (row 0) enters the contact patch first when rolling
forward; image columns are lateral, column 0 at the image left. The band is
periodic along the rows.

RGB is converted to grey with :func:`skimage.color.rgb2gray` (Y = 0.2125 R +
0.7154 G + 0.0721 B, the ITU-R BT.709 luma); integer pixels are scaled by their
type's full scale to [0, 1]. Transparent pixels (alpha < 50 %) are not opaque, and
the segmentation makes them groove. What is contact is decided downstream, by
:mod:`core.tread.segmentation` (thresholds, cleanup, depth maps).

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
from ..errors import TreadexError

#: Largest accepted image, in pixels (6000 × 6000). Checked on the file header
#: before decoding; Pillow's own bomb limit (89.5 Mpx) is far above it.
MAX_PIXELS = 36_000_000
#: Largest decoded image accepted [bytes]: the pixels at 4 channels of 16 bits. Every dimension of
#: the decoded array counts (TIFF planes, volumes), read from the header before decoding.
MAX_DECODED_BYTES = MAX_PIXELS * 4 * 2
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
    """Raise unless the image at ``path`` decodes to at most ``max_bytes`` (:data:`MAX_DECODED_BYTES`).

    Returns its (rows, cols).
    """
    max_bytes = MAX_DECODED_BYTES if max_bytes is None else max_bytes
    plane, size, shape = decoded_layout(path)
    if size > max_bytes:
        raise TreadexError(
            f"image: {path} decodes to {' x '.join(map(str, shape))} values = {size / 2**20:,.0f} MB, above the "
            f"limit of {max_bytes / 2**20:,.0f} MB (guard against decompression bombs)"
        )
    return plane


def check_decode_memory(path):
    """Refuse an image whose decoding would exceed the memory budget, from its header; return the estimate [bytes].

    The decoded pixels, their float32 copy per channel (:func:`image_to_grey`), the grey level
    and the opacity are counted.
    """
    from ..budget import check_grid

    (rows, cols), size, shape = decoded_layout(path)
    channels = shape[2] if len(shape) == 3 and shape[2] <= 4 else 1
    need = size + float(rows) * cols * (4 * channels + 4 + 1)
    return check_grid(f"image: {path}", (rows, cols), "decoded image", need, "use an image of fewer pixels")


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
    plane = check_decoded_size(path)
    check_pixel_limit(plane, max_pixels, str(path))
    check_decode_memory(path)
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
            raise TreadexError(f"image: {source} holds floats outside [0, 1] "
                               f"(range {values.min():g}..{values.max():g})")
        return values, 32
    raise TreadexError(f"image: {source} has unsupported pixel type {pixels.dtype}")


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


#: Smallest and largest pixel of a tread image [m]: a microscope's and a thumbnail's (the hard limit).
PIXEL_RANGE = (1e-6, 0.05)
#: Plausible pixels per metre of a tread image [1/m]: from 0.2 px/mm (a 5 mm pixel, the coarsest that
#: still draws an 8 mm groove) to 100 px/mm (a 10 µm pixel, a 2540 dpi scan; finer shows the rubber's grain).
MIN_RESOLUTION, MAX_RESOLUTION = 200.0, 1e5
#: Plausible lateral width of a tread image [m]: a 10 mm strip of one rib to a 1 m wide earthmover tread.
MIN_IMAGE_WIDTH, MAX_IMAGE_WIDTH = 10e-3, 1.0
#: Plausible circumferential length of a tread image [m]: a 5 mm strip to a whole 15 m band.
MIN_IMAGE_LENGTH, MAX_IMAGE_LENGTH = 5e-3, 15.0


def _plausible_pixel(name, size, pixels=None):
    low, high = PIXEL_RANGE
    if not low <= size <= high:
        given = f"{size * pixels:.6g} m over {pixels} pixels gives" if pixels else "gives"
        raise TreadexError(f"{name}: {given} a {size * 1e3:.3g} mm pixel; a tread image's pixel must lie "
                           f"between {low * 1e3:g} and {high * 1e3:g} mm")
    return size

