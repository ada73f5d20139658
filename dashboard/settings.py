"""The designer's inputs as ``param`` classes: one class per sidebar section, the widget-facing form of a design.

Values are held in the display unit system (``units``): switching SI ↔ US converts
every dimensional value, its bounds and its label, so widgets built from these
parameters always show the unit they hold. Each class maps its parameters to the
fields of a :class:`core.design.Design` (``_paths``): :meth:`UnitAware.design_changes`
gives the dotted SI changes an edit makes, :meth:`UnitAware.show` puts a design's
values on the widgets. Option lists come from :mod:`core.design` and
:mod:`core.tread.rib_factor`. Precedence below :data:`ADVANCED` is a basic
setting, at or above it an advanced one; the sidebar shows the two groups separately.
"""

import dataclasses

import param

from core import design as cd
from core import paper
from core.mechanics.section import TreadSection
from core.response.belt import MODELS as BELT_MODELS
from core.tread.geometry import CROP_MODES
from core.tread.segmentation import METHODS as SEGMENTATION_METHODS
from core.road.halfspace import DEFAULT_POISSON
from core.road.pressure import DEFAULT_PERCENTILE
from core.tread.rib_factor import LAW_NAMES

from . import units as du

_MM, _MPA = 1e3, 1e-6  # SI → the SI display units (mm, MPa) of the declared defaults
_SECTION = TreadSection()

#: Precedence at and above which a setting is "advanced".
ADVANCED = 10
#: Hidden parameters (state, no widget).
HIDDEN = -1


def choices(section, name):
    """The valid values of a design field (its ``choices`` metadata), as a list."""
    spec = {f.name: f for f in dataclasses.fields(section)}[name].metadata
    return list(spec["choices"])


def design_value(design, path):
    """The value of a dotted field path of a design (``"mechanics.section.rib_ratio"``)."""
    value = design
    for part in path.split("."):
        value = getattr(value, part)
    return value


class UnitAware(param.Parameterized):
    """Parameters whose values are in the display unit system ``units``.

    Subclasses list their dimensional parameters in ``_quantities`` (name → quantity
    of :mod:`dashboard.units`; their declared values and bounds are SI display
    values: mm, N, km/h, MPa ...) and the design field of each parameter in
    ``_paths`` (name → dotted path).
    """

    _quantities = {}
    _paths = {}

    units = param.Selector(default="SI", objects=list(du.SYSTEMS), precedence=HIDDEN,
                           doc="Unit system of the values, labels and bounds.")

    def __init__(self, **params):
        system = params.pop("units", "SI")
        super().__init__(**params)
        self._base_labels = {name: self.param[name].label for name in self._quantities}
        self._relabel()
        self.param.watch(self._convert, "units")
        if system != "SI":
            self.units = system

    def _relabel(self):
        for name, quantity in self._quantities.items():
            unit = du.label(self.units, quantity)
            self.param[name].label = f"{self._base_labels[name]} [{unit}]" if unit else self._base_labels[name]

    #: True while a unit switch converts the values (their change events edit no design).
    converting = False

    def _convert(self, event):
        self.converting = True
        try:
            self._convert_values(event)
        finally:
            self.converting = False

    def _convert_values(self, event):
        with param.parameterized.batch_call_watchers(self):
            updates = {}
            for name, quantity in self._quantities.items():
                ratio = du.factor(event.old, quantity) / du.factor(event.new, quantity)
                p = self.param[name]
                for attr in ("bounds", "softbounds"):
                    limits = getattr(p, attr, None)
                    if limits is not None:
                        setattr(p, attr, tuple(None if v is None else v * ratio for v in limits))
                if getattr(p, "step", None) is not None:
                    p.step = p.step * ratio
                value = getattr(self, name)
                if value is not None:
                    updates[name] = value * ratio
            self.param.update(updates)
            self._relabel()

    def si(self):
        """Every parameter's value, dimensional ones in SI (plain JSON types)."""
        values = {}
        for name in self.param:
            if name in ("name", "units"):
                continue
            value = getattr(self, name)
            if name in self._quantities:
                value = du.to_si(self.units, self._quantities[name], value)
            values[name] = list(value) if isinstance(value, tuple) else value
        return values

    def set_si(self, values):
        """Set parameters from a dict of SI values (as written by :meth:`si`)."""
        unknown = sorted(set(values) - set(self.param) - {"name", "units"})
        if unknown:
            raise ValueError(f"{type(self).__name__}: unknown settings {', '.join(unknown)}")
        converted = {}
        for name, value in values.items():
            if name in self._quantities:
                value = du.from_si(self.units, self._quantities[name], value)
            self._fit_bounds(name, value)
            converted[name] = value
        self.param.update(converted)

    def _fit_bounds(self, name, value):
        """Widen a number's hard bounds to hold ``value`` (a design may hold what no slider reaches)."""
        p = self.param[name]
        if not isinstance(p, param.Number) or p.bounds is None or value is None:
            return
        low, high = p.bounds
        if (low is not None and value < low) or (high is not None and value > high):
            p.bounds = (None if low is None else min(low, value), None if high is None else max(high, value))

    # ---------------------------------------------------------------- the design
    def design_changes(self, names):
        """The design changes {dotted path: SI value} of an edit of the parameters ``names``."""
        si = self.si()
        return {self._paths[name]: si[name] for name in names if name in self._paths}

    def show(self, design):
        """Put the values of ``design`` on the parameters (fields left None keep the shown value)."""
        self.set_si({name: value for name, path in self._paths.items()
                     if (value := design_value(design, path)) is not None})

    def advanced_names(self):
        """Names of the advanced parameters (precedence >= ADVANCED)."""
        return [n for n in self.param if (self.param[n].precedence or 0) >= ADVANCED]

    def basic_names(self):
        """Names of the basic parameters (0 <= precedence < ADVANCED)."""
        return [
            n for n in self.param
            if n != "name" and 0 <= (self.param[n].precedence if self.param[n].precedence is not None else 0) < ADVANCED
        ]


class TreadSettings(UnitAware):
    """Tread image and how it becomes T and IT (image → element grid).

    A library pattern's own values (size, mode, band, pitches) are shown from
    :meth:`core.design.TreadDesign.resolved`; an edit makes that one value an override.
    """

    _quantities = {"width": "small_length", "length": "small_length", "element_size": "small_length",
                   "circumference": "small_length"}
    _paths = {"element_size": "tread.element_size", "invert": "tread.invert", "depth_map": "tread.depth_map",
              "rib_factor_law": "tread.rib_factor_law", "pitch_sequence": "tread.pitch_sequence",
              "it_threshold": "tread.it_threshold", "method": "tread.method", "deskew": "tread.deskew",
              "crop": "tread.crop"}

    source = param.Selector(default="library", objects=["library", "image", "saved"], precedence=1,
                            doc="The tread: a library pattern, an uploaded image or an uploaded saved pattern (.npz).")
    pattern = param.Selector(default="summer-4rib", objects=["summer-4rib"], precedence=2,
                             doc="Library pattern (its image and metadata); choosing one resets the tread settings "
                                 "to its own.")
    width = param.Number(default=160.0, bounds=(1.0, 1000.0), softbounds=(50.0, 400.0), step=1.0, precedence=3,
                         label="Image width", doc="Physical lateral width of the image.")
    length = param.Number(default=30.0, bounds=(1.0, 5000.0), softbounds=(10.0, 400.0), step=1.0, precedence=4,
                          label="Image length", doc="Physical circumferential length of the image.")
    element_size = param.Number(default=1.0, bounds=(0.25, 10.0), softbounds=(0.5, 4.0), step=0.25, precedence=5,
                                label="Element size", doc="Element size of the computation grid (the paper's discretisation).")
    method = param.Selector(default="otsu", objects=list(SEGMENTATION_METHODS), precedence=5.5,
                            label="Segmentation",
                            doc="otsu: one global threshold (drawings); local: light flattened, then an adaptive "
                                "threshold (prints, uneven light); ridge: grooves as dark lines (photographs); "
                                "auto: the best quality of the three.")
    deskew = param.Boolean(default=False, precedence=9.2, label="Deskew",
                           doc="Turn the image so its circumferential grooves run along the rows.")
    crop = param.Selector(default="none", objects=list(CROP_MODES), precedence=9.4, label="Crop",
                          doc="auto: drop background margins outside the tread band.")
    auto_threshold = param.Boolean(default=True, precedence=6, doc="Use the segmentation method's own threshold.")
    threshold = param.Number(default=0.5, bounds=(0.0, 1.0), step=0.01, precedence=7,
                             doc="Grey level in [0, 1] separating contact and groove (used when not automatic).")
    invert = param.Boolean(default=False, precedence=8, doc="Dark pixels are contact.")
    depth_map = param.Boolean(default=False, precedence=9,
                              doc="Grey is rubber height over tread depth (1 contact, 0 groove floor).")
    band = param.Selector(default="tire_size", objects=list(cd.BANDS), precedence=11,
                          label="Band length from", doc="How the circumference of the tread band is found.")
    tire_size = param.String(default="205/55R16", precedence=12, doc="ISO metric tire size giving the circumference.")
    circumference = param.Number(default=1985.0, bounds=(10.0, 10000.0), softbounds=(500.0, 3000.0), precedence=13,
                                 doc="Tread band circumference.")
    pitch_sequence = param.String(default="", precedence=14,
                                  doc="Pitch letters around the circumference (empty: repeat the image).")
    rib_factor_law = param.Selector(default="paper", objects=list(LAW_NAMES), precedence=15,
                                    doc="Law giving T of a non-contacting rib from its height ratio.")
    it_threshold = param.Number(default=0.5, bounds=(0.01, 1.0), step=0.05, precedence=16, label="IT threshold",
                                doc="Contact share of an element at which its IT is 1.")

    def __init__(self, **params):
        from core.tread.library import list_patterns

        super().__init__(**params)
        self.param.pattern.objects = list_patterns()

    def design_changes(self, names):
        """As :meth:`UnitAware.design_changes`; the scale, threshold and band settings go together."""
        si = self.si()
        changes = super().design_changes(names)
        if {"width", "length"} & set(names):  # both, as shown: one alone would rescale the other
            changes |= {"tread.width": si["width"], "tread.length": si["length"], "tread.resolution": None}
        if {"auto_threshold", "threshold"} & set(names):
            changes["tread.threshold"] = None if self.auto_threshold else si["threshold"]
        if {"band", "tire_size", "circumference"} & set(names):
            changes["tread.band"] = self.band
            if self.band == "tire_size":
                changes |= {"tread.tire_size": self.tire_size.strip(), "tread.circumference": None}
            elif self.band == "circumference":
                changes |= {"tread.circumference": si["circumference"], "tread.tire_size": None}
        return changes

    def show(self, design):
        """Show the tread as it runs: the source's own value where the design leaves a field None."""
        tread = design.tread
        resolved = tread.resolved()
        values = {"source": "library" if tread.pattern is not None else "image" if tread.image is not None
                  else "saved"}
        if tread.pattern is not None:
            values["pattern"] = tread.pattern
        for name in ("width", "length", "element_size", "invert", "depth_map", "rib_factor_law", "pitch_sequence",
                     "it_threshold", "band", "tire_size", "circumference", "method", "deskew", "crop"):
            value = getattr(resolved, name)
            if value is not None:
                values[name] = value
        values["auto_threshold"] = resolved.threshold is None
        if resolved.threshold is not None:
            values["threshold"] = resolved.threshold
        self.set_si(values)

    def image_settings(self):
        """The settings a newly uploaded image takes from the form (SI): scale, mode, law and band as shown."""
        si = self.si()
        settings = {name: si[name] for name in ("width", "length", "element_size", "invert", "depth_map",
                                                "rib_factor_law", "it_threshold", "band", "method", "deskew", "crop")}
        settings["threshold"] = None if self.auto_threshold else si["threshold"]
        if self.band == "tire_size":
            settings["tire_size"] = self.tire_size.strip()
        elif self.band == "circumference":
            settings["circumference"] = si["circumference"]
        return settings


class FootprintSettings(UnitAware):
    """Global pressure distribution G: parametric shape or a measured map."""

    _quantities = {"length": "small_length", "width": "small_length"}

    kind = param.Selector(default="parametric", objects=choices(cd.FootprintDesign, "kind"), precedence=1,
                          doc="Parametric footprint, or a measured pressure map (upload a CSV grid or image).")
    length = param.Number(default=140.0, bounds=(5.0, 1000.0), softbounds=(60.0, 300.0), step=1.0, precedence=2,
                          label="Contact length", doc="Centre contact length L (or the length a measured map covers).")
    width = param.Number(default=140.0, bounds=(5.0, 1000.0), softbounds=(60.0, 300.0), step=1.0, precedence=3,
                         label="Contact width", doc="Contact width W (at most the tread width).")
    shoulder_ratio = param.Number(default=1.0, bounds=(0.0, 2.0), step=0.05, precedence=4,
                                  doc="Shoulder-to-centre contact length (1 rectangle, < 1 rounded, > 1 butterfly).")
    profile = param.Selector(default="parabolic", objects=list(cd.LONGITUDINAL_PROFILES), precedence=5,
                             label="Longitudinal profile", doc="Longitudinal family of G.")
    exponent = param.Number(default=2.0, bounds=(0.1, 50.0), softbounds=(0.5, 10.0), step=0.1, precedence=6,
                            doc="Exponent n of the power profile.")
    lateral = param.Selector(default="flat", objects=list(cd.LATERAL_PROFILES), precedence=7,
                             label="Lateral shape", doc="Lateral shape of G.")
    lateral_strength = param.Number(default=0.0, bounds=(0.0, 1.0), step=0.05, precedence=8,
                                    doc="Strength of the lateral shape.")
    cop_shift = param.Number(default=0.0, bounds=(-0.5, 0.5), softbounds=(-0.1, 0.1), step=0.005, precedence=9,
                             label="CoP shift", doc="Centre of pressure as a fraction of L, > 0 towards the leading edge.")
    shape_exponent = param.Number(default=2.0, bounds=(1.0, 50.0), softbounds=(1.0, 10.0), step=0.5, precedence=11,
                                  doc="Outline (Lamé) exponent.")
    ramp = param.Number(default=0.2, bounds=(0.01, 1.0), step=0.01, precedence=12,
                        doc="Edge ramp of the trapezoid profile as a fraction of the half length.")
    map_invert = param.Boolean(default=False, precedence=13, doc="Measured image: dark is high pressure.")
    map_threshold = param.Number(default=0.0, bounds=(0.0, None), softbounds=(0.0, 1.0), precedence=14,
                                 doc="Measured map: values at or below are no contact.")

    _paths = {name: f"footprint.{name}" for name in (
        "kind", "length", "width", "shoulder_ratio", "profile", "exponent", "lateral", "lateral_strength",
        "cop_shift", "shape_exponent", "ramp", "map_invert", "map_threshold")}


class RoadSettings(UnitAware):
    """Road texture and how its heights become the texture pressure R."""

    _quantities = {"mpd": "small_length", "wavelength": "small_length", "amplitude": "small_length",
                   "stone_size": "small_length", "rolloff": "small_length", "stiffness": "stiffness",
                   "file_spacing": "small_length", "contact_element_size": "small_length"}

    kind = param.Selector(default="random", objects=list(cd.ROAD_KINDS), precedence=1,
                          doc="Road texture model, or a height file (upload .csv or .npy).")
    mpd = param.Number(default=0.8, bounds=(0.01, 10.0), softbounds=(0.1, 3.0), step=0.05, precedence=2,
                       label="MPD", doc="Target mean profile depth (ISO 13473-1) of random and aggregate roads.")
    seed = param.Integer(default=1, bounds=(0, 2**31 - 1), softbounds=(0, 100), precedence=3,
                         doc="Random seed (the road is reproducible from it).")
    wavelength = param.Number(default=10.0, bounds=(0.5, 1000.0), softbounds=(2.0, 100.0), step=0.5, precedence=4,
                              doc="Wavelength of the sinusoidal road.")
    amplitude = param.Number(default=0.5, bounds=(0.0, 10.0), softbounds=(0.0, 3.0), step=0.05, precedence=5,
                             doc="Amplitude of the sinusoidal road.")
    direction = param.Number(default=0.0, bounds=(-90.0, 90.0), step=5.0, precedence=11,
                             label="Direction [deg]",
                             doc="Angle of the wave vector from the rolling direction (0: crests across the road).")
    stone_size = param.Number(default=10.0, bounds=(1.0, 50.0), step=0.5, precedence=12,
                              doc="Largest aggregate stone size.")
    coverage = param.Number(default=0.7, bounds=(0.01, 0.99), step=0.01, precedence=13, doc="Aggregate covered share.")
    hurst = param.Number(default=0.8, bounds=(0.05, 1.0), step=0.05, precedence=14, doc="Random road Hurst exponent.")
    rolloff = param.Number(default=20.0, bounds=(1.0, 500.0), softbounds=(5.0, 100.0), precedence=15,
                           label="Roll-off wavelength", doc="Random road roll-off wavelength.")
    auto_stiffness = param.Boolean(default=True, precedence=16, label="Bedding from compound",
                                   doc="Bedding stiffness k = E/h of the compound.")
    stiffness = param.Number(default=paper.MODULUS / paper.TREAD_DEPTH / 1e9, bounds=(1e-6, None), softbounds=(0.01, 5.0), precedence=17,
                             label="Bedding stiffness", doc="Winkler bedding stiffness k (used when not from compound).")
    reference_percentile = param.Number(default=DEFAULT_PERCENTILE, bounds=(0.0, 100.0), step=1.0, precedence=18,
                                        doc="Percentile of the heights under the patch taken as the reference level.")
    file_spacing = param.Number(default=1.0, bounds=(0.01, 100.0), precedence=19, label="File spacing",
                                doc="Sample spacing of a road file without coordinates.")
    contact = param.Selector(default="winkler", objects=list(cd.CONTACT_MODELS), precedence=6, label="Contact model",
                             doc="How the heights become R: a Winkler bedding (each point a spring), or an elastic "
                                 "half-space solved with Tamaas (tens of seconds a revolution, in the background).")
    poisson = param.Number(default=DEFAULT_POISSON, bounds=(0.0, 0.5), inclusive_bounds=(False, False), step=0.01,
                           precedence=20, label="Poisson's ratio",
                           doc="Half-space: Poisson's ratio of the tread rubber (E* = E/(1 - nu^2)).")
    auto_contact_grid = param.Boolean(default=True, precedence=21, label="Contact grid = element grid",
                                      doc="Half-space: solve on the element grid (else on cells of the size below).")
    contact_element_size = param.Number(default=0.5, bounds=(0.01, 50.0), softbounds=(0.1, 2.0), step=0.05,
                                        precedence=22, label="Contact cell",
                                        doc="Half-space: largest contact cell, at most the element size.")

    _paths = {name: f"road.{name}" for name in (
        "kind", "mpd", "seed", "wavelength", "amplitude", "direction", "stone_size", "coverage", "hurst", "rolloff",
        "reference_percentile", "file_spacing", "contact", "poisson")}

    def design_changes(self, names):
        """As :meth:`UnitAware.design_changes`; no stiffness (None) while the bedding comes from the compound,
        and no contact cell (None) while the half-space is solved on the element grid."""
        changes = super().design_changes(names)
        si = self.si()
        if {"auto_stiffness", "stiffness"} & set(names):
            changes["road.stiffness"] = None if self.auto_stiffness else si["stiffness"]
        if {"auto_contact_grid", "contact_element_size"} & set(names):
            changes["road.contact_element_size"] = None if self.auto_contact_grid else si["contact_element_size"]
        return changes

    def show(self, design):
        super().show(design)
        stiffness, cell = design.road.stiffness, design.road.contact_element_size
        self.set_si({"auto_stiffness": stiffness is None} | ({} if stiffness is None else {"stiffness": stiffness})
                    | {"auto_contact_grid": cell is None} | ({} if cell is None else {"contact_element_size": cell}))


class OperatingSettings(UnitAware):
    """Operating point, compound and analysis: load, speed, run length, zones."""

    _quantities = {"load": "force", "speed": "vehicle_speed", "modulus": "modulus", "density": "mass_density",
                   "tread_depth": "small_length"}
    _paths = {"load": "operating.load", "speed": "operating.speed", "modulus": "compound.modulus",
              "density": "compound.density", "tread_depth": "compound.depth",
              "edge_band_fraction": "analysis.edge_band_fraction", "lateral_bands": "analysis.lateral_bands",
              "ribs": "analysis.ribs", "upper_frequency": "analysis.upper_frequency"}

    load = param.Number(default=4000.0, bounds=(1.0, 1e6), softbounds=(500.0, 12000.0), step=50.0, precedence=1,
                        doc="Wheel load F_t.")
    speed = param.Number(default=80.0, bounds=(1.0, 400.0), softbounds=(10.0, 200.0), step=1.0, precedence=2,
                         doc="Rolling speed V.")
    revolutions = param.Number(default=1.0, bounds=(0.05, 10.0), softbounds=(0.1, 3.0), step=0.05, precedence=3,
                               doc="Run length in wheel revolutions (a design given as a distance or a duration "
                                   "shows its revolutions).")
    modulus = param.Number(default=paper.MODULUS * _MPA, bounds=(0.01, 1000.0), softbounds=(0.5, 20.0), step=0.1,
                           precedence=11, label="Tread modulus", doc="Young's modulus E of the tread compound.")
    density = param.Number(default=paper.DENSITY, bounds=(100.0, 5000.0), softbounds=(800.0, 2000.0), precedence=12,
                           label="Tread density", doc="Mass density of the tread compound.")
    tread_depth = param.Number(default=paper.TREAD_DEPTH * _MM, bounds=(0.5, 50.0), softbounds=(2.0, 20.0), step=0.1, precedence=13,
                               doc="Tread depth h (quarter-wave limit C/(4h), default bedding E/h).")
    edge_band_fraction = param.Number(default=0.1, bounds=(0.01, 0.5), step=0.01, precedence=14,
                                      doc="Depth of the leading/trailing zones as a share of the centre contact length.")
    lateral_bands = param.Integer(default=6, bounds=(1, 40), precedence=15, doc="Number of lateral band zones.")
    ribs = param.Boolean(default=True, precedence=16, label="Rib zones",
                         doc="One zone per rib between circumferential grooves.")
    upper_frequency = param.Number(default=paper.UPPER_FREQUENCY, bounds=(10.0, 100000.0),
                                   softbounds=(500.0, 10000.0), step=100.0, precedence=17,
                                   label="Upper frequency [Hz]",
                                   doc="Upper frequency of interest: the run warns when Nyquist or the quasi-static "
                                       "limit lies below it.")

    def design_changes(self, names):
        """As :meth:`UnitAware.design_changes`; revolutions replace a distance or duration."""
        changes = super().design_changes(names)
        if "revolutions" in names:
            changes |= {"operating.revolutions": self.revolutions, "operating.distance": None,
                        "operating.duration": None}
        return changes

    def show(self, design, revolutions=None):
        """Show the design; ``revolutions`` [-] is what a run given as a distance or duration rolls."""
        super().show(design)
        shown = design.operating.revolutions if design.operating.revolutions is not None else revolutions
        if shown is not None:
            self.set_si({"revolutions": shown})


class MechanicsSettings(UnitAware):
    """Plane-strain FE tread section (issue 7): geometry, compound and the solver's sampling."""

    _quantities = {"tread_height": "small_length", "block_width": "small_length", "groove_spacing": "small_length",
                   "undertread_depth": "small_length", "modulus": "modulus", "density": "mass_density",
                   "element_size": "small_length"}

    tread_height = param.Number(default=_SECTION.tread_height * _MM, bounds=(0.5, 50.0), softbounds=(2.0, 20.0),
                                step=0.1, precedence=1, doc="Tread (non-skid) height H.")
    block_width = param.Number(default=_SECTION.block_width * _MM, bounds=(1.0, 100.0), softbounds=(4.0, 40.0), step=0.1, precedence=2,
                               doc="Width of one contacting block.")
    groove_spacing = param.Number(default=_SECTION.groove_spacing * _MM, bounds=(0.2, 50.0), softbounds=(1.0, 20.0), step=0.1, precedence=3,
                                  doc="Gap s between neighbouring blocks.")
    rib_ratio = param.Number(default=0.5, bounds=(0.0, 0.99), step=0.05, precedence=4,
                             doc="Connecting-rib height over tread height r, in [0, 1).")
    undertread_depth = param.Number(default=_SECTION.undertread_depth * _MM, bounds=(0.0, 20.0), softbounds=(0.0, 6.0), step=0.1, precedence=5,
                                    doc="Rubber depth between groove bottom and carcass line.")
    modulus = param.Number(default=_SECTION.modulus * _MPA, bounds=(0.01, 1000.0), softbounds=(0.5, 20.0), step=0.1,
                           precedence=6, doc="Young's modulus E.")
    poisson_ratio = param.Number(default=_SECTION.poisson_ratio, bounds=(0.01, 0.4999), step=0.005, precedence=7,
                                 doc="Poisson ratio ν in (0, 0.5).")
    density = param.Number(default=_SECTION.density, bounds=(100.0, 5000.0), softbounds=(800.0, 2000.0), precedence=8,
                           doc="Mass density ρ.")
    element_size = param.Number(default=0.254, bounds=(0.05, 5.0), softbounds=(0.1, 1.5), step=0.01, precedence=11,
                                label="Static element size", doc="Element size of the static analyses.")
    steps = param.Integer(default=paper.STEPS, bounds=(8, 1024), precedence=12, doc="Time steps N of the dynamic analysis.")
    upper_frequency = param.Number(default=paper.UPPER_FREQUENCY, bounds=(100.0, 20000.0), softbounds=(500.0, 5000.0),
                                   precedence=13, label="Upper frequency [Hz]", doc="Upper frequency of interest f (Eq. 2-3).")

    _paths = {**{name: f"mechanics.section.{name}" for name in (
        "tread_height", "block_width", "groove_spacing", "rib_ratio", "undertread_depth", "modulus", "poisson_ratio",
        "density")}, **{name: f"mechanics.{name}" for name in ("element_size", "steps", "upper_frequency")}}


class DynamicsSettings(UnitAware):
    """Inputs of the Eq. 1-3 calculator and the quarter-wave rod."""

    _quantities = {"modulus": "modulus", "density": "mass_density", "tread_height": "small_length"}

    modulus = param.Number(default=paper.MODULUS * _MPA, bounds=(0.01, 1000.0), softbounds=(0.5, 20.0), step=0.1,
                           precedence=1, doc="Young's modulus E of the compound (Eq. 1).")
    density = param.Number(default=paper.DENSITY, bounds=(100.0, 5000.0), softbounds=(800.0, 2000.0), precedence=2,
                           doc="Mass density (weight density / g, Eq. 1).")
    upper_frequency = param.Number(default=paper.UPPER_FREQUENCY, bounds=(10.0, 50000.0), softbounds=(100.0, 10000.0),
                                   precedence=3, label="Upper frequency [Hz]", doc="Upper frequency of interest f (Eq. 2).")
    steps = param.Integer(default=paper.STEPS, bounds=(2, 65536), softbounds=(16, 4096), precedence=4,
                          doc="Number of time steps N.")
    tread_height = param.Number(default=paper.TREAD_DEPTH * _MM, bounds=(0.1, 100.0), softbounds=(2.0, 20.0), step=0.1,
                                precedence=5,
                                doc="Tread height h of the quarter-wave rod.")
    modes = param.Integer(default=3, bounds=(1, 20), precedence=6, doc="Rod modes to list.")

    _paths = {name: f"calculator.{name}" for name in (
        "modulus", "density", "upper_frequency", "steps", "tread_height", "modes")}


_BELT = cd.BeltDesign()


class BeltSettings(UnitAware):
    """The treadless tire's belt (Kropp's tensioned orthotropic plate on a foundation, or the ring) and its outputs.

    Radius and width follow the tread band (circumference / 2π and the tread width)
    unless their *from the tread* box is unticked. Stiffnesses, tensions and the
    foundation are shown in SI in both unit systems.
    """

    _quantities = {"radius": "small_length", "width": "small_length", "point_lateral": "small_length",
                   "radiation_length": "small_length"}

    model = param.Selector(default=_BELT.model, objects=list(BELT_MODELS), precedence=1, label="Belt model",
                           doc="plate: Kropp's orthotropic plate (lateral modes sin(m·π·y/b)); ring: laterally uniform.")
    loss_factor = param.Number(default=_BELT.loss_factor, bounds=(0.0, 2.0), inclusive_bounds=(False, True),
                               softbounds=(0.01, 0.5), step=0.01, precedence=2, label="Loss factor η",
                               doc="Loss factor η of the belt (at the reference frequency).")
    rotation = param.Boolean(default=_BELT.rotation, precedence=3, label="Rotating belt",
                             doc="Shift the belt's waves by ±n·V/R as seen from the patch (kinematics only).")
    auto_size = param.Boolean(default=True, precedence=10, label="Radius and width from the tread",
                              doc="Belt radius = band circumference / 2π, width = tread width.")
    radius = param.Number(default=300.0, bounds=(50.0, 5000.0), softbounds=(150.0, 600.0), step=1.0, precedence=11,
                          label="Belt radius", doc="Belt radius R (when not from the tread).")
    width = param.Number(default=160.0, bounds=(10.0, 2000.0), softbounds=(80.0, 400.0), step=1.0, precedence=12,
                         label="Belt width", doc="Belt width b, simply supported edges (when not from the tread).")
    mass_per_area = param.Number(default=_BELT.mass_per_area, bounds=(0.01, 1000.0), softbounds=(2.0, 40.0),
                                 precedence=13, label="Mass per area [kg/m²]", doc="Mass per area m''.")
    bending_x = param.Number(default=_BELT.bending_x, bounds=(0.0, 1e6), softbounds=(0.0, 50.0), precedence=14,
                             label="Bending stiffness B_x [N·m]", doc="Circumferential bending stiffness B_x.")
    bending_y = param.Number(default=_BELT.bending_y, bounds=(0.0, 1e6), softbounds=(0.0, 50.0), precedence=15,
                             label="Bending stiffness B_y [N·m]", doc="Lateral bending stiffness B_y.")
    bending_xy = param.Number(default=_BELT.bending_xy, bounds=(0.0, 1e6), softbounds=(0.0, 50.0), precedence=16,
                              label="Bending stiffness B_xy [N·m]", doc="Twisting bending stiffness B_xy.")
    tension_x = param.Number(default=_BELT.tension_x, bounds=(0.0, 1e8), softbounds=(0.0, 1e5), precedence=17,
                             label="Tension T_x [N/m]", doc="Circumferential tension T_x from the inflation pressure.")
    tension_y = param.Number(default=_BELT.tension_y, bounds=(0.0, 1e8), softbounds=(0.0, 1e5), precedence=18,
                             label="Tension T_y [N/m]", doc="Lateral tension T_y from the inflation pressure.")
    foundation = param.Number(default=_BELT.foundation, bounds=(0.0, 1e12), softbounds=(0.0, 1e7), precedence=19,
                              label="Foundation s [N/m³]", doc="Foundation stiffness per area s (sidewalls and air).")
    loss_exponent = param.Number(default=_BELT.loss_exponent, bounds=(-1.0, 1.0), step=0.05, precedence=20,
                                 label="Loss exponent", doc="η(f) = η·(f / f_ref)^exponent; 0: a constant η.")
    loss_reference_frequency = param.Number(default=_BELT.loss_reference_frequency, bounds=(1e-3, 1e5),
                                            softbounds=(10.0, 2000.0), precedence=21,
                                            label="Loss reference frequency [Hz]", doc="f_ref of the loss law.")
    upper_frequency = param.Number(default=_BELT.upper_frequency, bounds=(20.0, 20e3), softbounds=(200.0, 5000.0),
                                   precedence=22, label="Response upper frequency [Hz]",
                                   doc="Upper frequency of the response's outputs (the top 1/3-octave band).")
    mode_cutoff = param.Number(default=_BELT.mode_cutoff, bounds=(1.0, 1e5), softbounds=(500.0, 10000.0),
                               precedence=23, label="Mode cutoff [Hz]",
                               doc="Modes up to this natural frequency are summed (at least the upper frequency).")
    point_lateral = param.Number(default=_BELT.point_lateral * 1e3, bounds=(-1000.0, 1000.0), softbounds=(-80.0, 80.0),
                                 step=1.0, precedence=24, label="Output points, lateral",
                                 doc="Lateral position of the output points from the centre line.")
    radiation_length = param.Number(default=_BELT.radiation_length * 1e3, bounds=(1.0, 10000.0),
                                    softbounds=(50.0, 1000.0), precedence=25, label="Radiating arc",
                                    doc="Arc of the belt, centred on the patch, whose velocity radiates (the proxy).")
    radiation_efficiency = param.Number(default=_BELT.radiation_efficiency, bounds=(0.0, 10.0),
                                        inclusive_bounds=(False, True), step=0.05, precedence=26,
                                        label="Radiation efficiency σ", doc="Radiation efficiency of the proxy.")
    horn_gain_db = param.Number(default=_BELT.horn_gain_db, bounds=(0.0, 40.0), step=0.5, precedence=27,
                                label="Horn gain [dB]", doc="Horn-effect gain of the radiated power.")

    _paths = {name: f"belt.{name}" for name in (
        "model", "loss_factor", "rotation", "mass_per_area", "bending_x", "bending_y", "bending_xy", "tension_x",
        "tension_y", "foundation", "loss_exponent", "loss_reference_frequency", "upper_frequency", "mode_cutoff",
        "point_lateral", "radiation_length", "radiation_efficiency", "horn_gain_db")}

    def design_changes(self, names):
        """As :meth:`UnitAware.design_changes`; radius and width None while they follow the tread."""
        changes = super().design_changes(names)
        if {"auto_size", "radius", "width"} & set(names):
            si = self.si()
            changes["belt.radius"] = None if self.auto_size else si["radius"]
            changes["belt.width"] = None if self.auto_size else si["width"]
        return changes

    def show(self, design):
        super().show(design)
        belt = design.belt
        self.set_si({"auto_size": belt.radius is None and belt.width is None}
                    | ({} if belt.radius is None else {"radius": belt.radius})
                    | ({} if belt.width is None else {"width": belt.width}))

