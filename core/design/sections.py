"""The sections of a design: every field declared once, with its unit, range, label, help and faces.

Each field's :func:`~core._settings.setting` is the one source of what the design
accepts, what the command line offers (``cli``), what the app shows (``app``,
``form``, soft bounds) and what the JSON Schema says (:mod:`core.design.schema`).
All values are SI. A tread field left ``None`` takes its value from the source:
the library pattern's metadata, or the pipeline's default for an uploaded image
(see :meth:`TreadDesign.resolved`).
"""

import dataclasses
import functools
import hashlib
import math
from dataclasses import dataclass
from pathlib import Path

from .. import paper
from .._settings import FrozenMapping, Section, encode, setting
from ..embedded import EmbeddedFile
from ..errors import TreadexError
from ..mechanics.hyperelastic import MODELS as RUBBER_MODELS
from ..mechanics.section import TreadSection
from ..response.belt import MODELS as BELT_MODELS
from ..response.belt import Belt
from ..road.halfspace import DEFAULT_POISSON
from ..road.pressure import DEFAULT_PERCENTILE, bedding_stiffness
from ..rolling.run import TreadCompound
from ..tread.cad.dxf import DRAWING_UNITS
from ..tread.cad.outlines import DEFAULT_LAYERS
from ..tread.geometry import CROP_MODES
from ..tread.grid import MAX_ELEMENT_SIZE, MIN_ELEMENT_SIZE
from ..tread.image import (
    MAX_IMAGE_LENGTH,
    MAX_IMAGE_WIDTH,
    MAX_RESOLUTION,
    MIN_IMAGE_LENGTH,
    MIN_IMAGE_WIDTH,
    MIN_RESOLUTION,
)
from ..tread.pipeline import MAX_CIRCUMFERENCE, MIN_CIRCUMFERENCE
from ..tread.rib_factor import LAW_NAMES
from ..tread.segmentation import CLEANUP_AREA
from ..tread.segmentation import METHODS as SEGMENTATION_METHODS
from ..units import KMH

#: Plausible ranges of the operating point (a physical bound, not a numerical one: beyond them an input is a
#: typing slip). Wheel load from 1 N to 1 MN (aircraft and mining tires carry some 0.3 MN) [N].
MIN_LOAD, MAX_LOAD = 1.0, 1e6
#: Rolling speed from 0.1 to 500 km/h [m/s].
MIN_SPEED, MAX_SPEED = 0.1 * KMH, 500 * KMH
#: Run length up to 1000 revolutions, 10 km or one hour.
MAX_REVOLUTIONS, MAX_DISTANCE, MAX_DURATION = 1000.0, 10e3, 3600.0
#: Upper frequency of interest up to 100 kHz (the paper's band is 2.5 kHz) [Hz].
MAX_FREQUENCY = 1e5
#: Largest random seed: the largest integer a JSON reader and a browser hold exactly (2**53 - 1).
MAX_SEED = 2**53 - 1

#: Road kinds and the parameters each one reads.
ROAD_KINDS = {
    "smooth": (),
    "sine": ("wavelength", "amplitude", "direction"),
    "random": ("mpd", "seed", "rolloff", "hurst"),
    "aggregate": ("mpd", "seed", "stone_size", "coverage"),
    "file": ("file", "file_spacing", "file_lateral_spacing", "file_unit"),
}
#: How the road heights become the texture pressure R (:mod:`core.road.pressure`, :mod:`core.road.halfspace`).
CONTACT_MODELS = ("winkler", "halfspace")
#: How the tread band's circumference is found.
BANDS = ("tire_size", "circumference", "image")
LONGITUDINAL_PROFILES = ("uniform", "parabolic", "power", "half-sine", "trapezoid")
LATERAL_PROFILES = ("flat", "crowned", "saddle")
UNIT_SYSTEMS = ("SI", "US")
#: Segmentation of an uploaded image that names none (a library pattern keeps its own, else otsu).
UPLOAD_METHOD = "auto"
#: Segmentation of an uploaded image in a project file that saved none: written before uploads defaulted to auto.
SAVED_UPLOAD_METHOD = "otsu"
_MM = 1e-3


@dataclass(frozen=True)
class TreadDesign(Section):
    """The tread: its source and how its image becomes T and IT (SI).

    A field left ``None`` takes the source's value (see :meth:`resolved`).
    """

    _name = "tread"

    pattern: str = setting("summer-4rib", kind=str, optional=True, doc="Library pattern name (None with an image).")
    image: EmbeddedFile = setting(None, kind="file", optional=True, doc="An uploaded tread image's bytes.")
    saved: EmbeddedFile = setting(None, kind="file", optional=True,
                                  doc="A saved TreadPattern (.npz from `treadex tread --out`): T and IT as they are.")
    width: float = setting(None, "m", low=MIN_IMAGE_WIDTH, high=MAX_IMAGE_WIDTH, optional=True,
                           soft=(50 * _MM, 400 * _MM),
                           step=1 * _MM, label="Image width", cli="width-mm", app="basic", shown=0.16,
                           doc="Lateral width of the image (default: the pattern's).")
    length: float = setting(None, "m", low=MIN_IMAGE_LENGTH, high=MAX_IMAGE_LENGTH, optional=True,
                            soft=(10 * _MM, 400 * _MM),
                            step=1 * _MM, label="Image length", cli="length-mm", app="basic", shown=0.03,
                            doc="Circumferential length of the image (default: the pattern's).")
    resolution: float = setting(None, "1/m", low=MIN_RESOLUTION, high=MAX_RESOLUTION, optional=True, cli="px-per-mm",
                                doc="Pixels per length, instead of width and length.")
    element_size: float = setting(1e-3, "m", low=MIN_ELEMENT_SIZE, high=MAX_ELEMENT_SIZE, soft=(0.5 * _MM, 4 * _MM),
                                  step=0.25 * _MM,
                                  cli="element-mm", app="basic",
                                  doc="Element size of the computation grid (the paper's discretisation).")
    method: str = setting(None, kind=str, choices=SEGMENTATION_METHODS, optional=True, label="Segmentation",
                          cli="method", app="basic", shown="otsu",
                          doc="Segmentation: otsu (one global threshold), local (flattened light, Sauvola), ridge "
                              "(dark groove lines, photographs) or auto (the best by quality); None: a library "
                              "pattern's own, else otsu; an uploaded image's default is auto.")
    threshold: float = setting(None, low=0.0, high=1.0, optional=True, step=0.01, cli="threshold", app="basic",
                               shown=0.5,
                               doc="Grey threshold in [0, 1] separating contact and groove (None: the method's own; "
                                   "local and ridge: of the flattened grey; a depth map: its contact level).")
    invert: bool = setting(None, kind=bool, optional=True, cli="invert", app="basic", shown=False,
                           doc="Dark pixels are contact (ink footprints).")
    depth_map: bool = setting(None, kind=bool, optional=True, cli="depth-map", app="basic", shown=False,
                              doc="Grey is rubber height over tread depth (1 contact, 0 groove floor).")
    cleanup_area: float = setting(CLEANUP_AREA, "m^2", low=0.0, high=1e-4, cli="cleanup-mm2",
                                  doc="Specks and holes up to this area are removed.")
    deskew: bool = setting(None, kind=bool, optional=True, cli="deskew", app="basic", shown=False,
                           doc="Turn the image to the rolling direction of its circumferential grooves first.")
    crop: str = setting(None, kind=str, choices=CROP_MODES, optional=True, cli="crop", app="basic", shown="none",
                        doc="auto: drop the background margins around the tread band (width and length are then "
                            "the band's); none.")
    strokes: tuple = setting((), kind="strokes",
                             doc="Brush corrections, in order: paint (contact) or erase (groove) strokes with a width "
                                 "[m] along points [along, across] [m] of the analysed image.")
    annotations: tuple = setting(None, kind="annotations", optional=True,
                                 doc="Rib-height ratios keyed by points [m] (None: the pattern's own).")
    band: str = setting(None, kind=str, choices=BANDS, optional=True, label="Band length from", app="advanced",
                        shown="tire_size",
                        doc="How the band circumference is found: tire_size, circumference, or image (the image "
                            "repeated, or the pitch sequence laid out at the image's pitch lengths).")
    tire_size: str = setting(None, kind=str, optional=True, app="advanced", shown="205/55R16",
                             doc="ISO metric tire size giving the circumference.")
    circumference: float = setting(None, "m", low=MIN_CIRCUMFERENCE, high=MAX_CIRCUMFERENCE, optional=True,
                                   soft=(0.5, 3.0), app="advanced",
                                   shown=1.985, doc="Tread band circumference.")
    pitch_sequence: str = setting(None, kind=str, optional=True, cli="pitch-sequence", app="advanced", shown="",
                                  doc="Pitch letters around the circumference, e.g. SMLLMS ('' repeats the image; an "
                                      "image needs a tire size or a circumference with it).")
    rib_factor_law: str = setting("paper", kind=str, choices=LAW_NAMES, cli="rib-law", app="advanced",
                                  doc="Law giving T of a non-contacting rib from its height ratio.")
    it_threshold: float = setting(0.5, low=0.0, high=1.0, low_open=True, step=0.05, label="IT threshold",
                                  cli="it-threshold", app="advanced",
                                  doc="Contact share of an element at which its IT is 1.")
    image_pitches: tuple = setting(None, "m", kind="lengths", optional=True,
                                   doc="Lengths of the pitches the image holds.")
    image_pitch_letters: str = setting(None, kind=str, optional=True, doc="Letters of the image's pitches.")
    drawing: EmbeddedFile = setting(None, kind="file", optional=True,
                                    doc="An uploaded CAD drawing's bytes (.dxf or .svg): its outlines by layer.")
    layers: FrozenMapping = setting(FrozenMapping(DEFAULT_LAYERS), kind="mapping", cli="layers",
                                    doc="Role of each layer of a drawing: contact, void (groove, sipe) or rib:R (a "
                                        "non-contacting rib of height ratio R); PITCH marks the pitch.")
    unit: str = setting(None, kind=str, choices=tuple(DRAWING_UNITS), optional=True, cli="unit",
                        doc="Unit of a drawing that states none (DXF without $INSUNITS, SVG without a physical size).")
    pitch_length: float = setting(None, "m", low=MIN_IMAGE_LENGTH, high=MAX_IMAGE_LENGTH, optional=True,
                                  cli="pitch-length-mm",
                                  doc="Length of the pitch a drawing holds, from its top (instead of a PITCH "
                                      "rectangle).")

    def __post_init__(self):
        if self.image is not None and self.method is None:  # a photograph needs more than one threshold
            object.__setattr__(self, "method", UPLOAD_METHOD)
        super().__post_init__()

    def _check(self):
        sources = [name for name in ("pattern", "image", "saved", "drawing") if getattr(self, name) is not None]
        if len(sources) != 1:
            raise TreadexError(f"tread: give one source (a library pattern, an image, a saved pattern or a drawing), "
                               f"got {' and '.join(sources) or 'none'}")
        from ..tread.cad.outlines import check_layers

        check_layers(self.layers)
        if self.pattern is not None:
            from ..tread.library import list_patterns

            names = list_patterns()
            if self.pattern not in names:
                raise TreadexError(f"tread.pattern: unknown library pattern {self.pattern!r}; "
                                   f"valid: {', '.join(names)}")
        if self.tire_size is not None and self.circumference is not None:
            raise TreadexError("tread: give the tire size or the circumference, not both")
        if self.resolution is not None and (self.width is not None or self.length is not None):
            raise TreadexError("tread.resolution: give either the pixels per metre or the image width/length")
        if self.tire_size is not None:
            from ..tread.pitch import tire_circumference

            tire_circumference(self.tire_size)  # refuses a bad size now, naming it

    @classmethod
    def from_image(cls, filename, data, **settings):
        """A tread from an uploaded image's bytes."""
        return cls(pattern=None, image=EmbeddedFile(filename, data), **settings)

    @classmethod
    def from_drawing(cls, filename, data, **settings):
        """A tread from a CAD drawing's bytes (.dxf or .svg)."""
        return cls(pattern=None, drawing=EmbeddedFile(filename, data), **settings)

    @classmethod
    def from_saved(cls, filename, data):
        """A tread from a saved :class:`~core.tread.pattern.TreadPattern` (``.npz``): its T and IT as they are."""
        return cls(pattern=None, saved=EmbeddedFile(filename, data))

    @property
    def name(self):
        """The tread's name: the pattern's, or the file's stem."""
        if self.pattern is not None:
            return self.pattern
        return (self.image or self.saved or self.drawing).stem

    def library_defaults(self):
        """The settings the library pattern supplies (SI), or {} for an image."""
        if self.pattern is None:
            return {}
        return _library_defaults(self.pattern)

    def resolved(self):
        """This tread with every source-supplied field filled in: what the pipeline runs.

        Examples
        --------
        >>> t = TreadDesign(pattern="variable-pitch").resolved()
        >>> round(t.width, 6), t.band, t.pitch_sequence[:6], len(t.image_pitches)
        (0.16, 'tire_size', 'SLSMSM', 3)
        """
        values = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        if self.saved is not None:
            return self  # T and IT are given: nothing to resolve
        defaults = self.library_defaults()
        scale_given = any(values[k] is not None for k in ("width", "length", "resolution"))
        for key, value in defaults.items():
            if key in ("width", "length") and scale_given:
                continue
            if key in ("tire_size", "circumference") and (values["tire_size"] is not None
                                                          or values["circumference"] is not None):
                continue
            if values.get(key) is None:
                values[key] = value
        for key, fallback in (("invert", False), ("depth_map", False), ("annotations", ()), ("pitch_sequence", ""),
                              ("image_pitch_letters", ""), ("method", "otsu"), ("deskew", False), ("crop", "none")):
            if values[key] is None:
                values[key] = fallback
        if values["band"] is None:
            values["band"] = ("tire_size" if values["tire_size"] is not None
                              else "circumference" if values["circumference"] is not None else "image")
        if values["band"] == "tire_size" and values["tire_size"] is None:
            raise TreadexError("tread.band: 'tire_size' needs a tire size")
        if values["band"] == "circumference" and values["circumference"] is None:
            raise TreadexError("tread.band: 'circumference' needs the circumference")
        if (values["width"] is None and values["length"] is None and values["resolution"] is None
                and self.drawing is None):  # a drawing has its own size
            raise TreadexError(f"tread: give the physical size of image {self.name!r} (width, length or resolution)")
        return dataclasses.replace(self, **{k: v for k, v in values.items()
                                            if k not in ("pattern", "image", "saved", "drawing")})

    def drawing_options(self):
        """Options of :func:`core.tread.cad.drawing.analyse_tread_drawing` (SI) for the resolved tread."""
        t = self.resolved()
        options = {"layers": dict(t.layers), "unit": t.unit, "pitch_length": t.pitch_length,
                   "element_size": t.element_size, "rib_factor_law": t.rib_factor_law, "it_threshold": t.it_threshold,
                   "name": self.name, "source": self.drawing.filename}
        if t.band == "tire_size":
            options["tire_size"] = t.tire_size
        elif t.band == "circumference":
            options["circumference"] = t.circumference
        if t.pitch_sequence.strip():
            options["pitch_sequence"] = t.pitch_sequence.strip()
        return options

    def pipeline_options(self):
        """Options of :func:`core.tread.pipeline.analyse_tread_image` (SI) for the resolved tread."""
        t = self.resolved()
        options = {
            "width": t.width, "length": t.length, "resolution": t.resolution, "element_size": t.element_size,
            "invert": t.invert, "depth_map": t.depth_map, "threshold": t.threshold, "cleanup_area": t.cleanup_area,
            "method": t.method, "deskew": t.deskew, "crop": t.crop, "strokes": t.strokes,
            "it_threshold": t.it_threshold, "rib_factor_law": t.rib_factor_law, "annotations": t.annotations,
            "name": self.name,
            "source": f"library:{self.pattern}" if self.pattern is not None else self.image.filename,
        }
        if t.band == "tire_size":
            options["tire_size"] = t.tire_size
        elif t.band == "circumference":
            options["circumference"] = t.circumference
        if t.pitch_sequence.strip():  # with the band "image": the sequence's pitches set the circumference
            options["pitch_sequence"] = t.pitch_sequence.strip()
        if t.image_pitches:
            options["image_pitches"] = list(t.image_pitches)
            options["image_pitch_letters"] = t.image_pitch_letters or None
        return options


@functools.lru_cache(maxsize=64)
def _library_defaults(name):
    from ..tread.library import pattern_metadata, pattern_options

    _, options = pattern_options(name)
    meta = pattern_metadata(name)
    defaults = {key: options[key] for key in ("width", "length", "invert", "threshold", "depth_map", "tire_size",
                                              "circumference", "pitch_sequence", "image_pitch_letters", "method",
                                              "deskew", "crop")
                if options.get(key) is not None}
    if options.get("image_pitches"):
        defaults["image_pitches"] = tuple(options["image_pitches"])
    defaults["annotations"] = tuple(options.get("annotations", ()))
    defaults["pitch_sequence"] = meta.get("pitch_sequence") or ""
    return defaults


@functools.lru_cache(maxsize=64)
def library_image_digest(name, _stamp=None):
    """SHA-256 of a library pattern's image (part of a design's key)."""
    from ..tread.library import pattern_metadata

    return hashlib.sha256(Path(pattern_metadata(name)["image_path"]).read_bytes()).hexdigest()


@dataclass(frozen=True)
class FootprintDesign(Section):
    """The global pressure distribution G: a parametric shape, or a measured pressure map (SI)."""

    _name = "footprint"
    # plausible sizes (beyond them an input is a typing slip): a contact patch from 10 mm to 1 m

    kind: str = setting("parametric", kind=str, choices=("parametric", "measured"), cli="kind", app="basic",
                        doc="Parametric footprint, or a measured pressure map (a CSV grid or an image).")
    length: float = setting(0.14, "m", low=10 * _MM, high=1.0, soft=(60 * _MM, 300 * _MM), step=1 * _MM,
                            label="Contact length", cli="length-mm", app="basic",
                            doc="Centre contact length L (or the length a measured map covers).")
    width: float = setting(0.14, "m", low=10 * _MM, high=1.0, soft=(60 * _MM, 300 * _MM), step=1 * _MM,
                           label="Contact width", cli="width-mm", app="basic",
                           doc="Contact width W, at most the tread width (or the width a measured map covers).")
    shoulder_ratio: float = setting(1.0, low=0.0, high=2.0, step=0.05, cli="shoulder-ratio", app="basic",
                                    doc="Shoulder-to-centre contact length (1 rectangle, < 1 rounded, 0 ellipse, "
                                        "> 1 butterfly).")
    shape_exponent: float = setting(2.0, low=1.0, high=50.0, soft=(1.0, 10.0), step=0.5, cli="shape-exponent",
                                    app="advanced",
                                    doc="Outline (Lamé) exponent m: 2 elliptic edges, large square corners.")
    profile: str = setting("parabolic", kind=str, choices=LONGITUDINAL_PROFILES, label="Longitudinal profile",
                           cli="profile", app="basic", doc="Longitudinal family of G.")
    exponent: float = setting(2.0, low=0.1, high=50.0, soft=(0.5, 10.0), step=0.1, cli="exponent", app="basic",
                              doc="Exponent n of 1 - |xi|^n of the power profile.")
    ramp: float = setting(0.2, low=0.0, high=1.0, low_open=True, step=0.01, cli="ramp", app="advanced",
                          doc="Edge ramp of the trapezoid profile as a share of the half length.")
    lateral: str = setting("flat", kind=str, choices=LATERAL_PROFILES, label="Lateral shape", cli="lateral",
                           app="basic", doc="Lateral shape of G: crowned = centre high, saddle = shoulders high.")
    lateral_strength: float = setting(0.0, low=0.0, high=1.0, step=0.05, cli="lateral-strength", app="basic",
                                      doc="Strength c of the lateral shape: the low side at 1 - c of the high side.")
    cop_shift: float = setting(0.0, low=-0.5, high=0.5, soft=(-0.1, 0.1), step=0.005, label="CoP shift",
                               cli="cop-shift", app="basic",
                               doc="Centre of pressure ahead of the patch centre, as a share of L.")
    map: EmbeddedFile = setting(None, kind="file", optional=True, doc="Measured pressure map (CSV grid or image).")
    map_invert: bool = setting(False, kind=bool, cli="invert", app="advanced",
                               doc="Measured image: dark is high pressure.")
    map_threshold: float = setting(0.0, low=0.0, soft=(0.0, 1.0), cli="threshold", app="advanced",
                                   doc="Measured map: values at or below are no contact.")

    def _check(self):
        if self.kind == "measured" and self.map is None:
            raise TreadexError("footprint: the measured kind needs a pressure map file")


@dataclass(frozen=True)
class RoadDesign(Section):
    """The road texture and how its heights become the texture pressure R (SI)."""

    _name = "road"

    kind: str = setting("random", kind=str, choices=tuple(ROAD_KINDS), cli="kind", app="basic",
                        doc="Road texture model, or a height file.")
    mpd: float = setting(0.8e-3, "m", low=0.0, low_open=True, high=0.05, soft=(0.1 * _MM, 3 * _MM), step=0.05 * _MM,
                         label="MPD", cli="mpd-mm", app="basic",
                         doc="Target mean profile depth (ISO 13473-1) of random and aggregate roads.")
    seed: int = setting(1, kind=int, low=0, high=MAX_SEED, soft=(0, 100), cli="seed", app="basic",
                        doc="Random seed (the road is reproducible from it).")
    wavelength: float = setting(10e-3, "m", low=0.0, low_open=True, high=10.0, soft=(2 * _MM, 100 * _MM),
                                step=0.5 * _MM, cli="wavelength-mm", app="basic",
                                doc="Wavelength of the sinusoidal road.")
    amplitude: float = setting(0.5e-3, "m", low=0.0, high=0.1, soft=(0.0, 3 * _MM), step=0.05 * _MM,
                               cli="amplitude-mm", app="basic", doc="Amplitude of the sinusoidal road.")
    direction: float = setting(0.0, "deg", low=-90.0, high=90.0, step=5.0, cli="direction-deg", app="advanced",
                               doc="Angle of the wave vector from the rolling direction (0: crests across the road).")
    stone_size: float = setting(10e-3, "m", low=0.0, low_open=True, high=0.2, soft=(1 * _MM, 50 * _MM),
                                step=0.5 * _MM, cli="stone-mm", app="advanced", doc="Largest aggregate stone size.")
    coverage: float = setting(0.7, low=0.0, high=0.99, low_open=True, step=0.01, cli="coverage", app="advanced",
                              doc="Aggregate covered share.")
    hurst: float = setting(0.8, low=0.0, high=1.0, low_open=True, step=0.05, cli="hurst", app="advanced",
                           doc="Random road Hurst exponent H.")
    rolloff: float = setting(20e-3, "m", low=0.0, low_open=True, high=10.0, soft=(5 * _MM, 100 * _MM),
                             label="Roll-off wavelength", cli="rolloff-mm", app="advanced",
                             doc="Random road roll-off wavelength.")
    file: EmbeddedFile = setting(None, kind="file", optional=True, doc="Road height file (.csv, .npy, .crg).")
    file_spacing: float = setting(None, "m", low=0.0, low_open=True, optional=True, soft=(0.1 * _MM, 10 * _MM),
                                  label="File spacing", cli="file-dx-mm", app="advanced", shown=1 * _MM,
                                  doc="Sample spacing along a road file without coordinates.")
    file_lateral_spacing: float = setting(None, "m", low=0.0, low_open=True, optional=True, cli="file-dy-mm",
                                          doc="Lateral sample spacing of such a file (default the spacing along).")
    file_unit: float = setting(1e-3, "m", low=0.0, low_open=True, high=1.0, cli="file-unit-mm",
                               doc="Length per height value of CSV/.npy files.")
    stiffness: float = setting(None, "Pa/m", low=0.0, high=1e15, optional=True, soft=(0.01e9, 5e9),
                               label="Bedding stiffness", cli="stiffness", cli_part="bedding", app="advanced",
                               shown=bedding_stiffness(paper.MODULUS, paper.TREAD_DEPTH),
                               doc="Winkler bedding stiffness k (None: E/h of the compound).")
    reference_percentile: float = setting(DEFAULT_PERCENTILE, "%", low=0.0, high=100.0, step=1.0,
                                          cli="reference-percentile", cli_part="bedding", app="advanced",
                                          doc="Percentile of the heights under the patch taken as the reference "
                                              "level h_ref.")
    contact: str = setting("winkler", kind=str, choices=CONTACT_MODELS, label="Contact model", cli="contact",
                           cli_part="contact", app="basic",
                           doc="How the heights become R: a Winkler bedding (R = k·max(h - h_ref, 0)), or an "
                               "elastic half-space solved with Tamaas (tens of seconds a revolution).")
    poisson: float = setting(DEFAULT_POISSON, low=0.0, high=0.5, low_open=True, high_open=True, step=0.01,
                             label="Poisson's ratio", cli="poisson", cli_part="contact", app="advanced",
                             doc="Half-space: Poisson's ratio of the tread rubber (E* = E/(1 - nu^2)).")
    contact_element_size: float = setting(None, "m", low=0.01 * _MM, high=50 * _MM, optional=True,
                                          soft=(0.1 * _MM, 2 * _MM), step=0.05 * _MM, label="Contact cell",
                                          cli="contact-element-mm", cli_part="contact", app="advanced",
                                          shown=0.5 * _MM,
                                          doc="Half-space: largest cell of the contact grid, at most the element "
                                              "size (None: the element size).")

    def _check(self):
        if self.kind == "file" and self.file is None:
            raise TreadexError("road: the file kind needs a road height file")

    def relevant(self):
        """The settings this road kind reads (a stage's cache key holds only these)."""
        return {name: encode(getattr(self, name), False) for name in ("kind", *ROAD_KINDS[self.kind])}

    def contact_settings(self):
        """The settings the contact model reads: ``{"contact": "winkler"}``, or the half-space's three.

        The Winkler bedding's own settings (stiffness, percentile) are keyed
        separately; Poisson's ratio and the contact grid count only for the half-space.

        Examples
        --------
        >>> RoadDesign().contact_settings()
        {'contact': 'winkler'}
        >>> RoadDesign(contact="halfspace").contact_settings()
        {'contact': 'halfspace', 'poisson': 0.49, 'contact_element_size': None}
        """
        if self.contact == "winkler":
            return {"contact": "winkler"}
        return {"contact": self.contact, "poisson": self.poisson, "contact_element_size": self.contact_element_size}


@dataclass(frozen=True)
class OperatingDesign(Section):
    """The operating point and the run length (SI)."""

    _name = "operating"

    load: float = setting(4000.0, "N", low=MIN_LOAD, high=MAX_LOAD, soft=(500.0, 12000.0), step=50.0,
                          cli="load-n", cli_us="load-lbf", app="basic", doc="Wheel load F_t.")
    speed: float = setting(80 * KMH, "m/s", low=MIN_SPEED, high=MAX_SPEED, soft=(10 * KMH, 200 * KMH), step=KMH,
                           cli="speed-kmh", cli_us="speed-mph", app="basic", doc="Rolling speed V.")
    revolutions: float = setting(1.0, low=0.0, low_open=True, high=MAX_REVOLUTIONS, optional=True, soft=(0.1, 3.0),
                                 step=0.05, app="basic",
                                 doc="Run length in wheel revolutions (a design given as a distance or a duration "
                                     "shows its revolutions).")
    distance: float = setting(None, "m", low=0.0, low_open=True, high=MAX_DISTANCE, optional=True, quantity="length",
                              doc="Run length as a distance.")
    duration: float = setting(None, "s", low=0.0, low_open=True, high=MAX_DURATION, optional=True,
                              doc="Run length as a duration.")
    start_row: int = setting(0, kind=int, low=0, cli="start-row", doc="Tread row at the leading edge at t = 0.")

    def _check(self):
        given = [n for n in ("revolutions", "distance", "duration") if getattr(self, n) is not None]
        if len(given) != 1:
            raise TreadexError(f"operating: give exactly one run length (revolutions, distance or duration), "
                               f"got {', '.join(given) or 'none'}")

    @property
    def run_length(self):
        """{name: value} of the one run length given."""
        return {n: getattr(self, n) for n in ("revolutions", "distance", "duration") if getattr(self, n) is not None}


@dataclass(frozen=True)
class AnalysisDesign(Section):
    """Zones, probes and the band of interest."""

    _name = "analysis"

    edge_band_fraction: float = setting(0.1, low=0.0, high=0.5, low_open=True, step=0.01, app="advanced",
                                        form="operating",
                                        doc="Depth of the leading/trailing zones as a share of the centre contact "
                                            "length.")
    lateral_bands: int = setting(6, kind=int, low=1, high=200, soft=(1, 40), app="advanced", form="operating",
                                 doc="Number of lateral band zones.")
    ribs: bool = setting(True, kind=bool, label="Rib zones", app="advanced", form="operating",
                         doc="One zone per rib between circumferential grooves.")
    probes: tuple = setting((), kind="probes", doc="Patch elements (row, column) whose force is followed.")
    upper_frequency: float = setting(None, "Hz", low=0.0, low_open=True, high=MAX_FREQUENCY, optional=True,
                                     soft=(500.0, 10000.0), step=100.0, label="Upper frequency", cli="fmax",
                                     app="advanced", form="operating", shown=paper.UPPER_FREQUENCY,
                                     doc="Upper frequency of interest; none: the paper's 2.5 kHz, not checked "
                                         "against the quasi-static limit C/(4h). The run warns when Nyquist lies "
                                         "below it, and when one set lies above C/(4h).")

    @property
    def top_frequency(self):
        """The upper frequency of interest in use [Hz]: the one set, else the paper's 2.5 kHz."""
        return paper.UPPER_FREQUENCY if self.upper_frequency is None else self.upper_frequency


@dataclass(frozen=True)
class MechanicsDesign(Section):
    """The FE tread section and the sampling of its static and dynamic analyses (SI)."""

    _name = "mechanics"
    # FE elements from 0.025 to 5 mm: a tread block is some 5-40 mm wide

    section: TreadSection = setting(TreadSection(rib_ratio=0.5), kind=TreadSection, doc="Geometry and compound.")
    element_size: float = setting(0.254e-3, "m", low=0.025 * _MM, high=5 * _MM, soft=(0.1 * _MM, 1.5 * _MM),
                                  step=0.01 * _MM, label="Static element size", app="advanced",
                                  doc="Element size of the static analyses.")
    steps: int = setting(paper.STEPS, kind=int, low=8, high=4096, soft=(8, 1024), app="advanced",
                         doc="Time steps N of the dynamic analysis.")
    upper_frequency: float = setting(paper.UPPER_FREQUENCY, "Hz", low=0.0, low_open=True, soft=(500.0, 5000.0),
                                     label="Upper frequency", app="advanced",
                                     doc="Upper frequency of interest f (Eq. 2-3).")
    model: str = setting("linear", kind=str, choices=("linear", "finite-strain"), label="Static model", app="basic",
                         doc="Static FE: linear with imposed contact, or finite strain pressed by a rigid road with "
                             "Coulomb friction.")
    friction: float = setting(None, low=0.0, optional=True, soft=(0.0, 2.0), step=0.05, label="Friction μ",
                              app="basic", shown=1.0,
                              doc="Coulomb coefficient of the finite-strain road contact; none: no slip.")
    compression: float = setting(0.10, low=0.0, high=0.5, low_open=True, high_open=True, soft=(0.01, 0.3), step=0.01,
                                 label="Compression", app="basic",
                                 doc="Road displacement of the finite-strain model over the tread height.")
    material: str = setting(RUBBER_MODELS[0], kind=str, choices=RUBBER_MODELS, label="Rubber energy", app="advanced",
                            doc="Strain energy of the finite-strain model's rubber.")
    mooney_rivlin_share: float = setting(0.0, low=0.0, high=1.0, high_open=True, soft=(0.0, 0.5), step=0.05,
                                         label="Mooney-Rivlin share", app="advanced",
                                         doc="C01/(C10 + C01) of the Mooney-Rivlin energy (neo-Hookean: unused).")

    def finite_strain_options(self):
        """The keyword arguments of :mod:`core.mechanics.finite_strain` that this design sets (μ = ∞: no slip)."""
        return {"compression": self.compression, "friction": math.inf if self.friction is None else self.friction,
                "model": self.material, "mooney_rivlin_share": self.mooney_rivlin_share}


@dataclass(frozen=True)
class CalculatorDesign(Section):
    """Inputs of the Eq. 1-3 calculator and the quarter-wave rod (SI)."""

    _name = "calculator"

    modulus: float = setting(paper.MODULUS, "Pa", low=0.0, low_open=True, soft=(0.5e6, 20e6), step=0.1e6,
                             app="basic", form="dynamics", doc="Young's modulus E of the compound (Eq. 1).")
    density: float = setting(paper.DENSITY, "kg/m^3", low=0.0, low_open=True, soft=(800.0, 2000.0), app="basic",
                             form="dynamics", doc="Mass density (weight density / g, Eq. 1).")
    upper_frequency: float = setting(paper.UPPER_FREQUENCY, "Hz", low=0.0, low_open=True, soft=(100.0, 10000.0),
                                     label="Upper frequency", app="basic", form="dynamics",
                                     doc="Upper frequency of interest f (Eq. 2).")
    steps: int = setting(paper.STEPS, kind=int, low=2, high=65536, soft=(16, 4096), app="basic", form="dynamics",
                         doc="Number of time steps N.")
    tread_height: float = setting(paper.TREAD_DEPTH, "m", low=0.0, low_open=True, soft=(2 * _MM, 20 * _MM),
                                  step=0.1 * _MM, app="basic", form="dynamics",
                                  doc="Tread height h of the quarter-wave rod.")
    modes: int = setting(3, kind=int, low=1, high=20, app="basic", form="dynamics", doc="Rod modes to list.")


_BELT = Belt()  # the belt's default parameters (core.response.belt): one place for them


@dataclass(frozen=True)
class BeltDesign(Section):
    """The treadless tire's belt (Kropp's tensioned orthotropic plate on a foundation, or a ring) and its outputs (SI).

    The radius and the width left ``None`` are the tread band's: circumference / 2π and
    the tread width. The default parameters are chosen (not published): see docs/response.md.
    """

    _name = "belt"

    model: str = setting("plate", kind=str, choices=BELT_MODELS, label="Belt model", app="basic",
                         doc="plate: Kropp's orthotropic plate (lateral modes sin(m·π·y/b)); ring: laterally uniform.")
    # physical bounds: a 5 cm radius and a 1 cm width are far below any tire's (and keep n/R finite)
    radius: float = setting(None, "m", low=0.05, high=5.0, optional=True, soft=(150 * _MM, 600 * _MM), step=1 * _MM,
                            label="Belt radius", cli="radius-mm", app="advanced", shown=0.3,
                            doc="Belt radius R (None: the tread band's circumference / 2π).")
    width: float = setting(None, "m", low=0.01, high=2.0, optional=True, soft=(80 * _MM, 400 * _MM), step=1 * _MM,
                           label="Belt width", cli="width-mm", app="advanced", shown=0.16,
                           doc="Belt width b, simply supported edges (None: the tread width).")
    mass_per_area: float = setting(_BELT.mass_per_area, "kg/m^2", low=0.0, low_open=True, high=1e3, soft=(2.0, 40.0),
                                   cli="mass-per-area", app="advanced", doc="Mass per area m''.")
    bending_x: float = setting(_BELT.bending_x, "N m", low=0.0, high=1e6, soft=(0.0, 50.0),
                               label="Bending stiffness B_x", cli="bending-x", app="advanced",
                               doc="Circumferential bending stiffness B_x.")
    bending_y: float = setting(_BELT.bending_y, "N m", low=0.0, high=1e6, soft=(0.0, 50.0),
                               label="Bending stiffness B_y", cli="bending-y", app="advanced",
                               doc="Lateral bending stiffness B_y.")
    bending_xy: float = setting(_BELT.bending_xy, "N m", low=0.0, high=1e6, soft=(0.0, 50.0),
                                label="Bending stiffness B_xy", cli="bending-xy", app="advanced",
                                doc="Twisting bending stiffness B_xy.")
    tension_x: float = setting(_BELT.tension_x, "N/m", low=0.0, high=1e8, soft=(0.0, 1e5), label="Tension T_x",
                               cli="tension-x", app="advanced",
                               doc="Circumferential tension T_x from the inflation pressure.")
    tension_y: float = setting(_BELT.tension_y, "N/m", low=0.0, high=1e8, soft=(0.0, 1e5), label="Tension T_y",
                               cli="tension-y", app="advanced", doc="Lateral tension T_y from the inflation pressure.")
    foundation: float = setting(_BELT.foundation, "N/m^3", low=0.0, high=1e12, soft=(0.0, 1e7), label="Foundation s",
                                cli="foundation", app="advanced",
                                doc="Foundation stiffness per area s (sidewalls and air).")
    loss_factor: float = setting(_BELT.loss_factor, low=0.0, low_open=True, high=2.0, soft=(0.01, 0.5), step=0.01,
                                 label="Loss factor η", cli="loss-factor", app="basic",
                                 doc="Loss factor η of the belt (at the reference frequency).")
    loss_exponent: float = setting(_BELT.loss_exponent, low=-1.0, high=1.0, step=0.05, cli="loss-exponent",
                                   app="advanced", doc="η(f) = η·(f / f_ref)^exponent; 0: a constant η.")
    loss_reference_frequency: float = setting(_BELT.loss_reference_frequency, "Hz", low=0.0, low_open=True, high=1e5,
                                              soft=(10.0, 2000.0), label="Loss reference frequency",
                                              cli="loss-reference-hz", app="advanced",
                                              doc="Reference frequency f_ref of the loss law.")
    upper_frequency: float = setting(2000.0, "Hz", low=20.0, high=20e3, soft=(200.0, 5000.0),
                                     label="Response upper frequency", cli="fmax", app="advanced",
                                     doc="Upper frequency of the response's outputs "
                                         "(the top 1/3-octave band's centre).")
    mode_cutoff: float = setting(4000.0, "Hz", low=20.0, high=1e5, soft=(500.0, 10000.0),
                                 label="Mode cutoff", cli="mode-cutoff", app="advanced",
                                 doc="Modes with a natural frequency up to this are summed (at least the upper "
                                     "frequency).")
    max_circumferential_order: int = setting(2000, kind=int, low=1, high=2000, doc="Largest circumferential order n.")
    max_lateral_order: int = setting(400, kind=int, low=1, high=400, doc="Largest lateral order m of the plate.")
    point_lateral: float = setting(0.0, "m", low=-1.0, high=1.0, soft=(-80 * _MM, 80 * _MM), step=1 * _MM,
                                   label="Output points, lateral", cli="point-lateral-mm", app="advanced",
                                   doc="Lateral position of the output points from the centre line.")
    radiation_length: float = setting(0.3, "m", low=0.0, low_open=True, high=10.0, soft=(50 * _MM, 1000 * _MM),
                                      label="Radiating arc", cli="radiation-length-mm", app="advanced",
                                      doc="Arc of the belt, centred on the patch, whose velocity radiates (the proxy).")
    radiation_efficiency: float = setting(1.0, low=0.0, low_open=True, high=10.0, step=0.05,
                                          label="Radiation efficiency σ", cli="radiation-efficiency", app="advanced",
                                          doc="Radiation efficiency σ of the proxy.")
    horn_gain_db: float = setting(0.0, "dB", low=0.0, high=40.0, step=0.5, label="Horn gain", cli="horn-gain-db",
                                  app="advanced", doc="Horn-effect gain of the radiated power.")
    rotation: bool = setting(False, kind=bool, label="Rotating belt", cli="rotation", app="basic",
                             doc="The belt's material moves through the patch: its waves are Doppler-shifted by ±n·V/R "
                                 "(kinematics only; False: the belt stands still).")
    calibration: str = setting(None, kind=str, optional=True,
                               doc="What the belt's parameters were fitted to, with the fit's RMS error (written by "
                                   "treadex response fit and the app's Apply); None: chosen, not fitted.")

    def _check(self):
        if self.mode_cutoff < self.upper_frequency:
            raise TreadexError(f"belt.mode_cutoff: must be at least the upper frequency "
                               f"({self.upper_frequency:g} Hz), got {self.mode_cutoff!r} Hz")

    def parameters(self, circumference, tread_width):
        """The :class:`~core.response.belt.Belt` of this design on a tread band of ``circumference`` and
        ``tread_width`` [m]."""
        return Belt(model=self.model, radius=self.radius if self.radius is not None else circumference / (2 * math.pi),
                    width=self.width if self.width is not None else tread_width, mass_per_area=self.mass_per_area,
                    bending_x=self.bending_x, bending_y=self.bending_y, bending_xy=self.bending_xy,
                    tension_x=self.tension_x, tension_y=self.tension_y, foundation=self.foundation,
                    loss_factor=self.loss_factor, loss_exponent=self.loss_exponent,
                    loss_reference_frequency=self.loss_reference_frequency)



#: The sections of a design, in the order of the pipeline (and of the app's forms).
SECTIONS = {
    "tread": TreadDesign,
    "footprint": FootprintDesign,
    "road": RoadDesign,
    "operating": OperatingDesign,
    "compound": TreadCompound,
    "analysis": AnalysisDesign,
    "mechanics": MechanicsDesign,
    "calculator": CalculatorDesign,
    "belt": BeltDesign,
}
