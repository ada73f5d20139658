"""From a tread image to a :class:`~core.tread.pattern.TreadPattern` (T, IT, regions, pitches).

The stages run in order, each a pure function of its own module:

1. decode (:mod:`core.tread.image`) — grey levels, opacity, pixel limit;
2. geometry (:mod:`core.tread.geometry`) — invert, deskew, crop to the tread band;
3. contact (image mode: a segmentation method of :mod:`core.tread.segmentation`, the
   cleanup of specks, holes and dotted sipes, then the brush strokes of
   :mod:`core.tread.corrections`; depth-map mode: height ratios);
4. groove regions and rib-height ratios → pixel-level T (:mod:`core.tread.regions`,
   :mod:`core.tread.rib_factor`);
5. pitch layout around the circumference (:mod:`core.tread.pitch`);
6. area-average resampling to the element grid (:mod:`core.tread.grid`).
"""

from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError
from .pitch import PitchLayout, pitch_row_weights, plan_pitches, source_pitches_from, tire_circumference
from .rib_factor import rib_factor_law as _law
from .grid import DEFAULT_ELEMENT_SIZE, IT_THRESHOLD, element_count, resample_to_elements
from .corrections import apply_strokes, parse_strokes
from .geometry import auto_crop_box, check_crop, deskew as turn_back, estimate_rotation
from .image import (
    CLEANUP_AREA,
    DEPTH_STEP,
    MAX_PIXELS,
    DecodedImage,
    cleanup_pixels,
    decode_tread_image,
    depth_ratios,
    pixel_size,
)
from .pattern import TreadPattern
from .regions import assign_rib_ratios, label_grooves
from .segmentation import segment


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
    """
    check_crop(crop)
    grey, opaque = image.grey, image.opaque
    if invert:
        grey = 1.0 - grey
    rotation = 0.0
    if deskew:
        rotation = estimate_rotation(grey)
        grey, opaque = turn_back(grey, opaque, rotation)
    box = None
    if crop == "auto":
        box = auto_crop_box(grey)
        grey, opaque = grey[box[0] : box[1], box[2] : box[3]], opaque[box[0] : box[1], box[2] : box[3]]
    prepared = DecodedImage(grey=np.ascontiguousarray(grey, dtype=np.float32), opaque=np.ascontiguousarray(opaque),
                            bit_depth=image.bit_depth, source=image.source)
    return PreparedImage(image=prepared, rotation_deg=float(rotation), crop_box=box)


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
    """
    law = _law(rib_factor_law)
    strokes = parse_strokes(strokes)
    prepared = prepare_image(image, invert=invert and not depth_map, deskew=deskew, crop=crop)
    image = prepared.image
    rows = image.shape[0]
    px = pixel_size(image.shape, width, length, resolution)
    element = _element_size(element_size)
    contact, codes, used_threshold, used_method, quality, groove_labels = _pixel_contact(
        image, px, depth_map, method, threshold, invert, cleanup_area, source or "image")
    if strokes:
        if depth_map:
            raise TreadexError("strokes: brush corrections apply to image mode, not to a depth map")
        contact = apply_strokes(contact, px, strokes)
        groove_labels = None  # the strokes moved the grooves: label them again
    if not contact.any():
        what = f"contact level {used_threshold:g}" if depth_map else f"threshold {used_threshold:.4g}"
        raise TreadexError(f"image: {source or 'image'} has no contacting area at all ({what})")
    regions = None
    if describe_regions or annotations or depth_map:
        regions = label_grooves(contact, px, level_codes=codes, labels=groove_labels)
        base = None
        if depth_map:
            # the region's level, exact multiple of the step (float32 ratios round off)
            base = [
                round(int(codes[int(r.point_m[0] // px[0]), int(r.point_m[1] // px[1])]) * DEPTH_STEP, 10)
                for r in regions.regions
            ]
        regions = assign_rib_ratios(regions, annotations, law, base_ratios=base)
        t_pixels = regions.pixel_t()
    else:
        t_pixels = None  # T is the contact: resampled once
    sources = source_pitches_from(image_pitches, image_pitch_letters, rows)
    circumference = _circumference(circumference, tire_size)
    if pitch_sequence is None and circumference is None:  # the image is the whole band
        layout = PitchLayout(
            sequence="".join(p.letter for p in sources),
            lengths_m=tuple((p.stop - p.start) * px[0] for p in sources),
            circumference_m=rows * px[0],
        )
        row_weights = None
    else:
        layout = plan_pitches(sources, px[0], pitch_sequence, circumference, pitch_ratios)
        n_rows = element_count(layout.circumference_m, element[0], "element size (along)")
        row_weights = pitch_row_weights(layout, sources, rows, n_rows)
        element = (layout.circumference_m / n_rows, element[1])
    T, IT, (dx, dy) = resample_to_elements(t_pixels, contact, px, element, it_threshold, row_weights)
    pattern = TreadPattern(
        T=T,
        IT=IT,
        dx=dx,
        dy=dy,
        name=name,
        source=source,
        annotations=tuple(r.to_dict() for r in regions.regions) if regions is not None else (),
        pitch_lengths=_rescaled(layout.lengths_m, T.shape[0] * dx),
        pitch_sequence=layout.sequence,
    )
    return TreadImageResult(
        pattern=pattern,
        contact=contact,
        pixel_t=contact.astype(np.float32) if t_pixels is None else t_pixels,
        pixel_size=px,
        regions=regions,
        threshold=used_threshold,
        layout=layout,
        method=used_method,
        quality=quality,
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


def _pixel_contact(image, px, depth_map, method, threshold, invert, cleanup_area, source):
    """Contact, depth level codes (or None), the threshold, the method, the quality and the groove labels (or None)."""
    if depth_map:
        level = 1.0 if threshold is None else threshold
        ratios, contact = depth_ratios(image, DEPTH_STEP, level)
        return contact, np.rint(ratios / DEPTH_STEP).astype(np.uint8), float(level), "depth-map", float("nan"), None
    if threshold is not None:
        from .image import _unit_threshold

        threshold = _unit_threshold(threshold)
    found = segment(image.grey, method, threshold, image.opaque, cleanup_pixels(cleanup_area, px[0] * px[1]),
                    pixel_size=px, dotted=invert, source=source)
    return found.contact, None, found.threshold, found.method, found.quality, found.groove_labels


def _element_size(element_size):
    from .. import _checks

    size = _checks.positive_scalar("element_size", element_size, "m")
    return size, size


def _circumference(circumference, tire_size):
    from .. import _checks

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
