"""From a tread image to a :class:`~core.tread.pattern.TreadPattern` (T, IT, regions, pitches).

The data goes one way, through one pure function of each stage's module:

1. decode (:mod:`core.tread.image`) — grey levels, opacity, pixel limit, the pixel size;
2. geometry (:mod:`core.tread.geometry`) — invert, deskew, crop to the tread band
   (:func:`prepare_image`);
3. contact (:mod:`core.tread.segmentation`: in image mode a segmentation method, the
   cleanup of specks, holes and dotted sipes; in depth-map mode the height ratios),
   then the brush strokes of :mod:`core.tread.corrections` (:func:`find_contact`,
   :func:`correct_contact`);
4. groove regions and rib-height ratios → pixel-level T (:mod:`core.tread.regions`,
   :mod:`core.tread.rib_factor`; :func:`describe_grooves`);
5. pitch layout around the circumference (:mod:`core.tread.pitch`; :func:`lay_out_band`);
6. area-average resampling to the element grid (:mod:`core.tread.grid`; :func:`to_element_grid`).

Each array whose size comes from the user is estimated against the memory budget
(:mod:`core.budget`) before it is allocated: the image's analysis
(:func:`check_pixel_memory`, the deskewed image too), the stretched band and the
element grid (:func:`core.tread.grid.element_grid`).
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..budget import TREAD_BYTES_PER_BAND_ROW, TREAD_BYTES_PER_PIXEL, check_grid, check_memory
from ..errors import TreadexError
from ..rich import html_of, text_of
from .corrections import apply_strokes, parse_strokes
from .geometry import auto_crop_box, check_crop, estimate_rotation, turned_shape
from .geometry import deskew as turn_back
from .grid import DEFAULT_ELEMENT_SIZE, IT_THRESHOLD, element_grid, resample_to_elements
from .image import MAX_PIXELS, DecodedImage, decode_tread_image, pixel_size
from .pattern import TreadPattern
from .pitch import PitchLayout, pitch_row_weights, plan_pitches, source_pitches_from, tire_circumference
from .regions import assign_rib_ratios, label_grooves
from .rib_factor import rib_factor_law as _law
from .segmentation import CLEANUP_AREA, DEPTH_STEP, check_threshold, cleanup_pixels, segment, segment_depth_map


@dataclass(frozen=True)
class TreadImageResult:
    """Everything the image pipeline found.

    Attributes
    ----------
    pattern : TreadPattern
        T and IT on the element grid.
    contact : numpy.ndarray of bool
        Pixel-level contact.
    pixel_t : numpy.ndarray
        Pixel-level T (float32).
    pixel_size : tuple of float
        (dx, dy) of a pixel [m].
    regions : GrooveRegions or None
        Labelled groove regions (None when not requested).
    threshold : float
        Grey threshold used (image mode) or contact level (depth map) [-].
    layout : PitchLayout
        Pitches around the band.
    method : str
        Segmentation method used (``auto`` resolved; ``depth-map`` for a depth map, ``saved`` for a saved pattern).
    quality : float
        Segmentation quality (:func:`core.tread.segmentation.segmentation_quality`; NaN for a depth map) [-].
    rotation_deg : float
        Rotation the image was turned back by (0 without deskew) [deg].
    crop_box : tuple of int or None
        (row0, row1, col0, col1) of the tread band in the deskewed image [pixels]; None without crop.
    grey : numpy.ndarray or None
        The analysed image's grey levels (after invert, deskew and crop), 0-255 as uint8, the
        pixels of ``contact``: what the segmentation is drawn over (None for a saved pattern).
    drawing : core.tread.cad.band.DrawnBand or None
        A CAD drawing's outlines and their exact fractions (None for an image); its
        ``contact`` and ``pixel_t`` are then the elements' own.
    """

    pattern: TreadPattern
    contact: np.ndarray
    pixel_t: np.ndarray
    pixel_size: tuple
    regions: object
    threshold: float
    layout: PitchLayout
    method: str = "otsu"
    quality: float = float("nan")
    rotation_deg: float = 0.0
    crop_box: tuple = None
    grey: np.ndarray = None
    drawing: object = None

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    def segmentation(self):
        """The segmentation as JSON values: method, threshold, quality, rotation_deg, crop_box."""
        return {"method": self.method, "threshold": None if np.isnan(self.threshold) else self.threshold,
                "quality": None if np.isnan(self.quality) else self.quality, "rotation_deg": self.rotation_deg,
                "crop_box": None if self.crop_box is None else list(self.crop_box)}


@dataclass(frozen=True)
class PreparedImage:
    """A tread image turned to the rolling direction and cropped to the tread band: what is segmented.

    Attributes
    ----------
    image : DecodedImage
        Grey (bright = contact after ``invert``) and opacity of the analysed image.
    rotation_deg : float
        The rotation it was turned back by [deg].
    crop_box : tuple of int or None
        (row0, row1, col0, col1) in the turned image [pixels].
    """

    image: DecodedImage
    rotation_deg: float = 0.0
    crop_box: tuple = None


def prepare_image(image, invert=False, deskew=False, crop="none"):
    """Invert, deskew and crop a decoded image (the geometry stage of :func:`analyse_tread_image`).

    Parameters
    ----------
    image : DecodedImage
        The decoded image.
    invert : bool
        Dark is contact (ink prints): the grey is inverted first.
    deskew : bool
        Turn the image back by the rotation of its circumferential grooves
        (:func:`core.tread.geometry.estimate_rotation`).
    crop : str
        ``"auto"``: keep only the tread band (:func:`core.tread.geometry.auto_crop_box`); ``"none"``.

    Returns
    -------
    PreparedImage

    Raises
    ------
    TreadexError
        An unknown crop mode; a deskewed image above the memory budget (:func:`check_pixel_memory`).
    """
    check_crop(crop)
    grey, opaque = image.grey, image.opaque
    if invert:
        grey = 1.0 - grey
    rotation = 0.0
    if deskew:
        rotation = estimate_rotation(grey)
        check_pixel_memory(turned_shape(grey.shape, rotation), image.source or "image", "deskewed ")
        grey, opaque = turn_back(grey, opaque, rotation)
    box = None
    if crop == "auto":
        box = auto_crop_box(grey)
        grey, opaque = grey[box[0] : box[1], box[2] : box[3]], opaque[box[0] : box[1], box[2] : box[3]]
    prepared = DecodedImage(grey=np.ascontiguousarray(grey, dtype=np.float32), opaque=np.ascontiguousarray(opaque),
                            bit_depth=image.bit_depth, source=image.source)
    return PreparedImage(image=prepared, rotation_deg=float(rotation), crop_box=box)


def check_pixel_memory(shape, source="image", what=""):
    """Refuse an image whose analysis would exceed the memory budget, before any of it is allocated.

    The segmentation, the groove regions (their labels, distance transform and widths) and
    pixel-level T take about :data:`~core.budget.TREAD_BYTES_PER_PIXEL` a pixel at their peak.

    Parameters
    ----------
    shape : tuple of int
        (rows, cols) of the image to analyse [pixels].
    source : str
        What the image is, for the message.
    what : str
        How it was made, for the message (``"deskewed "``).

    Examples
    --------
    >>> check_pixel_memory((4000, 6000)) > 0
    True
    >>> check_pixel_memory((60_000, 60_000), "scan.png")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: image: scan.png would need a 60,000 × 60,000 pixel analysis (≈ 173 GB), above ...
    """
    rows, cols = (float(n) for n in shape)
    return check_grid(f"image: {source}", (rows, cols), f"{what}pixel analysis", rows * cols * TREAD_BYTES_PER_PIXEL,
                      "use an image of fewer pixels (it is averaged onto the elements anyway)")


def find_contact(image, pixel, *, depth_map=False, method="otsu", threshold=None, invert=False,
                 cleanup_area=CLEANUP_AREA, source="image"):
    """The contact of the analysed image: a segmentation method (image mode) or the height ratios (depth map).

    Parameters
    ----------
    image : DecodedImage
        The analysed image (:func:`prepare_image`).
    pixel : tuple of float
        (dx, dy) of a pixel [m].
    depth_map : bool
        Grey = rubber height / tread depth.
    method, threshold, invert, cleanup_area, source
        As in :func:`analyse_tread_image`.

    Returns
    -------
    core.tread.segmentation.Segmentation
        With the depth map's level codes in depth-map mode.
    """
    if depth_map:
        return segment_depth_map(image, threshold)
    if threshold is not None:
        threshold = check_threshold(threshold)
    return segment(image.grey, method, threshold, image.opaque, cleanup_pixels(cleanup_area, pixel[0] * pixel[1]),
                   pixel_size=pixel, dotted=invert, source=source)


def correct_contact(found, pixel, strokes, source="image"):
    """The segmentation with the brush strokes applied in order, refused when no contact is left.

    Parameters
    ----------
    found : core.tread.segmentation.Segmentation
        From :func:`find_contact`.
    pixel : tuple of float
        (dx, dy) of a pixel [m].
    strokes : tuple of Stroke
        Parsed brush corrections (:func:`core.tread.corrections.parse_strokes`).
    source : str
        What the image is, for messages.

    Returns
    -------
    core.tread.segmentation.Segmentation
        Without the groove labels when a stroke moved the grooves.

    Raises
    ------
    TreadexError
        Strokes on a depth map; an image without any contact.
    """
    depth_map = found.level_codes is not None
    if strokes:
        if depth_map:
            raise TreadexError("strokes: brush corrections apply to image mode, not to a depth map")
        # the strokes moved the grooves: they are labelled again
        found = dataclasses.replace(found, contact=apply_strokes(found.contact, pixel, strokes), groove_labels=None)
    if not found.contact.any():
        what = f"contact level {found.threshold:g}" if depth_map else f"threshold {found.threshold:.4g}"
        raise TreadexError(f"image: {source} has no contacting area at all ({what})")
    return found


def describe_grooves(found, pixel, annotations=(), law=None):
    """The groove regions of the contact with their rib-height ratios and T (a depth map's from its levels).

    Parameters
    ----------
    found : core.tread.segmentation.Segmentation
        The corrected contact (:func:`correct_contact`).
    pixel : tuple of float
        (dx, dy) of a pixel [m].
    annotations : sequence of Annotation
        Rib-height ratios keyed by points.
    law : RibFactorLaw, optional
        Law for T of non-contacting ribs.

    Returns
    -------
    core.tread.regions.GrooveRegions
    """
    codes = found.level_codes
    regions = label_grooves(found.contact, pixel, level_codes=codes, labels=found.groove_labels)
    base = None
    if codes is not None:
        # the region's level, an exact multiple of the step (float32 ratios round off)
        base = [round(int(codes[int(r.point_m[0] // pixel[0]), int(r.point_m[1] // pixel[1])]) * DEPTH_STEP, 10)
                for r in regions.regions]
    return assign_rib_ratios(regions, annotations, law, base_ratios=base)


@dataclass(frozen=True)
class BandLayout:
    """The pitches around the band and how the image's rows are stretched onto the element rows.

    Attributes
    ----------
    layout : PitchLayout
        Pitches around the band.
    row_weights : scipy.sparse matrix or None
        Image rows → element rows (:func:`core.tread.pitch.pitch_row_weights`); None when
        the image is the whole band.
    element_size : tuple of float
        (along, across) element size to resample to [m]; along tiles the circumference.
    """

    layout: PitchLayout
    row_weights: object
    element_size: tuple


def lay_out_band(shape, pixel, element_size, *, image_pitches=None, image_pitch_letters=None, pitch_sequence=None,
                 pitch_ratios=None, circumference=None, tire_size=None):
    """The pitch layout around the band, its element grid and stretched rows checked against the memory budget.

    Parameters
    ----------
    shape : tuple of int
        (rows, cols) of the analysed image [pixels].
    pixel : tuple of float
        (dx, dy) of a pixel [m].
    element_size : tuple of float
        Requested (along, across) element size [m].
    image_pitches, image_pitch_letters, pitch_sequence, pitch_ratios, circumference, tire_size
        As in :func:`analyse_tread_image`.

    Returns
    -------
    BandLayout
    """
    rows, cols = shape
    sources = source_pitches_from(image_pitches, image_pitch_letters, rows)
    circumference = _circumference(circumference, tire_size)
    if pitch_sequence is None and circumference is None:  # the image is the whole band
        layout = PitchLayout(sequence="".join(p.letter for p in sources),
                             lengths_m=tuple((p.stop - p.start) * pixel[0] for p in sources),
                             circumference_m=rows * pixel[0])
        element_grid((rows * pixel[0], cols * pixel[1]), element_size, cols)
        return BandLayout(layout=layout, row_weights=None, element_size=element_size)
    layout = plan_pitches(sources, pixel[0], pitch_sequence, circumference, pitch_ratios)
    n_rows, _ = element_grid((layout.circumference_m, cols * pixel[1]), element_size, cols)
    # every pitch around the band places the rows of an image pitch, each an overlap weight or two
    placed = layout.count * max(p.stop - p.start for p in sources)
    check_memory(f"band ({layout.circumference_m:.6g} m around, {layout.count:,} pitches)", placed + n_rows,
                 "stretched image rows", TREAD_BYTES_PER_BAND_ROW)
    row_weights = pitch_row_weights(layout, sources, rows, n_rows)
    return BandLayout(layout=layout, row_weights=row_weights,
                      element_size=(layout.circumference_m / n_rows, element_size[1]))


def to_element_grid(t_pixels, contact, pixel, band, it_threshold=IT_THRESHOLD):
    """T, IT and the element size on the element grid, by area averaging (:mod:`core.tread.grid`).

    Parameters
    ----------
    t_pixels : numpy.ndarray or None
        Pixel-level T; None when T is the contact itself (no regions).
    contact : numpy.ndarray of bool
        Pixel-level contact.
    pixel : tuple of float
        (dx, dy) of a pixel [m].
    band : BandLayout
        From :func:`lay_out_band`.
    it_threshold : float
        Contacting fraction at or above which IT = 1 [-].

    Returns
    -------
    T, IT, (dx, dy)
        As :func:`core.tread.grid.resample_to_elements`.
    """
    return resample_to_elements(t_pixels, contact, pixel, band.element_size, it_threshold, band.row_weights)


def make_pattern(T, IT, element_size, layout, regions=None, name="", source=""):
    """The :class:`~core.tread.pattern.TreadPattern` of an element grid, its regions and its pitches.

    The pitch lengths are rescaled to sum to the grid's circumference exactly.
    """
    dx, dy = element_size
    return TreadPattern(
        T=T, IT=IT, dx=dx, dy=dy, name=name, source=source,
        annotations=tuple(r.to_dict() for r in regions.regions) if regions is not None else (),
        pitch_lengths=_rescaled(layout.lengths_m, T.shape[0] * dx), pitch_sequence=layout.sequence,
    )


def analyse_tread_image(
    image,
    *,
    width=None,
    length=None,
    resolution=None,
    element_size=DEFAULT_ELEMENT_SIZE,
    invert=False,
    depth_map=False,
    method="otsu",
    threshold=None,
    cleanup_area=CLEANUP_AREA,
    deskew=False,
    crop="none",
    strokes=(),
    annotations=(),
    rib_factor_law=None,
    it_threshold=IT_THRESHOLD,
    image_pitches=None,
    image_pitch_letters=None,
    pitch_sequence=None,
    pitch_ratios=None,
    circumference=None,
    tire_size=None,
    describe_regions=True,
    name="",
    source="",
):
    """Turn a decoded tread image into T, IT and annotated groove regions.

    Parameters
    ----------
    image : DecodedImage
        From :func:`core.tread.image.decode_tread_image` (rows = rolling
        direction, top row enters the patch first).
    width, length : float, optional
        Physical scale: lateral image width [m] and circumferential image length [m]
        (see :func:`core.tread.image.pixel_size`); with ``crop="auto"`` those of the
        cropped tread band.
    resolution : float, optional
        Pixels per metre [1/m], instead of ``width`` and ``length``.
    element_size : float
        Element size [m] (adjusted to tile the band exactly).
    invert : bool
        Dark is contact (image mode).
    depth_map : bool
        Grey = rubber height / tread depth (1 contact, 0 groove floor).
    method : str
        Image mode: segmentation method, ``otsu``, ``local``, ``ridge`` or ``auto``
        (:func:`core.tread.segmentation.segment`).
    threshold : float, optional
        Image mode: a fixed grey threshold in [0, 1] instead of the method's own (of the
        flattened grey for ``local`` and ``ridge``). Depth map: the height ratio at or
        above which a pixel is contact (default 1).
    cleanup_area : float
        Specks and holes up to this area are removed (image mode; with ``invert``,
        dotted sipes are closed first) [m²].
    deskew : bool
        Turn the image to the rolling direction first (reported as ``rotation_deg``).
    crop : str
        ``"auto"`` drops the background margins around the tread band (reported as ``crop_box``).
    strokes : sequence of Stroke or records
        Brush corrections, applied in order to the contact before the regions
        (:func:`core.tread.corrections.apply_strokes`).
    annotations : sequence of Annotation
        Rib-height ratios keyed by points.
    rib_factor_law : str or RibFactorLaw, optional
        Law for T of non-contacting ribs (default ``"paper"``).
    it_threshold : float
        Contacting fraction at or above which IT = 1 [-].
    image_pitches, image_pitch_letters : optional
        Lengths [m] and letters of the pitches the image holds (default one "M").
    pitch_sequence : str, optional
        Pitch letters around the circumference.
    pitch_ratios : dict, optional
        Length ratio per pitch letter.
    circumference : float, optional
        Band circumference [m]; exclusive with ``tire_size``.
    tire_size : str, optional
        ISO metric size such as ``"205/55R16"`` giving the circumference.
    describe_regions : bool
        Label and describe the groove regions even without annotations.
    name, source : str
        Metadata.

    Returns
    -------
    TreadImageResult

    Raises
    ------
    TreadexError
        A bad option; no contact; an image, band or element grid above the memory budget.
    """
    law = _law(rib_factor_law)
    strokes = parse_strokes(strokes)
    label = source or "image"  # what the messages call it
    prepared = prepare_image(image, invert=invert and not depth_map, deskew=deskew, crop=crop)
    image = prepared.image
    pixel = pixel_size(image.shape, width, length, resolution)
    element = _element_size(element_size)
    check_pixel_memory(image.shape, label)
    # the band and its element grid first: a grid too large is refused before the segmentation runs
    band = lay_out_band(image.shape, pixel, element, image_pitches=image_pitches,
                        image_pitch_letters=image_pitch_letters, pitch_sequence=pitch_sequence,
                        pitch_ratios=pitch_ratios, circumference=circumference, tire_size=tire_size)
    found = find_contact(image, pixel, depth_map=depth_map, method=method, threshold=threshold, invert=invert,
                         cleanup_area=cleanup_area, source=label)
    found = correct_contact(found, pixel, strokes, label)
    regions = describe_grooves(found, pixel, annotations, law) if describe_regions or annotations or depth_map else None
    t_pixels = None if regions is None else regions.pixel_t()  # None: T is the contact, resampled once
    T, IT, size = to_element_grid(t_pixels, found.contact, pixel, band, it_threshold)
    return TreadImageResult(
        pattern=make_pattern(T, IT, size, band.layout, regions, name=name, source=source),
        contact=found.contact,
        pixel_t=found.contact.astype(np.float32) if t_pixels is None else t_pixels,
        pixel_size=pixel,
        regions=regions,
        threshold=found.threshold,
        layout=band.layout,
        method=found.method,
        quality=found.quality,
        rotation_deg=prepared.rotation_deg,
        crop_box=prepared.crop_box,
        grey=np.round(np.clip(image.grey, 0.0, 1.0) * 255).astype(np.uint8),
    )


def analyse_tread_file(path, *, max_pixels=MAX_PIXELS, **options):
    """Decode an image file and run :func:`analyse_tread_image` on it.

    Parameters
    ----------
    path : str or path-like
        PNG, JPEG, TIFF or BMP file.
    max_pixels : int
        Pixel limit checked on the file header before decoding.
    **options
        Options of :func:`analyse_tread_image` (``source`` defaults to the path).

    Returns
    -------
    TreadImageResult
    """
    image = decode_tread_image(path, max_pixels=max_pixels)
    options.setdefault("source", str(path))
    return analyse_tread_image(image, **options)


def tread_pattern_from_image(path, **options):
    """The :class:`~core.tread.pattern.TreadPattern` of an image file (see :func:`analyse_tread_file`)."""
    return analyse_tread_file(path, **options).pattern


def _element_size(element_size):
    size = _checks.positive_scalar("element_size", element_size, "m")
    return size, size


#: Plausible circumference of a tread band [m]: 0.1 m (a 32 mm model or castor wheel; a pitch sequence of
#: a few 30 mm pitches makes such a short band too) to 15 m (the largest mining tires are 4 m across, 12.6 m around).
MIN_CIRCUMFERENCE, MAX_CIRCUMFERENCE = 0.1, 15.0


def _circumference(circumference, tire_size):
    if circumference is not None and tire_size is not None:
        raise TreadexError("circumference: give the circumference or the tire size, not both")
    if circumference is not None:
        return _checks.positive_scalar("circumference", circumference, "m")
    if tire_size is not None:
        return tire_circumference(tire_size)
    return None


def _rescaled(lengths, total):
    """Pitch lengths scaled to sum to ``total`` (removes float round-off)."""
    lengths = np.asarray(lengths, dtype=float)
    return tuple(float(v) for v in lengths * (total / lengths.sum()))
