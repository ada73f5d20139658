"""Photo-like and print-like tread images made from a known binary tread (test images with a known truth).

A designer's images are photographs (uneven light, blur, sensor noise, JPEG, a slight
rotation, background around the tread) or ink footprints scanned from paper (blotchy
ink, paper texture, specks, dotted sipes). These functions degrade a known binary
tread, True on contact, in those ways, with every random choice drawn from a seed,
and return the image with the geometry a segmentation must recover: the rotation and
where the tread lies. Conventions as in :mod:`patterns.generate` (rows are the
rolling direction; bright is contact in a photo, dark in a print).
"""

import io
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RealisticImage:
    """A degraded tread image and its truth.

    Attributes
    ----------
    pixels : numpy.ndarray
        8-bit grey image (rows = rolling direction), decoded from its JPEG when compressed.
    truth : numpy.ndarray of bool
        The binary tread it was made from, True on contact (before rotation and margins).
    rotation_deg : float
        Counter-clockwise angle by which the tread was rotated in the image [deg].
    margin_px : int
        Background added on every side before the rotation [pixels].
    kind : str
        "photo" (bright contact) or "print" (dark ink contact).
    """

    pixels: np.ndarray
    truth: np.ndarray
    rotation_deg: float
    margin_px: int
    kind: str


def _smooth_field(shape, scale_px, rng):
    """A smooth random field of unit standard deviation with structures of about ``scale_px`` pixels."""
    from scipy import ndimage

    field = ndimage.gaussian_filter(rng.standard_normal(shape), scale_px, mode="wrap")
    return (field - field.mean()) / (field.std() + 1e-12)


def _place(image, margin_px, rotation_deg, background):
    """``image`` with ``margin_px`` of ``background`` on every side, rotated counter-clockwise (grown to fit)."""
    from skimage.transform import rotate

    framed = np.pad(image, margin_px, mode="constant", constant_values=background)
    if rotation_deg:
        framed = rotate(framed, rotation_deg, resize=True, order=1, mode="constant", cval=background,
                        preserve_range=True)
    return framed


def _jpeg(grey, quality):
    """8-bit grey levels after a JPEG round trip at ``quality`` (0-100; None: no compression)."""
    import imageio.v3 as iio

    pixels = np.rint(np.clip(grey, 0, 1) * 255).astype(np.uint8)
    if quality is None:
        return pixels
    data = iio.imwrite("<bytes>", pixels, extension=".jpg", quality=int(quality))
    return iio.imread(io.BytesIO(data), extension=".jpg")


def photo_like(truth, seed=0, rotation_deg=3.0, margin_px=24, gradient=0.6, vignetting=0.35, noise=0.04,
               blur_px=1.0, jpeg_quality=75, contact_grey=0.8, groove_grey=0.25, background_grey=0.1, shadow=0.0,
               shadow_edge=0.03):
    """A photograph-like image of a binary tread.

    Parameters
    ----------
    truth : numpy.ndarray of bool
        The tread, True on contact.
    seed : int
        Seed of the noise.
    rotation_deg : float
        Counter-clockwise rotation of the tread in the image [deg].
    margin_px : int
        Background on every side [pixels].
    gradient : float
        Light falling off linearly across the image from left to right: the right edge gets
        1 − ``gradient`` of the left's [-].
    vignetting : float
        Light falling off with the squared distance from the centre: the corners get
        1 − ``vignetting`` [-].
    shadow : float
        A dark lower third (the tread's own shadow, a hand): below two thirds of the height the light
        falls to 1 − ``shadow`` of the rest [-].
    shadow_edge : float
        Width of the shadow's soft edge (a logistic step), as a share of the height [-].
    noise : float
        Standard deviation of the sensor noise [grey levels, 0-1].
    blur_px : float
        Gaussian blur (lens, focus) [pixels].
    jpeg_quality : int or None
        JPEG compression quality.
    contact_grey, groove_grey, background_grey : float
        Reflectance of the rubber surface, the groove floor and the table [0-1].

    Returns
    -------
    RealisticImage
    """
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    scene = np.where(truth, contact_grey, groove_grey).astype(float)
    scene = _place(scene, margin_px, rotation_deg, background_grey)
    rows, cols = scene.shape
    y, x = np.mgrid[0:rows, 0:cols]
    u, v = x / max(cols - 1, 1), y / max(rows - 1, 1)
    light = (1 - gradient * u) * (1 - vignetting * ((u - 0.5) ** 2 + (v - 0.5) ** 2) * 2)
    if shadow:
        light = light * (1 - shadow / (1 + np.exp(-(v - 2 / 3) / shadow_edge)))
    grey = ndimage.gaussian_filter(scene * light, blur_px) if blur_px else scene * light
    grey = grey + noise * rng.standard_normal(grey.shape)
    return RealisticImage(pixels=_jpeg(grey, jpeg_quality), truth=np.asarray(truth, dtype=bool),
                          rotation_deg=float(rotation_deg), margin_px=int(margin_px), kind="photo")


def print_like(truth, seed=0, rotation_deg=2.0, margin_px=24, blotch=0.25, blotch_scale_px=12.0, holes=0.004,
               specks=0.002, paper=0.05, blur_px=0.7, jpeg_quality=85, dotted=None, ink_grey=0.15,
               paper_grey=0.92):
    """An ink footprint scanned from paper: dark ink where the tread touched.

    Parameters
    ----------
    truth : numpy.ndarray of bool
        The tread, True on contact.
    seed : int
        Seed of every random choice.
    rotation_deg : float
        Counter-clockwise rotation of the print on the scanner [deg].
    margin_px : int
        Paper on every side [pixels].
    blotch : float
        Unevenness of the ink: its darkness varies by this share, in patches [-].
    blotch_scale_px : float
        Size of the ink patches [pixels].
    holes, specks : float
        Share of the ink without ink (single-pixel holes) and of the paper with stray ink (specks) [-].
    paper : float
        Standard deviation of the paper texture [grey levels, 0-1].
    blur_px : float
        Scanner blur [pixels].
    jpeg_quality : int or None
        JPEG compression quality.
    dotted : numpy.ndarray of bool, optional
        Pixels of thin sipes that print as dotted lines: ink (contact) on every other
        pair of pixels along them, as a closed sipe prints.
    ink_grey, paper_grey : float
        Grey of full ink and of the paper [0-1].

    Returns
    -------
    RealisticImage
    """
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    truth = np.asarray(truth, dtype=bool)
    ink = truth.astype(float)
    if dotted is not None:  # ink bridges every other 2 px along the sipes
        rows = np.arange(truth.shape[0])[:, None] + np.arange(truth.shape[1])[None, :]
        ink = np.where(dotted & (rows // 2 % 2 == 0), 1.0, ink)
    darkness = np.clip(1 + blotch * _smooth_field(truth.shape, blotch_scale_px, rng), 0.3, 1.3)
    ink = ink * darkness
    ink[truth & (rng.random(truth.shape) < holes)] = 0.0
    ink[~truth & (rng.random(truth.shape) < specks)] = 1.0
    grey = paper_grey - (paper_grey - ink_grey) * np.clip(ink, 0, 1.2)
    grey = _place(grey, margin_px, rotation_deg, paper_grey)
    texture = paper * (0.6 * rng.standard_normal(grey.shape) + 0.8 * _smooth_field(grey.shape, 2.0, rng))
    grey = ndimage.gaussian_filter(grey + texture, blur_px) if blur_px else grey + texture
    return RealisticImage(pixels=_jpeg(grey, jpeg_quality), truth=truth, rotation_deg=float(rotation_deg),
                          margin_px=int(margin_px), kind="print")
