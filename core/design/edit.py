"""Editing a design by dotted path: ``design.replace("road.seed", 3)``, every new value checked as on construction.

A path names a section (``"road"``, given a whole section object) or one of its
fields (``"road.seed"``, ``"mechanics.section.rib_ratio"``). :func:`field_at` finds
the declaration of the field a path names, for the faces that take a path
(``treadex --set``, ``treadex sweep --vary``).
"""

import dataclasses
import functools
import json
import math
from dataclasses import dataclass

from .._settings import BOUND_TOLERANCE, Section, new_section, range_rule, si_value, typed_bound
from ..errors import TreadexError, describe
from ..units import (
    CUBIC_INCH,
    DISPLAY,
    INCH,
    KMH,
    MEGAPASCAL,
    MILLIMETRE,
    MPH,
    NEWTON_PER_CUBIC_MILLIMETRE,
    POUND_FORCE,
    POUND_MASS,
    PSI,
    SQUARE_INCH,
)
from .sections import SECTIONS


def replace(design, changes, value=dataclasses.MISSING):
    """A copy of ``design`` with fields changed by dotted path (see :meth:`core.design.Design.replace`)."""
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
    return _apply(design, tree, "")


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
            what = "setting" if isinstance(obj, Section) else "section"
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
        if prefix and not message.startswith(prefix.rstrip(".")):
            message = prefix + message  # a nested section (the FE section) names only its field
        raise TreadexError(message) from None
    except (TypeError, ValueError) as exc:
        raise TreadexError(f"{prefix.rstrip('.') or 'design'}: {str(exc).splitlines()[0]}") from None


@dataclass(frozen=True)
class DeclaredField:
    """One field of a design as declared: its dotted path, its name and its :func:`~core._settings.setting` spec.

    ``value`` is its value in the design walked: in a new :class:`~core.design.Design`,
    its default (a nested section's default is its parent's, e.g.
    ``mechanics.section.rib_ratio`` = 0.5). ``section`` is the top section's name.
    """

    path: str
    name: str
    spec: dict
    value: object
    section: str

    @property
    def kind(self):
        return self.spec["kind"]

    @property
    def numeric(self):
        """A plain number (float or int): the fields that have bounds, units and sliders."""
        return self.spec["kind"] in (float, int)


def design_fields(design=None):
    """Every declared field of a design, in the order of the sections and of their declarations.

    Nested sections (``mechanics.section``) are walked into; their own entry is not listed.

    Examples
    --------
    >>> fields = design_fields()
    >>> [f.path for f in fields][:3]
    ['tread.pattern', 'tread.image', 'tread.saved']
    >>> next(f for f in fields if f.path == "mechanics.section.rib_ratio").value
    0.5
    """
    if design is None:
        return _declared(tuple(SECTIONS.items()))[0]
    out = []
    for name in SECTIONS:
        _walk(getattr(design, name), name, name, out)
    return tuple(out)


@functools.lru_cache(maxsize=4)
def _declared(sections):
    """The fields of a new design and the same by path, built once per set of sections (read-only)."""
    out = []
    for name, cls in sections:
        _walk(new_section(cls), name, name, out)
    return tuple(out), {f.path: f for f in out}


def _walk(section, path, top, out):
    for f in dataclasses.fields(section):
        value = getattr(section, f.name)
        if isinstance(value, Section) and f.metadata.get("kind") is type(value):
            _walk(value, f"{path}.{f.name}", top, out)
        elif f.metadata:
            out.append(DeclaredField(f"{path}.{f.name}", f.name, dict(f.metadata), value, top))


def field_at(path):
    """The :class:`DeclaredField` at a dotted ``path``; TreadexError naming the path (and the valid names) if none.

    Examples
    --------
    >>> field_at("road.mpd").spec["unit"]
    'm'
    >>> field_at("road.colour")  # doctest: +NORMALIZE_WHITESPACE
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: road.colour: unknown setting of road; valid: kind, mpd, seed, wavelength, amplitude,
    direction, stone_size, coverage, hurst, rolloff, file, file_spacing, file_lateral_spacing, file_unit, stiffness,
    reference_percentile, contact, poisson, contact_element_size
    """
    fields = _declared(tuple(SECTIONS.items()))[1]
    if path in fields:
        return fields[path]
    parts = str(path).split(".")
    if parts[0] not in SECTIONS:
        raise TreadexError(f"{path}: unknown section; valid: {', '.join(SECTIONS)}")
    node = new_section(SECTIONS[parts[0]])
    for depth, part in enumerate(parts[1:], start=1):
        if not dataclasses.is_dataclass(node):
            raise TreadexError(f"{path}: {'.'.join(parts[:depth])} has no fields")
        names = [f.name for f in dataclasses.fields(node)]
        if part not in names:
            where = ".".join(parts[:depth])
            what = "section" if depth == 0 else "setting"
            raise TreadexError(f"{path}: unknown {what}{' of ' + where if where else ''}; valid: {', '.join(names)}")
        node = getattr(node, part)
    raise TreadexError(f"{path}: is a whole section; name one of its fields "
                       f"({', '.join(f.name for f in dataclasses.fields(node))})")


#: Unit suffixes of a path typed in another unit (``road.mpd_mm``, ``operating.load_lbf``): suffix → (the field's
#: SI unit, SI size of one typed unit, unit label). Every display unit of :data:`core.units.DISPLAY` has one.
UNIT_SUFFIXES = {
    "mm": ("m", MILLIMETRE, "mm"),
    "um": ("m", 1e-6, "µm"),
    "in": ("m", INCH, "in"),
    "mm2": ("m^2", MILLIMETRE**2, "mm²"),
    "in2": ("m^2", SQUARE_INCH, "in²"),
    "px_mm": ("1/m", 1 / MILLIMETRE, "px/mm"),
    "px_in": ("1/m", 1 / INCH, "px/in"),
    "kmh": ("m/s", KMH, "km/h"),
    "mph": ("m/s", MPH, "mph"),
    "n": ("N", 1.0, "N"),
    "kn": ("N", 1e3, "kN"),
    "lbf": ("N", POUND_FORCE, "lbf"),
    "kpa": ("Pa", 1e3, "kPa"),
    "mpa": ("Pa", MEGAPASCAL, "MPa"),
    "psi": ("Pa", PSI, "psi"),
    "n_mm3": ("Pa/m", NEWTON_PER_CUBIC_MILLIMETRE, "N/mm³"),
    "psi_in": ("Pa/m", PSI / INCH, "psi/in"),
    "lb_in3": ("kg/m^3", POUND_MASS / CUBIC_INCH, "lb/in³"),
}


def unit_suffix(quantity, system):
    """The path suffix that types a field of ``quantity`` in the display unit of ``system`` ("" if it is SI's own).

    Examples
    --------
    >>> unit_suffix("small_length", "US"), unit_suffix("vehicle_speed", "SI"), unit_suffix("frequency", "US")
    ('in', 'kmh', '')
    """
    si_unit, systems = DISPLAY[quantity]
    label, scale = systems[system]
    if scale == 1.0:
        return ""
    for suffix, (unit, size, _) in UNIT_SUFFIXES.items():
        if unit == si_unit and size == scale:
            return suffix
    raise KeyError(f"no path suffix for {quantity} in {system}")


def resolve_path(name):
    """``(path, scale, unit)`` of a path as typed: a field's dotted path, or one with a unit suffix.

    The suffix must match the field's SI unit (``_mm`` only on lengths).

    Examples
    --------
    >>> resolve_path("operating.speed_kmh")
    ('operating.speed', 0.2777777777777778, 'km/h')
    >>> resolve_path("road.seed")
    ('road.seed', 1.0, '')
    >>> resolve_path("road.seed_mm")
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: road.seed_mm: road.seed is a plain number, not a quantity in m like _mm
    """
    if not isinstance(name, str) or not name.strip():
        raise TreadexError(f"path: expected a design field path such as road.seed, got {describe(name)}")
    name = name.strip()
    try:
        found = field_at(name)
        return name, 1.0, found.spec["unit"]
    except TreadexError as exc:
        unknown = exc
    for suffix in sorted((s for s in UNIT_SUFFIXES if name.endswith("_" + s)), key=len, reverse=True):
        stem = name[: -len(suffix) - 1]
        try:
            unit = field_at(stem).spec["unit"]
        except TreadexError:
            continue
        si_unit, scale, label = UNIT_SUFFIXES[suffix]
        if unit != si_unit:
            raise TreadexError(f"{name}: {stem} is {'in ' + unit if unit else 'a plain number'}, "
                               f"not a quantity in {si_unit} like _{suffix}")
        return stem, scale, label
    raise unknown


_TRUE, _FALSE, _NONE = ("true", "yes", "on", "1"), ("false", "no", "off", "0"), ("none", "null")


def parse_assignment(text, where="--set"):
    """``(path, SI value)`` of ``PATH=VALUE`` as typed on a command line; TreadexError naming ``where`` and the text.

    The path may carry a unit suffix (:func:`resolve_path`); the value is checked in the
    unit typed against the field's declared bounds and choices. ``none`` clears an
    optional field, ``true``/``false`` set a switch and a JSON list sets a structured
    field (probes, strokes, annotations, pitch lengths). Files have their own options.

    Examples
    --------
    >>> parse_assignment("road.mpd_mm=1.2")
    ('road.mpd', 0.0012)
    >>> parse_assignment("tread.threshold=none")
    ('tread.threshold', None)
    >>> parse_assignment("road.mpd_mm=80")
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: --set road.mpd_mm: must lie in (0, 50] mm, got 80 mm
    """
    if not isinstance(text, str) or "=" not in text:
        raise TreadexError(f"{where}: expected PATH=VALUE such as road.seed=3, got {describe(text)}")
    name, _, raw = text.partition("=")
    path, scale, unit = resolve_path(name)
    spec = field_at(path).spec
    flag, raw = f"{where} {name.strip()}", raw.strip()
    kind = spec["kind"]
    if raw.lower() in _NONE and (kind is not str or spec["optional"]):
        if not spec["optional"]:
            raise TreadexError(f"{flag}: must be given (it has no automatic value), got {raw!r}")
        return path, None
    if kind == "file":
        raise TreadexError(f"{flag}: a file is given with its own option (SOURCE, --map, --road-file), not --set")
    if isinstance(kind, type) and issubclass(kind, Section):
        raise TreadexError(f"{flag}: is a whole section; set its fields one by one "
                           f"({', '.join(f.name for f in dataclasses.fields(kind))})")
    if kind is bool:
        if raw.lower() not in _TRUE + _FALSE:
            raise TreadexError(f"{flag}: expected true or false, got {raw!r}")
        return path, raw.lower() in _TRUE
    if kind is str:
        if spec["choices"] is not None and raw not in spec["choices"]:
            raise TreadexError(f"{flag}: {raw!r} is not one of {', '.join(map(str, spec['choices']))}")
        return path, raw
    if kind == "mapping":  # KEY=VALUE,… or a JSON object
        from .._settings import parse_mapping

        try:
            value = json.loads(raw) if raw.startswith("{") else raw
        except ValueError:
            raise TreadexError(f"{flag}: expected KEY=VALUE,… or a JSON object, got {raw!r}") from None
        return path, parse_mapping(flag, value)
    if kind in (float, int):
        try:
            value = float(raw)
        except ValueError:
            raise TreadexError(f"{flag}: expected a number, got {raw!r}") from None
        if kind is int:
            if not value.is_integer() or scale != 1.0:
                raise TreadexError(f"{flag}: expected an integer, got {raw!r}")
            value = int(raw) if raw.lstrip("+-").isdigit() else int(value)
        check_typed(flag, value, spec, scale, unit)
        return path, si_value(value, scale, spec)
    try:
        value = json.loads(raw)
    except ValueError:
        raise TreadexError(f"{flag}: expected a JSON list, got {raw!r}") from None
    if scale != 1.0 and kind == "lengths" and isinstance(value, list):
        value = [v * scale if isinstance(v, (int, float)) and not isinstance(v, bool) else v for v in value]
    return path, value


def check_typed(flag, value, spec, scale=1.0, unit=""):
    """Check a number typed in a unit of SI size ``scale`` against a field's bounds; TreadexError naming ``flag``.

    The bounds are compared in the unit typed, so a refusal reads in it: "--element-mm:
    must be > 0 mm, got 0 mm".
    """
    if not math.isfinite(value):
        raise TreadexError(f"{flag}: must be finite, got {value}")
    low = None if spec["low"] is None else typed_bound(spec["low"], scale)
    high = None if spec["high"] is None else typed_bound(spec["high"], scale)
    for bound in (low, high):  # a bound typed as shown is the bound (si_value keeps it exact)
        if bound is not None and math.isclose(value, bound, rel_tol=BOUND_TOLERANCE):
            value = bound
    u = f" {unit}" if unit else ""
    rule = range_rule(value, low, high, spec["low_open"], spec["high_open"], u)
    if rule:
        raise TreadexError(f"{flag}: {rule}, got {value:g}{u}")
    return value
