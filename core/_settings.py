"""The machinery of a design's sections: each field declared once, checked on construction, to and from JSON.

A section is a frozen dataclass whose fields are made with :func:`setting`. The one
declaration carries everything any face of treadex needs to know of the field: its
SI unit and display quantity (the SI/US pair of :data:`core.units.DISPLAY`), its
type, bounds (open or closed), soft bounds and step for sliders, choices, label,
help, command-line stem, and whether and where the app shows it. :class:`Section`
checks and converts every field when a section is made (a one-line
:class:`~core.errors.TreadexError` naming ``section.field`` and the value) and
writes and reads its JSON values; the command line (:mod:`core.cli._design_args`),
the app's forms (:mod:`dashboard.settings`) and the JSON Schema
(:mod:`core.design.schema`) are generated from the same declarations.
"""

import dataclasses
import functools
import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import field

import numpy as np

from .embedded import EmbeddedFile
from .errors import TreadexError, describe
from .units import DISPLAY, QUANTITY_OF_UNIT

#: Where the app shows a field: in its form's basic part, or under "Advanced".
APP_PLACES = ("basic", "advanced")


def setting(default, unit="", kind=float, low=None, high=None, low_open=False, high_open=False, choices=None,
            optional=False, doc="", *, quantity=None, soft=None, step=None, label=None, cli=None, cli_us=None,
            cli_part=None, app=None, form=None, widget=None, shown=None):
    """A design field, declared once: everything the design, the CLI, the app and the JSON Schema know of it.

    Parameters
    ----------
    default
        The value of a new design (immutable). ``None`` with ``optional``: the source's or the model's own.
    unit : str
        SI unit of the value ("m", "N", "Pa/m", ""; plain numbers have none).
    kind
        ``float``, ``int``, ``bool``, ``str``, a Section class, or one of the structured kinds "file",
        "annotations", "strokes", "lengths", "probes", "mapping" (names to text, a :class:`FrozenMapping`).
    low, high : float, optional
        Bounds in SI; ``low_open``/``high_open`` make them exclusive.
    choices : tuple of str, optional
        The valid values of a text field.
    optional : bool
        ``None`` is a valid value.
    doc : str
        Help text: one sentence, the app's tooltip and the CLI's help.
    quantity : str, optional
        Display quantity of :data:`core.units.DISPLAY` (its SI/US units); default from ``unit``.
    soft : (float, float), optional
        Slider range in SI (inside the bounds).
    step : float, optional
        Slider step in SI.
    label : str, optional
        The app's label (default: the name, capitalised, underscores as spaces).
    cli : str, optional
        Stem of the command-line option, typed in the SI display unit (``"element-mm"`` → ``--element-mm``);
        None: only ``--set``.
    cli_us : str, optional
        Stem of an option typed in the US display unit (``"load-lbf"``), exclusive with ``cli``.
    cli_part : str, optional
        The group of options it belongs to on the command line (default: the section's; the road's bedding
        and contact model are offered unprefixed, apart from the road's ``--road-`` options).
    app : {"basic", "advanced"}, optional
        Where the app shows the field; None: not as a widget of its own.
    form : str, optional
        The app's settings form that holds it (default: the section's).
    widget : str, optional
        The widget's parameter name in that form (default: the field's name).
    shown : optional
        SI value a widget of an optional field shows before a design fills it.
    """
    if isinstance(default, (list, dict)):
        raise TypeError("settings hold immutable defaults")
    if quantity is None:
        quantity = QUANTITY_OF_UNIT.get(unit) if kind in (float, int, "lengths") else None
    if quantity is not None and DISPLAY[quantity][0] != unit:
        raise TypeError(f"quantity {quantity!r} holds values in {DISPLAY[quantity][0]!r}, not {unit!r}")
    if app is not None and app not in APP_PLACES:
        raise TypeError(f"app must be one of {APP_PLACES}, got {app!r}")
    spec = dict(unit=unit, kind=kind, low=low, high=high, low_open=low_open, high_open=high_open,
                choices=choices, optional=optional, doc=doc, quantity=quantity, soft=soft, step=step, label=label,
                cli=cli, cli_us=cli_us, cli_part=cli_part, app=app, form=form, widget=widget, shown=shown)
    return field(default=default, metadata=spec)


#: A number typed within this relative distance of a bound as shown (:func:`typed_bound`, 12 digits) is that bound.
BOUND_TOLERANCE = 1e-11


def typed_bound(bound, scale):
    """A bound as it is shown and typed in a unit of SI size ``scale``: to 12 significant digits.

    ``500 km/h`` is 138.88… m/s, and 138.88… / (1000/3600) is not exactly 500: shown
    and compared to 12 digits it is, so a designer who types the bound gets it.

    Examples
    --------
    >>> from core.units import KMH
    >>> 500 * KMH / KMH == 500, typed_bound(500 * KMH, KMH) == 500
    (False, True)
    """
    return bound if scale == 1.0 else float(f"{bound / scale:.12g}")


def si_value(typed, scale, spec):
    """The SI value of a number typed in a unit of SI size ``scale``: ``typed * scale``, a bound kept exact.

    A value typed equal to a bound as shown (:func:`typed_bound`) is that bound, so a
    round-off of the conversion (the 0.05 mm element as 0.0019685 in, and back as
    4.9999999999999996e-05 m) never puts it outside.

    Examples
    --------
    >>> spec = {"low": 5e-05, "high": 0.02}
    >>> 5e-05 / 0.0254 * 0.0254 == 5e-05, si_value(5e-05 / 0.0254, 0.0254, spec) == 5e-05
    (False, True)
    """
    if scale == 1.0 or isinstance(typed, bool) or not isinstance(typed, (int, float)):
        return typed
    for bound in ("low", "high"):
        value = spec.get(bound)
        if value is not None and math.isclose(typed, typed_bound(value, scale), rel_tol=BOUND_TOLERANCE):
            return value
    return typed * scale


def label_of(name, spec):
    """The label a field is shown with ("Element size"), without its unit."""
    return spec.get("label") or name.replace("_", " ").capitalize()


def _number(where, value, spec):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TreadexError(f"{where}: expected a number, got {describe(value)}")
    value = int(value) if spec["kind"] is int else float(value)
    if not math.isfinite(value):
        raise TreadexError(f"{where}: must be finite, got {value!r}")
    unit = f" {spec['unit']}" if spec["unit"] else ""
    rule = range_rule(value, spec["low"], spec["high"], spec["low_open"], spec["high_open"], unit)
    if rule:
        raise TreadexError(f"{where}: {rule}, got {value!r}{unit}")
    return value


def range_rule(value, low, high, low_open=False, high_open=False, unit=""):
    """The range rule ``value`` breaks ("must lie in [1, 1e+06] N"), or None when it keeps it.

    ``low``/``high`` None: no bound on that side; ``unit`` is appended as given (" N").
    """
    below = low is not None and (value < low or (low_open and value == low))
    above = high is not None and (value > high or (high_open and value == high))
    if not (below or above):
        return None
    if low is not None and high is not None:
        left, right = "(" if low_open else "[", ")" if high_open else "]"
        return f"must lie in {left}{low:g}, {high:g}{right}{unit}"
    if below:
        return f"must be {'>' if low_open else '>='} {low:g}{unit}"
    return f"must be {'<' if high_open else '<='} {high:g}{unit}"


def coerce(where, value, spec):
    """``value`` checked and converted for a field of this ``spec`` (TreadexError naming ``where``)."""
    if value is None:
        if spec["optional"]:
            return None
        raise TreadexError(f"{where}: must be given, got None")
    kind = spec["kind"]
    if kind is float:
        return _number(where, value, spec)
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            else:
                raise TreadexError(f"{where}: expected an integer, got {describe(value)}")
        return _number(where, int(value), spec)
    if kind is bool:
        if not isinstance(value, (bool, np.bool_)):
            raise TreadexError(f"{where}: expected true or false, got {describe(value)}")
        return bool(value)
    if kind is str:
        if not isinstance(value, str):
            raise TreadexError(f"{where}: expected text, got {describe(value)}")
        if spec["choices"] is not None and value not in spec["choices"]:
            raise TreadexError(f"{where}: {value!r} is not one of {', '.join(map(str, spec['choices']))}")
        return value
    if kind == "file":
        if not isinstance(value, EmbeddedFile):
            raise TreadexError(f"{where}: expected an EmbeddedFile, got {describe(value)}")
        return value
    if kind == "annotations":
        from .tread.regions import Annotation, parse_annotations

        if isinstance(value, (list, tuple)) and all(isinstance(a, Annotation) for a in value):
            return tuple(value)
        return parse_annotations(list(value) if isinstance(value, tuple) else value, source=where)
    if kind == "strokes":
        from .tread.corrections import parse_strokes

        return parse_strokes(value, source=where)
    if kind == "lengths":
        if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple, np.ndarray)):
            raise TreadexError(f"{where}: expected a list of lengths, got {describe(value)}")
        values = tuple(_number(f"{where}[{i}]", v, dict(spec, low=0.0, low_open=True)) for i, v in enumerate(value))
        if not values:
            raise TreadexError(f"{where}: expected at least one length, got an empty list")
        return values
    if kind == "mapping":
        return parse_mapping(where, value)
    if kind == "probes":
        if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)):
            raise TreadexError(f"{where}: expected a list of [row, column] pairs, got {describe(value)}")
        probes = []
        for i, probe in enumerate(value):
            if isinstance(probe, (str, bytes)) or not isinstance(probe, (list, tuple)) or len(probe) != 2:
                raise TreadexError(f"{where}[{i}]: expected [row, column], got {describe(probe)}")
            cell = tuple(coerce(f"{where}[{i}]", v, dict(spec, kind=int, low=0, optional=False)) for v in probe)
            if cell not in probes:
                probes.append(cell)
        return tuple(probes)
    if isinstance(kind, type) and dataclasses.is_dataclass(kind):
        if not isinstance(value, kind):
            raise TreadexError(f"{where}: expected a {kind.__name__}, got {describe(value)}")
        return value
    raise TypeError(f"unknown setting kind {kind!r}")


class FrozenMapping(Mapping):
    """An immutable, hashable mapping of names to text: the value of a ``"mapping"`` field (``tread.layers``).

    Examples
    --------
    >>> roles = FrozenMapping({"TREAD": "contact", "GROOVE": "void"})
    >>> roles["GROOVE"], dict(roles) == {"TREAD": "contact", "GROOVE": "void"}, str(roles)
    ('void', True, 'TREAD=contact,GROOVE=void')
    """

    def __init__(self, items=()):
        self._items = tuple((str(k), str(v)) for k, v in (items.items() if isinstance(items, Mapping) else items))
        self._lookup = dict(self._items)

    def __getitem__(self, key):
        return self._lookup[key]

    def __iter__(self):
        return iter(self._lookup)

    def __len__(self):
        return len(self._lookup)

    def __hash__(self):
        return hash(frozenset(self._lookup.items()))

    def __eq__(self, other):
        return isinstance(other, Mapping) and dict(self._lookup) == dict(other)

    def __repr__(self):
        return f"FrozenMapping({self._lookup!r})"

    def __str__(self):
        return ",".join(f"{k}={v}" for k, v in self._lookup.items())


def parse_mapping(where, value):
    """A mapping of names to text from a mapping or from ``"KEY=VALUE,KEY=VALUE"`` (a :class:`FrozenMapping`).

    Examples
    --------
    >>> dict(parse_mapping("tread.layers", "TREAD=contact, TIEBAR=rib:0.6"))
    {'TREAD': 'contact', 'TIEBAR': 'rib:0.6'}
    """
    if isinstance(value, str):
        pairs = []
        for part in (p.strip() for p in value.split(",")):
            key, sign, text = part.partition("=")
            if not sign or not key.strip() or not text.strip():
                raise TreadexError(f"{where}: expected KEY=VALUE pairs separated by commas, got {value!r}")
            pairs.append((key.strip(), text.strip()))
        value = dict(pairs)
    if not isinstance(value, Mapping):
        raise TreadexError(f"{where}: expected a mapping of names to text, got {describe(value)}")
    if not value:
        raise TreadexError(f"{where}: expected at least one entry, got an empty mapping")
    for key, text in value.items():
        if not isinstance(key, str) or not key.strip() or not isinstance(text, str) or not text.strip():
            raise TreadexError(f"{where}: expected names to text, got {key!r}: {describe(text)}")
    return FrozenMapping(value)


@functools.cache
def new_section(cls):
    """A new section of ``cls`` with every field at its default, made once (sections are immutable)."""
    return cls()


class Section:
    """Checks every field on construction; JSON in and out; dotted replacement."""

    #: The section's name in a design ("road"); "" for a nested section, whose errors name only the field.
    _name = ""

    def __post_init__(self):
        for f in dataclasses.fields(self):
            if f.metadata:
                where = f"{self._name}.{f.name}" if self._name else f.name
                object.__setattr__(self, f.name, coerce(where, getattr(self, f.name), f.metadata))
        self._check()

    def _check(self):
        """Rules between fields (subclasses)."""

    def to_dict(self, embed=True, default=None, complete=False):
        """The section as plain JSON values (files as base64 records, or name and SHA-256 only).

        The canonical form has one rule: a field at its default is left out (a nested
        section holds only its fields that differ), so a file and a design key say only
        what the design changes. ``default`` is the section to compare with (a new one of
        this type); ``complete`` writes every field.
        """
        default = new_section(type(self)) if default is None and not complete else default
        out = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if complete:
                if isinstance(value, Section):
                    out[f.name] = value.to_dict(embed, complete=True)
                else:
                    out[f.name] = encode(value, embed)
                continue
            base = getattr(default, f.name)
            if value == base:
                continue
            out[f.name] = value.to_dict(embed, default=base) if isinstance(value, Section) else encode(value, embed)
        return out

    @classmethod
    def from_dict(cls, data, where=None, default=None):
        """The section of a project file's JSON values, every setting checked.

        A field left out takes its value from ``default`` (a new section of this type; a
        nested section's default is its parent's): the reverse of :meth:`to_dict`.
        """
        where = where or cls._name
        if not isinstance(data, dict):
            raise TreadexError(f"{where}: expected an object of settings, got {describe(data)}")
        names = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - set(names))
        if unknown:
            raise TreadexError(f"{where}: unknown setting {unknown[0]!r}; valid: {', '.join(names)}")
        values = {}
        for key, value in data.items():
            kind = names[key].metadata.get("kind") if names[key].metadata else None
            if isinstance(kind, type) and issubclass(kind, Section) and value is not None:
                base = getattr(default, key) if default is not None else names[key].default
                values[key] = kind.from_dict(value, f"{where}.{key}", default=base)
            else:
                values[key] = decode(value, kind, f"{where}.{key}", names[key])
        try:
            return dataclasses.replace(default, **values) if default is not None else cls(**values)
        except TreadexError as exc:
            raise TreadexError(_prefixed(str(exc), cls._name, where)) from None


def _prefixed(message, name, where):
    """A section's error (``name.field: …`` or ``name: …``) named with the caller's path ``where``.

    Examples
    --------
    >>> _prefixed("tread.width: must be > 0", "tread", "p.json.tread")
    'p.json.tread.width: must be > 0'
    >>> _prefixed("tire_size: expected an ISO metric size", "tread", "p.json.tread")
    'p.json.tread: tire_size: expected an ISO metric size'
    """
    if where == name:
        return message
    if not name:
        return f"{where}.{message}"
    if message.startswith((name + ".", name + ":")):
        return where + message[len(name):]
    return f"{where}: {message}"


def encode(value, embed):
    if isinstance(value, (EmbeddedFile, Section)):
        return value.to_dict(embed)
    if isinstance(value, FrozenMapping):
        return dict(value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: encode(getattr(value, f.name), embed) for f in dataclasses.fields(value)}
    if isinstance(value, tuple):
        from .tread.regions import Annotation

        return [a.to_dict("m") if isinstance(a, Annotation) else encode(a, embed) for a in value]
    return value


def decode(value, kind, where, f):
    if value is None:
        return None
    if kind == "file":
        return EmbeddedFile.from_dict(value, where)
    if kind == "annotations":
        from .tread.regions import parse_annotations

        return parse_annotations(value, source=where)
    if kind == "strokes":
        from .tread.corrections import parse_strokes

        return parse_strokes(value, source=where)
    if kind in ("lengths", "probes") and isinstance(value, list):
        return tuple(tuple(v) if isinstance(v, list) else v for v in value)
    return value


def canonical_digest(value):
    """SHA-256 of the canonical JSON of plain values (sorted keys, exact float repr)."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
