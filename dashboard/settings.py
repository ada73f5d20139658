"""The designer's inputs as ``param`` classes: one class per sidebar form, generated from the design's declarations.

Every parameter that edits a design field is made by :func:`declared_settings` from
that field's :func:`core._settings.setting`: its type, label, help, bounds (open or
closed), soft bounds, step, choices and display quantity. So the app accepts and
refuses what the design, the command line and the JSON Schema do, and a new field
appears here with no edit. The classes below add only what is the app's own: a
choice between a value and its automatic form (*Bedding from compound*), the tread's
source, and the rules that set several fields together.

Values are held in the display unit system (``units``): switching SI ↔ US converts
every dimensional value, its bounds and its label, so widgets built from these
parameters always show the unit they hold. Each class maps its parameters to the
fields of a :class:`core.design.Design` (``_paths``): :meth:`UnitAware.design_changes`
gives the dotted SI changes an edit makes, :meth:`UnitAware.show` puts a design's
values on the widgets. Precedence below :data:`ADVANCED` is a basic setting, at or
above it an advanced one; the sidebar shows the two groups separately, each in
declaration order.
"""

import param

from core._settings import label_of, si_value, typed_bound
from core.design import design_fields, field_at

from . import units as du

#: Precedence at and above which a setting is "advanced".
ADVANCED = 10
#: Hidden parameters (state, no widget).
HIDDEN = -1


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
    _fields = {}  # every parameter that shows a declared field → its path (bounds kept exact on the way back)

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
                old, new = du.factor(event.old, quantity), du.factor(event.new, quantity)
                p = self.param[name]
                spec = self._spec(name)  # the declaration: a bound is the same number in both systems
                p.bounds = tuple(None if b is None else typed_bound(b, new) for b in (spec["low"], spec["high"]))
                if spec["soft"] is not None:
                    p.softbounds = tuple(b / new for b in spec["soft"])
                if spec["step"] is not None:
                    p.step = spec["step"] / new
                value = getattr(self, name)
                if value is not None:
                    updates[name] = _shown(si_value(value, old, spec), new, spec)
            self.param.update(updates)
            self._relabel()

    def si(self):
        """Every parameter's value, dimensional ones in SI (plain JSON types)."""
        values = {}
        for name in self.param:
            if name in ("name", "units"):
                continue
            value = getattr(self, name)
            if name in self._quantities and value is not None:
                value = si_value(value, du.factor(self.units, self._quantities[name]), self._spec(name))
            values[name] = list(value) if isinstance(value, tuple) else value
        return values

    def set_si(self, values):
        """Set parameters from a dict of SI values (as written by :meth:`si`)."""
        unknown = sorted(set(values) - set(self.param) - {"name", "units"})
        if unknown:
            raise ValueError(f"{type(self).__name__}: unknown settings {', '.join(unknown)}")
        converted = {}
        for name, value in values.items():
            if name in self._quantities and value is not None:
                value = _shown(value, du.factor(self.units, self._quantities[name]), self._spec(name))
            self._fit_bounds(name, value)
            converted[name] = value
        self.param.update(converted)

    def _spec(self, name):
        """The declaration of the field a dimensional parameter shows (every one of them shows one)."""
        return field_at(self._fields[name]).spec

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

    def _precedence(self, name):
        p = self.param[name].precedence
        return 0 if p is None else p

    def advanced_names(self):
        """Names of the advanced parameters (precedence >= ADVANCED), in order of precedence."""
        names = [n for n in self.param if self._precedence(n) >= ADVANCED]
        return sorted(names, key=self._precedence)

    def basic_names(self):
        """Names of the basic parameters (0 <= precedence < ADVANCED), in order of precedence."""
        names = [n for n in self.param if n != "name" and 0 <= self._precedence(n) < ADVANCED]
        return sorted(names, key=self._precedence)


def _shown(si, size, spec):
    """An SI value in a display unit of SI size ``size``; a bound as the very number the bounds show."""
    for bound in ("low", "high"):
        if spec.get(bound) is not None and si == spec[bound]:
            return typed_bound(spec[bound], size)
    return si / size


def _form_of(field):
    return field.spec["form"] or field.section


def declared_fields(form):
    """``[(widget name, DeclaredField)]`` of the fields the app shows in ``form``, in declaration order."""
    return [(f.spec["widget"] or f.name, f) for f in design_fields() if f.spec["app"] and _form_of(f) == form]


def _parameter(field, precedence):
    """The ``param`` parameter of one declared field, in its SI display unit."""
    spec = field.spec
    value = field.value if field.value is not None else spec["shown"]
    common = dict(precedence=precedence, label=label_of(field.name, spec), doc=spec["doc"])
    kind = spec["kind"]
    if kind is bool:
        return param.Boolean(default=bool(value), **common)
    if kind is str:
        if spec["choices"] is not None:
            return param.Selector(default=value, objects=list(spec["choices"]), **common)
        return param.String(default=value or "", **common)
    size = du.factor("SI", spec["quantity"] or "plain")
    scaled = (lambda v: v) if kind is int or size == 1.0 else (lambda v: v / size)
    bounds = tuple(None if b is None else b if kind is int else typed_bound(b, size)
                   for b in (spec["low"], spec["high"]))
    extra = dict(bounds=bounds, inclusive_bounds=(not spec["low_open"], not spec["high_open"]))
    if spec["soft"] is not None:
        extra["softbounds"] = tuple(scaled(b) for b in spec["soft"])
    if spec["step"] is not None:
        extra["step"] = scaled(spec["step"])
    if kind is int:
        return param.Integer(default=value, **extra, **common)
    return param.Number(default=scaled(value), **extra, **common)


def declared_settings(form, doc="", class_name=None):
    """A :class:`UnitAware` class with one parameter per field that the app shows in ``form`` (see the module).

    Basic fields take precedences from 1, advanced ones from :data:`ADVANCED`, in
    declaration order; ``_quantities`` and ``_paths`` say each parameter's display
    quantity and design field.
    """
    params, quantities, paths = {}, {}, {}
    for index, (name, field) in enumerate(declared_fields(form)):
        base = ADVANCED if field.spec["app"] == "advanced" else 1
        params[name] = _parameter(field, base + index / 100)
        paths[name] = field.path
        quantity = field.spec["quantity"]
        if field.spec["kind"] is float and quantity not in (None, "plain"):
            quantities[name] = quantity
    class_name = class_name or f"{form.title()}Settings"  # the widgets' CSS classes (w-footprint-length) come from it
    return type(class_name, (UnitAware,),
                {"__doc__": doc, "_quantities": quantities, "_paths": paths, "_fields": dict(paths), **params})


def before(settings_class, name):
    """A precedence just before parameter ``name`` of a generated class (for a parameter of the app's own)."""
    return settings_class.param[name].precedence - 0.001


_Tread = declared_settings("tread", class_name="DeclaredTreadSettings")


class TreadSettings(_Tread):
    """Tread image and how it becomes T and IT (image → element grid).

    A library pattern's own values (size, mode, band, pitches) are shown from
    :meth:`core.design.TreadDesign.resolved`; an edit makes that one value an override.
    """

    # set together by design_changes: the scale as shown, the threshold or none, the band's one source
    _paths = {k: v for k, v in _Tread._paths.items()
              if k not in ("width", "length", "threshold", "band", "tire_size", "circumference")}

    source = param.Selector(default="library", objects=["library", "image", "saved", "drawing"], precedence=0.1,
                            doc="The tread: a library pattern, an uploaded image, an uploaded saved pattern (.npz) "
                                "or an uploaded CAD drawing (.dxf, .svg).")
    pattern = param.Selector(default="summer-4rib", objects=["summer-4rib"], precedence=0.2,
                             doc="Library pattern (its image and metadata); choosing one resets the tread settings "
                                 "to its own.")
    auto_threshold = param.Boolean(default=True, precedence=before(_Tread, "threshold"),
                                   doc="Use the segmentation method's own threshold.")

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
                  else "drawing" if tread.drawing is not None else "saved"}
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

    def drawing_settings(self):
        """The settings a newly uploaded drawing takes from the form (SI): element size, law, band, sequence."""
        settings = self.image_settings()
        return {name: settings[name] for name in ("element_size", "rib_factor_law", "it_threshold", "band",
                                                  "tire_size", "circumference") if name in settings}


FootprintSettings = declared_settings("footprint",
                                      "Global pressure distribution G: parametric shape or a measured map.")

_Road = declared_settings("road", class_name="DeclaredRoadSettings")


class RoadSettings(_Road):
    """Road texture and how its heights become the texture pressure R."""

    auto_stiffness = param.Boolean(default=True, precedence=before(_Road, "stiffness"), label="Bedding from compound",
                                   doc="Bedding stiffness k = E/h of the compound.")
    auto_contact_grid = param.Boolean(default=True, precedence=before(_Road, "contact_element_size"),
                                      label="Contact grid = element grid",
                                      doc="Half-space: solve on the element grid (else on cells of the size below).")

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


_Operating = declared_settings("operating", class_name="DeclaredOperatingSettings")


class OperatingSettings(_Operating):
    """Operating point, compound and analysis: load, speed, run length, zones."""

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


MechanicsSettings = declared_settings("mechanics", "Plane-strain FE tread section (issue 7): geometry, compound "
                                                   "and the solver's sampling.")
DynamicsSettings = declared_settings("dynamics", "Inputs of the Eq. 1-3 calculator and the quarter-wave rod.")

_Belt = declared_settings("belt", class_name="DeclaredBeltSettings")


class BeltSettings(_Belt):
    """The treadless tire's belt (Kropp's tensioned orthotropic plate on a foundation, or the ring) and its outputs.

    Radius and width follow the tread band (circumference / 2π and the tread width)
    unless their *from the tread* box is unticked. Stiffnesses, tensions and the
    foundation are shown in SI in both unit systems.
    """

    auto_size = param.Boolean(default=True, precedence=before(_Belt, "radius"), label="Radius and width from the tread",
                              doc="Belt radius = band circumference / 2π, width = tread width.")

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
