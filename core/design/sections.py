"""The design: one immutable, serialisable description of everything that determines a result.

A :class:`Design` holds, in SI, the tread source (a library pattern, or image bytes
with their SHA-256) with its segmentation, annotations and pitch layout; the
footprint (parametric, or a measured map's bytes); the road (a generator with its
parameters and seed, or a height file's bytes) and how its heights become the
texture pressure R (a Winkler bedding or an elastic half-space); the operating
point; the compound; the analysis options; the tread section of the FE mechanics; and
the belt that the excitation drives (:mod:`core.response`, read by :func:`core.simulation.respond`).
:func:`core.simulation.simulate` is the one path from a design to its result, so the
same design gives the same numbers in the app, the command line, the report and scripts.

``Design.to_json()`` / ``Design.from_json()`` *is* the ``.treadex.json`` project
format (version 2; version 1 files, written by the app before designs existed,
are read too). ``design.replace("road.seed", 3)`` takes dotted field paths and
``design.key`` is a SHA-256 of the canonical JSON and the input files' bytes.

A tread field left ``None`` takes its value from the source: the library
pattern's metadata, or the pipeline's default for an uploaded image (see
:meth:`TreadDesign.resolved`).

Examples
--------
>>> d = Design().replace("road.seed", 3)
>>> d.road.seed, d.operating.load
(3, 4000.0)
>>> Design.from_json(d.to_json()) == d
True
>>> Design.from_json(d.to_json()).key == d.key
True
"""

import dataclasses
import functools
import hashlib
import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from . import paper
from ._settings import Section, canonical_digest, dataclass_from_dict, encode, setting
from .embedded import EmbeddedFile
from .errors import TreadexError, describe
from .jsonfile import parse_json
from .mechanics.section import TreadSection
from .response.belt import MODELS as BELT_MODELS, Belt
from .road.halfspace import DEFAULT_POISSON
from .road.pressure import DEFAULT_PERCENTILE
from .rolling.run import TreadCompound
from .tread.image import CLEANUP_AREA
from .tread.geometry import CROP_MODES
from .tread.segmentation import METHODS as SEGMENTATION_METHODS
from .tread.rib_factor import LAW_NAMES
from .units import KMH

#: ``format`` tag of project files.
FORMAT = "treadex-project"
#: Version of the project format this treadex writes (it reads 1 and 2).
VERSION = 2
#: Largest project file read [bytes] (embedded files included).
MAX_PROJECT_BYTES = 64 * 1024 * 1024
#: Deepest nesting of JSON objects and lists a project file may have.
MAX_NESTING = 12
#: Plausible ranges of the operating point (a physical bound, not a numerical one: beyond them an input is a
#: typing slip). Wheel load from 1 N to 1 MN (aircraft and mining tires carry some 0.3 MN) [N].
MIN_LOAD, MAX_LOAD = 1.0, 1e6
#: Rolling speed from 0.1 to 500 km/h [m/s].
MIN_SPEED, MAX_SPEED = 0.1 * KMH, 500 * KMH
#: Run length up to 1000 revolutions, 10 km or one hour.
MAX_REVOLUTIONS, MAX_DISTANCE, MAX_DURATION = 1000.0, 10e3, 3600.0
#: Upper frequency of interest up to 100 kHz (the paper's band is 2.5 kHz) [Hz].
MAX_FREQUENCY = 1e5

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


# --------------------------------------------------------------------------- sections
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
    width: float = setting(None, "m", low=0.0, low_open=True, optional=True, doc="Lateral width of the image.")
    length: float = setting(None, "m", low=0.0, low_open=True, optional=True,
                            doc="Circumferential length of the image.")
    resolution: float = setting(None, "1/m", low=0.0, low_open=True, optional=True,
                                doc="Pixels per metre, instead of width and length.")
    element_size: float = setting(1e-3, "m", low=0.0, low_open=True, doc="Element size of the computation grid.")
    method: str = setting(None, kind=str, choices=SEGMENTATION_METHODS, optional=True,
                          doc="Segmentation: otsu (one global threshold), local (flattened light, Sauvola), ridge "
                              "(dark groove lines, photographs) or auto (the best by quality); None: the pattern's, "
                              "else otsu.")
    threshold: float = setting(None, low=0.0, high=1.0, optional=True,
                               doc="Grey threshold in [0, 1] (None: the method's own; local and ridge: of the "
                                   "flattened grey; a depth map: its contact level).")
    invert: bool = setting(None, kind=bool, optional=True, doc="Dark pixels are contact.")
    depth_map: bool = setting(None, kind=bool, optional=True, doc="Grey is rubber height over tread depth.")
    cleanup_area: float = setting(CLEANUP_AREA, "m^2", low=0.0, doc="Specks and holes up to this area are removed.")
    deskew: bool = setting(None, kind=bool, optional=True,
                           doc="Turn the image to the rolling direction of its circumferential grooves first.")
    crop: str = setting(None, kind=str, choices=CROP_MODES, optional=True,
                        doc="auto: drop the background margins around the tread band (width and length are then "
                            "the band's); none.")
    strokes: tuple = setting((), kind="strokes",
                             doc="Brush corrections, in order: paint (contact) or erase (groove) strokes with a width "
                                 "[m] along points [along, across] [m] of the analysed image.")
    it_threshold: float = setting(0.5, low=0.0, high=1.0, low_open=True, doc="Contact fraction at which IT = 1.")
    rib_factor_law: str = setting("paper", kind=str, choices=LAW_NAMES, doc="Law giving T of a non-contacting rib.")
    annotations: tuple = setting(None, kind="annotations", optional=True,
                                 doc="Rib-height ratios keyed by points [m] (None: the pattern's own).")
    band: str = setting(None, kind=str, choices=BANDS, optional=True,
                        doc="How the band circumference is found: tire_size, circumference, or image (the image "
                            "repeated, or the pitch sequence laid out at the image's pitch lengths).")
    tire_size: str = setting(None, kind=str, optional=True, doc="ISO metric tire size giving the circumference.")
    circumference: float = setting(None, "m", low=0.0, low_open=True, optional=True, doc="Band circumference.")
    pitch_sequence: str = setting(None, kind=str, optional=True,
                                  doc="Pitch letters around the circumference ('' repeats the image).")
    image_pitches: tuple = setting(None, "m", kind="lengths", optional=True,
                                   doc="Lengths of the pitches the image holds.")
    image_pitch_letters: str = setting(None, kind=str, optional=True, doc="Letters of the image's pitches.")

    def _check(self):
        sources = [name for name in ("pattern", "image", "saved") if getattr(self, name) is not None]
        if len(sources) != 1:
            raise TreadexError(f"tread: give one source (a library pattern, an image or a saved pattern), "
                               f"got {' and '.join(sources) or 'none'}")
        if self.pattern is not None:
            from .tread.library import list_patterns

            names = list_patterns()
            if self.pattern not in names:
                raise TreadexError(f"tread.pattern: unknown library pattern {self.pattern!r}; valid: {', '.join(names)}")
        if self.tire_size is not None and self.circumference is not None:
            raise TreadexError("tread: give the tire size or the circumference, not both")
        if self.resolution is not None and (self.width is not None or self.length is not None):
            raise TreadexError("tread.resolution: give either the pixels per metre or the image width/length")
        if self.tire_size is not None:
            from .tread.pitch import tire_circumference

            tire_circumference(self.tire_size)  # refuses a bad size now, naming it

    def to_dict(self, embed=True):
        """The section's JSON values; the segmentation fields that came after version 2's first files are left out
        at their defaults, so the projects and design keys written before them stay as they were."""
        out = super().to_dict(embed)
        for name in ("method", "deskew", "crop"):
            if out[name] is None:
                del out[name]
        if not out["strokes"]:
            del out["strokes"]
        return out

    @classmethod
    def from_image(cls, filename, data, **settings):
        """A tread from an uploaded image's bytes."""
        return cls(pattern=None, image=EmbeddedFile(filename, data), **settings)

    @classmethod
    def from_saved(cls, filename, data):
        """A tread from a saved :class:`~core.tread.pattern.TreadPattern` (``.npz``): its T and IT as they are."""
        return cls(pattern=None, saved=EmbeddedFile(filename, data))

    @property
    def name(self):
        """The tread's name: the pattern's, or the file's stem."""
        if self.pattern is not None:
            return self.pattern
        return (self.image or self.saved).stem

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
        if values["width"] is None and values["length"] is None and values["resolution"] is None:
            raise TreadexError(f"tread: give the physical size of image {self.name!r} (width, length or resolution)")
        return dataclasses.replace(self, **{k: v for k, v in values.items() if k not in ("pattern", "image", "saved")})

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
    from .tread.library import pattern_metadata, pattern_options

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
    from .tread.library import pattern_metadata

    return hashlib.sha256(Path(pattern_metadata(name)["image_path"]).read_bytes()).hexdigest()


@dataclass(frozen=True)
class FootprintDesign(Section):
    """The global pressure distribution G: a parametric shape, or a measured pressure map (SI)."""

    _name = "footprint"

    kind: str = setting("parametric", kind=str, choices=("parametric", "measured"), doc="Parametric or measured G.")
    length: float = setting(0.14, "m", low=0.0, low_open=True,
                            doc="Centre contact length L (or the length a measured map covers).")
    width: float = setting(0.14, "m", low=0.0, low_open=True, doc="Contact width W (at most the tread width).")
    shoulder_ratio: float = setting(1.0, low=0.0, high=2.0, doc="Shoulder-to-centre contact length.")
    shape_exponent: float = setting(2.0, low=1.0, high=50.0, doc="Outline (Lamé) exponent.")
    profile: str = setting("parabolic", kind=str, choices=LONGITUDINAL_PROFILES, doc="Longitudinal family of G.")
    exponent: float = setting(2.0, low=0.1, high=50.0, doc="Exponent n of the power profile.")
    ramp: float = setting(0.2, low=0.0, high=1.0, low_open=True, doc="Trapezoid edge ramp (share of half length).")
    lateral: str = setting("flat", kind=str, choices=LATERAL_PROFILES, doc="Lateral shape of G.")
    lateral_strength: float = setting(0.0, low=0.0, high=1.0, doc="Strength of the lateral shape.")
    cop_shift: float = setting(0.0, low=-0.5, high=0.5, doc="Centre of pressure ahead of the centre, share of L.")
    map: EmbeddedFile = setting(None, kind="file", optional=True, doc="Measured pressure map (CSV grid or image).")
    map_invert: bool = setting(False, kind=bool, doc="Measured image: dark is high pressure.")
    map_threshold: float = setting(0.0, low=0.0, doc="Measured map: values at or below are no contact.")

    def _check(self):
        if self.kind == "measured" and self.map is None:
            raise TreadexError("footprint: the measured kind needs a pressure map file")


@dataclass(frozen=True)
class RoadDesign(Section):
    """The road texture and how its heights become the texture pressure R (SI)."""

    _name = "road"

    kind: str = setting("random", kind=str, choices=tuple(ROAD_KINDS), doc="Road texture model, or a height file.")
    mpd: float = setting(0.8e-3, "m", low=0.0, low_open=True, high=0.05,
                         doc="Target mean profile depth (ISO 13473-1).")
    seed: int = setting(1, kind=int, low=0, high=2**63 - 1, doc="Random seed (the road is reproducible from it).")
    wavelength: float = setting(10e-3, "m", low=0.0, low_open=True, high=10.0,
                                doc="Wavelength of the sinusoidal road.")
    amplitude: float = setting(0.5e-3, "m", low=0.0, high=0.1, doc="Amplitude of the sinusoidal road.")
    direction: float = setting(0.0, "deg", low=-90.0, high=90.0, doc="Wave-vector angle from the rolling direction.")
    stone_size: float = setting(10e-3, "m", low=0.0, low_open=True, high=0.2, doc="Largest aggregate stone size.")
    coverage: float = setting(0.7, low=0.0, high=0.99, low_open=True, doc="Aggregate covered share.")
    hurst: float = setting(0.8, low=0.0, high=1.0, low_open=True, doc="Random road Hurst exponent.")
    rolloff: float = setting(20e-3, "m", low=0.0, low_open=True, high=10.0, doc="Random road roll-off wavelength.")
    file: EmbeddedFile = setting(None, kind="file", optional=True, doc="Road height file (.csv, .npy, .crg).")
    file_spacing: float = setting(None, "m", low=0.0, low_open=True, optional=True,
                                  doc="Sample spacing along a file without coordinates.")
    file_lateral_spacing: float = setting(None, "m", low=0.0, low_open=True, optional=True,
                                          doc="Lateral sample spacing of such a file (default the spacing along).")
    file_unit: float = setting(1e-3, "m", low=0.0, low_open=True, high=1.0,
                               doc="Metres per height value of CSV/.npy files.")
    stiffness: float = setting(None, "Pa/m", low=0.0, high=1e15, optional=True,
                               doc="Winkler bedding stiffness k (None: E/h of the compound).")
    reference_percentile: float = setting(DEFAULT_PERCENTILE, "%", low=0.0, high=100.0,
                                          doc="Percentile of the heights under the patch taken as h_ref.")
    contact: str = setting("winkler", kind=str, choices=CONTACT_MODELS,
                           doc="How the heights become R: a Winkler bedding, or an elastic half-space (Tamaas).")
    poisson: float = setting(DEFAULT_POISSON, low=0.0, high=0.5, low_open=True, high_open=True,
                             doc="Half-space: Poisson's ratio of the tread rubber (E* = E/(1 - nu^2)).")
    contact_element_size: float = setting(None, "m", low=0.0, low_open=True, high=0.05, optional=True,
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

    load: float = setting(4000.0, "N", low=MIN_LOAD, high=MAX_LOAD, doc="Wheel load F_t.")
    speed: float = setting(80 * KMH, "m/s", low=MIN_SPEED, high=MAX_SPEED, doc="Rolling speed V.")
    revolutions: float = setting(1.0, low=0.0, low_open=True, high=MAX_REVOLUTIONS, optional=True,
                                 doc="Run length in wheel revolutions.")
    distance: float = setting(None, "m", low=0.0, low_open=True, high=MAX_DISTANCE, optional=True,
                              doc="Run length as a distance.")
    duration: float = setting(None, "s", low=0.0, low_open=True, high=MAX_DURATION, optional=True,
                              doc="Run length as a duration.")
    start_row: int = setting(0, kind=int, low=0, doc="Tread row at the leading edge at t = 0.")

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

    edge_band_fraction: float = setting(0.1, low=0.0, high=0.5, low_open=True,
                                        doc="Depth of the leading/trailing zones, share of the centre length.")
    lateral_bands: int = setting(6, kind=int, low=1, high=200, doc="Number of lateral band zones.")
    ribs: bool = setting(True, kind=bool, doc="One zone per rib between circumferential grooves.")
    probes: tuple = setting((), kind="probes", doc="Patch elements (row, column) whose force is followed.")
    upper_frequency: float = setting(paper.UPPER_FREQUENCY, "Hz", low=0.0, low_open=True, high=MAX_FREQUENCY,
                                     doc="Upper frequency of interest (Nyquist and quasi-static checks).")


@dataclass(frozen=True)
class MechanicsDesign(Section):
    """The FE tread section and the sampling of its static and dynamic analyses (SI)."""

    _name = "mechanics"

    section: TreadSection = setting(TreadSection(rib_ratio=0.5), kind=TreadSection, doc="Geometry and compound.")
    element_size: float = setting(0.254e-3, "m", low=0.0, low_open=True, doc="Element size of the static analyses.")
    steps: int = setting(paper.STEPS, kind=int, low=8, high=4096, doc="Time steps N of the dynamic analysis.")
    upper_frequency: float = setting(paper.UPPER_FREQUENCY, "Hz", low=0.0, low_open=True,
                                     doc="Upper frequency of interest f (Eq. 2-3).")


@dataclass(frozen=True)
class CalculatorDesign(Section):
    """Inputs of the Eq. 1-3 calculator and the quarter-wave rod (SI)."""

    _name = "calculator"

    modulus: float = setting(paper.MODULUS, "Pa", low=0.0, low_open=True, doc="Young's modulus E (Eq. 1).")
    density: float = setting(paper.DENSITY, "kg/m^3", low=0.0, low_open=True, doc="Mass density (Eq. 1).")
    upper_frequency: float = setting(paper.UPPER_FREQUENCY, "Hz", low=0.0, low_open=True,
                                     doc="Upper frequency of interest f (Eq. 2).")
    steps: int = setting(paper.STEPS, kind=int, low=2, high=65536, doc="Number of time steps N.")
    tread_height: float = setting(paper.TREAD_DEPTH, "m", low=0.0, low_open=True,
                                  doc="Tread height h of the quarter-wave rod.")
    modes: int = setting(3, kind=int, low=1, high=20, doc="Rod modes to list.")


_BELT = Belt()  # the belt's default parameters (core.response.belt): one place for them


@dataclass(frozen=True)
class BeltDesign(Section):
    """The treadless tire's belt (Kropp's tensioned orthotropic plate on a foundation, or the ring) and its outputs (SI).

    The radius and the width left ``None`` are the tread band's: circumference / 2π and
    the tread width. The default parameters are chosen (not published): see docs/response.md.
    """

    _name = "belt"

    model: str = setting("plate", kind=str, choices=BELT_MODELS,
                         doc="plate (lateral modes sin(m·π·y/b)) or ring (laterally uniform).")
    # physical bounds: a 5 cm radius and a 1 cm width are far below any tire's (and keep n/R finite)
    radius: float = setting(None, "m", low=0.05, high=5.0, optional=True,
                            doc="Belt radius R (None: the tread band's circumference / 2π).")
    width: float = setting(None, "m", low=0.01, high=2.0, optional=True,
                           doc="Belt width b, simply supported edges (None: the tread width).")
    mass_per_area: float = setting(_BELT.mass_per_area, "kg/m^2", low=0.0, low_open=True, high=1e3,
                                   doc="Mass per area m''.")
    bending_x: float = setting(_BELT.bending_x, "N m", low=0.0, high=1e6, doc="Circumferential bending stiffness B_x.")
    bending_y: float = setting(_BELT.bending_y, "N m", low=0.0, high=1e6, doc="Lateral bending stiffness B_y.")
    bending_xy: float = setting(_BELT.bending_xy, "N m", low=0.0, high=1e6, doc="Twisting bending stiffness B_xy.")
    tension_x: float = setting(_BELT.tension_x, "N/m", low=0.0, high=1e8, doc="Circumferential tension T_x.")
    tension_y: float = setting(_BELT.tension_y, "N/m", low=0.0, high=1e8, doc="Lateral tension T_y.")
    foundation: float = setting(_BELT.foundation, "N/m^3", low=0.0, high=1e12,
                                doc="Foundation stiffness per area s (sidewalls and air).")
    loss_factor: float = setting(_BELT.loss_factor, low=0.0, low_open=True, high=2.0,
                                 doc="Loss factor η (at the reference frequency).")
    loss_exponent: float = setting(_BELT.loss_exponent, low=-1.0, high=1.0,
                                   doc="η(f) = η·(f / f_ref)^exponent; 0: constant.")
    loss_reference_frequency: float = setting(_BELT.loss_reference_frequency, "Hz", low=0.0, low_open=True, high=1e5,
                                              doc="Reference frequency f_ref of the loss law.")
    upper_frequency: float = setting(2000.0, "Hz", low=20.0, high=20e3,
                                     doc="Upper frequency of the response's outputs (the top 1/3-octave band's centre).")
    mode_cutoff: float = setting(4000.0, "Hz", low=0.0, low_open=True, high=1e5,
                                 doc="Modes with a natural frequency up to this are summed (at least the upper frequency).")
    max_circumferential_order: int = setting(2000, kind=int, low=1, high=2000, doc="Largest circumferential order n.")
    max_lateral_order: int = setting(400, kind=int, low=1, high=400, doc="Largest lateral order m of the plate.")
    point_lateral: float = setting(0.0, "m", low=-1.0, high=1.0,
                                   doc="Lateral position of the output points from the centre line.")
    radiation_length: float = setting(0.3, "m", low=0.0, low_open=True, high=10.0,
                                      doc="Arc of the belt, centred on the patch, whose velocity radiates (proxy).")
    radiation_efficiency: float = setting(1.0, low=0.0, low_open=True, high=10.0, doc="Radiation efficiency σ.")
    horn_gain_db: float = setting(0.0, "dB", low=0.0, high=40.0, doc="Horn-effect gain of the radiated power.")
    rotation: bool = setting(False, kind=bool,
                             doc="The belt's material moves through the patch: its waves are Doppler-shifted by ±n·V/R "
                                 "(kinematics only; False: the belt stands still).")

    def _check(self):
        if self.mode_cutoff < self.upper_frequency:
            raise TreadexError(f"belt.mode_cutoff: must be at least the upper frequency "
                               f"({self.upper_frequency:g} Hz), got {self.mode_cutoff!r} Hz")

    def parameters(self, circumference, tread_width):
        """The :class:`~core.response.belt.Belt` of this design on a tread band of ``circumference`` and ``tread_width`` [m]."""
        import math

        return Belt(model=self.model, radius=self.radius if self.radius is not None else circumference / (2 * math.pi),
                    width=self.width if self.width is not None else tread_width, mass_per_area=self.mass_per_area,
                    bending_x=self.bending_x, bending_y=self.bending_y, bending_xy=self.bending_xy,
                    tension_x=self.tension_x, tension_y=self.tension_y, foundation=self.foundation,
                    loss_factor=self.loss_factor, loss_exponent=self.loss_exponent,
                    loss_reference_frequency=self.loss_reference_frequency)


_SECTIONS = {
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


# --------------------------------------------------------------------------- the design
@dataclass(frozen=True)
class Design:
    """Everything that determines a result, in SI; immutable and serialisable.

    Attributes
    ----------
    tread, footprint, road, operating, compound, analysis, mechanics, calculator, belt
        The sections (see each class). ``compound`` is a
        :class:`core.rolling.run.TreadCompound`; ``mechanics.section`` a
        :class:`core.mechanics.section.TreadSection`.
    units : str
        "SI" or "US": how the app and reports show the values. Presentation only:
        it is not part of :attr:`key`.
    """

    tread: TreadDesign = field(default_factory=TreadDesign)
    footprint: FootprintDesign = field(default_factory=FootprintDesign)
    road: RoadDesign = field(default_factory=RoadDesign)
    operating: OperatingDesign = field(default_factory=OperatingDesign)
    compound: TreadCompound = field(default_factory=TreadCompound)
    analysis: AnalysisDesign = field(default_factory=AnalysisDesign)
    mechanics: MechanicsDesign = field(default_factory=MechanicsDesign)
    calculator: CalculatorDesign = field(default_factory=CalculatorDesign)
    belt: BeltDesign = field(default_factory=BeltDesign)
    units: str = "SI"

    def __post_init__(self):
        for name, cls in _SECTIONS.items():
            if not isinstance(getattr(self, name), cls):
                raise TreadexError(f"{name}: expected a {cls.__name__}, got {describe(getattr(self, name))}")
        if self.units not in UNIT_SYSTEMS:
            raise TreadexError(f"units: expected 'SI' or 'US', got {describe(self.units)}")

    # ---------------------------------------------------------------- JSON
    def to_dict(self, embed=True):
        """The design as plain JSON values (files as base64 records, or name and SHA-256 only)."""
        body = {"format": FORMAT, "version": VERSION, "units": self.units}
        for name in _SECTIONS:
            body[name] = encode(getattr(self, name), embed)
        if self.belt == BeltDesign():  # the belt came after version 2's first files: a default one is left out,
            del body["belt"]           # so those files and their design keys stay as they were
        return body

    def to_json(self, indent=1):
        """The ``.treadex.json`` text of this design (version 2)."""
        return json.dumps(self.to_dict(), indent=indent, allow_nan=False)

    @classmethod
    def from_json(cls, text, source="project"):
        """Parse and check a project file's text (version 1 or 2).

        Raises
        ------
        TreadexError
            With one line naming the bad part: invalid JSON, another format or
            version, too deep a nesting, an unknown section or setting, a value of
            the wrong type or outside its range, or an embedded file that fails
            its SHA-256 check.
        """
        if not isinstance(text, (str, bytes, bytearray)):
            raise TreadexError(f"{source}: expected the text of a project file, got {describe(text)}")
        if len(text) > MAX_PROJECT_BYTES:
            raise TreadexError(f"{source}: larger than {MAX_PROJECT_BYTES // 2**20} MB")
        data = parse_json(text, source, MAX_NESTING, kind="JSON project file")
        return cls.from_dict(data, source)

    @classmethod
    def from_dict(cls, data, source="project"):
        """A design from the JSON values of a project file (see :meth:`from_json`)."""
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            got = data.get("format") if isinstance(data, dict) else describe(data)
            raise TreadexError(f"{source}: not a treadex project (format {got!r}, expected {FORMAT!r})")
        version = data.get("version")
        if not isinstance(version, int) or isinstance(version, bool) or not 1 <= version <= VERSION:
            raise TreadexError(f"{source}: unsupported project version {describe(version)} "
                               f"(this treadex reads 1..{VERSION})")
        if version == 1:
            from ._project_v1 import v1_to_v2

            data = v1_to_v2(data, source)
        unknown = sorted(set(data) - {"format", "version", "units", *_SECTIONS})
        if unknown:
            raise TreadexError(f"{source}: unknown section {unknown[0]!r}; valid: {', '.join(_SECTIONS)}")
        values = {"units": data.get("units", "SI")}
        try:
            for name, section in _SECTIONS.items():
                if name in data:
                    values[name] = _section_from_json(section, data[name], name)
            return cls(**values)
        except TreadexError as exc:  # "file: section.field: what is wrong"
            raise TreadexError(f"{source}: {exc}") from None

    def save(self, path):
        """Write the project file; returns the path."""
        path = Path(path)
        path.write_text(self.to_json(), encoding="utf-8")
        return path

    @classmethod
    def load(cls, path):
        """Read a project file (see :meth:`from_json`)."""
        path = Path(path)
        if not path.is_file():
            raise TreadexError(f"project: file not found: {path}")
        if path.stat().st_size > MAX_PROJECT_BYTES:
            raise TreadexError(f"project: {path} is larger than {MAX_PROJECT_BYTES // 2**20} MB")
        return cls.from_json(path.read_bytes(), source=str(path))

    # ---------------------------------------------------------------- identity
    @cached_property
    def key(self):
        """SHA-256 of the canonical JSON (units aside) and of every input file's bytes."""
        body = self.to_dict(embed=False)
        body.pop("units")
        if self.tread.pattern is not None:
            body["tread"]["library_image_sha256"] = library_image_digest(self.tread.pattern)
        return canonical_digest(body)

    # ---------------------------------------------------------------- edits
    def replace(self, changes, value=dataclasses.MISSING):
        """A copy with fields changed by dotted path: ``replace("road.seed", 3)`` or ``replace({...})``.

        A path names a section (``"road"``, given a whole section object) or one
        of its fields (``"road.seed"``, ``"mechanics.section.rib_ratio"``). The
        new values are checked as on construction.

        Examples
        --------
        >>> Design().replace({"operating.load": 4500, "road.kind": "smooth"}).operating.load
        4500.0
        >>> Design().replace("road.colour", 1)
        Traceback (most recent call last):
        ...
        core.errors.TreadexError: road.colour: unknown setting; valid: kind, mpd, seed, wavelength, amplitude, direction, stone_size, coverage, hurst, rolloff, file, file_spacing, file_lateral_spacing, file_unit, stiffness, reference_percentile, contact, poisson, contact_element_size
        """
        if value is not dataclasses.MISSING:
            changes = {changes: value}
        if not isinstance(changes, dict):
            raise TreadexError(f"replace: expected a path and a value, or a dict of them, got {describe(changes)}")
        tree = {}
        for path, new in changes.items():
            parts = str(path).split(".")
            node = tree
            for part in parts[:-1]:
                node = node.setdefault(part, {})
                if isinstance(node, _NewValue):
                    raise TreadexError(f"{path}: changed together with its whole section")
            if parts[-1] in node:
                raise TreadexError(f"{path}: changed twice (as a field and as a section)")
            node[parts[-1]] = _NewValue(new)
        return _apply(self, tree, "")


@dataclass(frozen=True)
class _NewValue:
    value: object


def _apply(obj, tree, prefix):
    """``obj`` with the changes of ``tree`` (name → _NewValue or a subtree), each object rebuilt once."""
    names = [f.name for f in dataclasses.fields(obj)]
    updates = {}
    for key, change in tree.items():
        path = prefix + key
        if key not in names:
            what = "section" if isinstance(obj, Design) else "setting"
            raise TreadexError(f"{path}: unknown {what}; valid: {', '.join(names)}")
        if isinstance(change, _NewValue):
            updates[key] = change.value
        else:
            current = getattr(obj, key)
            if not dataclasses.is_dataclass(current):
                raise TreadexError(f"{path}: {key} has no fields")
            updates[key] = _apply(current, change, path + ".")
    try:
        return dataclasses.replace(obj, **updates)
    except TreadexError as exc:
        message = str(exc)
        if prefix and not isinstance(obj, Section) and not message.startswith(prefix):
            message = prefix + message  # a plain dataclass (compound, FE section) names only its field
        raise TreadexError(message) from None
    except (TypeError, ValueError) as exc:
        raise TreadexError(f"{prefix.rstrip('.') or 'design'}: {str(exc).splitlines()[0]}") from None


def _section_from_json(cls, data, where):
    if issubclass(cls, Section):
        return cls.from_dict(data, where)
    return dataclass_from_dict(cls, data, where)
