"""The axes of a sweep: a design field (by dotted path) and the values it takes.

An axis is written as the command line and the app take it::

    operating.speed_kmh=40:120:9     9 values from 40 to 120 km/h, both ends included
    road.seed=1,2,3                  a list
    operating.load=4000              one value

The path is a design field (``road.seed``, ``operating.speed``) or a field with a
unit suffix that the designer types in that unit: ``operating.speed_kmh``,
``operating.load_n``, ``road.mpd_mm``, ``compound.modulus_mpa``. The suffix must
match the field's SI unit (``_mm`` only on lengths), and the value becomes SI
with the exact constants of :mod:`core.units`. The dataset keeps the values as
typed, under the name as typed, with their unit.
"""

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..design import Design
from ..design.edit import resolve_path as _resolve_field_path
from ..errors import TreadexError, describe

#: Most values one axis may take (a typing slip like 1:100:100000 is refused, not run).
MAX_AXIS_VALUES = 10_000


@dataclass(frozen=True)
class Axis:
    """One swept field.

    Attributes
    ----------
    name : str
        The path as typed (the dataset's dimension), e.g. ``"operating.speed_kmh"``.
    path : str
        The design field it sets, e.g. ``"operating.speed"``.
    values : tuple
        The values as typed [``unit``].
    scale : float
        SI size of one typed unit (``si = value * scale``).
    unit : str
        Label of the typed unit ("km/h"; the field's SI unit without a suffix).
    """

    name: str
    path: str
    values: tuple
    scale: float = 1.0
    unit: str = ""

    @property
    def si_values(self):
        """The values in SI (integers stay integers)."""
        if self.scale == 1.0:
            return self.values
        return tuple(v * self.scale for v in self.values)

    def __len__(self):
        return len(self.values)


def field_spec(path, design=None):
    """``(kind, SI unit)`` of the design field at a dotted path; TreadexError naming the path if there is none."""
    node = design if design is not None else Design()
    parts = path.split(".")
    spec = None
    for depth, part in enumerate(parts):
        if not dataclasses.is_dataclass(node):
            raise TreadexError(f"{path}: {'.'.join(parts[:depth])} has no fields")
        fields = {f.name: f for f in dataclasses.fields(node)}
        if part not in fields:
            where = ".".join(parts[:depth])
            what = "section" if depth == 0 else "setting"
            raise TreadexError(f"{path}: unknown {what}{' of ' + where if where else ''}; "
                               f"valid: {', '.join(fields)}")
        spec = fields[part].metadata
        node = getattr(node, part)
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        names = ", ".join(f.name for f in dataclasses.fields(node))
        raise TreadexError(f"{path}: is a whole section; sweep one of its fields ({names})")
    return spec["kind"], spec["unit"]


def resolve_path(name, design=None):
    """``(path, scale, unit)`` of an axis name: :func:`core.design.edit.resolve_path`, an empty name named as ``vary``.

    Examples
    --------
    >>> resolve_path("road.mpd_mm")
    ('road.mpd', 0.001, 'mm')
    """
    if not isinstance(name, str) or not name.strip():
        raise TreadexError(f"vary: expected a design field path such as road.seed, got {describe(name)}")
    return _resolve_field_path(name)


def parse_values(text, integer=False, where="vary"):
    """The values of ``A:B:K`` (K values from A to B inclusive), ``a,b,c`` or ``a``.

    Examples
    --------
    >>> parse_values("40:120:5")
    (40.0, 60.0, 80.0, 100.0, 120.0)
    >>> parse_values("1,2,3", integer=True)
    (1, 2, 3)
    """
    text = str(text).strip()
    if not text:
        raise TreadexError(f"{where}: no values given (use A:B:K or a,b,c)")
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise TreadexError(f"{where}: expected A:B:K (K values from A to B), got {text!r}")
        start, stop = (_number(p, where, text) for p in parts[:2])
        count = _number(parts[2], where, text)
        if not float(count).is_integer() or count < 1:
            raise TreadexError(f"{where}: K in A:B:K must be a whole number >= 1, got {parts[2].strip()!r}")
        if count > MAX_AXIS_VALUES:
            raise TreadexError(f"{where}: {int(count)} values; at most {MAX_AXIS_VALUES} per axis")
        if count == 1 and start != stop:
            raise TreadexError(f"{where}: one value cannot run from {start:g} to {stop:g} (K must be >= 2)")
        values = np.linspace(start, stop, int(count)).tolist()
    else:
        values = [_number(p, where, text) for p in text.split(",")]
        if len(values) > MAX_AXIS_VALUES:
            raise TreadexError(f"{where}: {len(values)} values; at most {MAX_AXIS_VALUES} per axis")
    if integer:
        if not all(float(v).is_integer() for v in values):
            raise TreadexError(f"{where}: expected whole numbers, got {text!r}")
        values = [int(round(v)) for v in values]
    if len(set(values)) != len(values):
        raise TreadexError(f"{where}: a value is given twice in {text!r}")
    return tuple(values)


def _number(part, where, text):
    try:
        value = float(part)
    except ValueError:
        raise TreadexError(f"{where}: {part.strip()!r} in {text!r} is not a number") from None
    if not math.isfinite(value):
        raise TreadexError(f"{where}: values must be finite, got {part.strip()!r}")
    return value


def parse_axis(text, design=None):
    """An :class:`Axis` from ``path=values`` (module docstring); the path is checked against the design.

    Examples
    --------
    >>> parse_axis("operating.speed_kmh=40:120:3")  # doctest: +NORMALIZE_WHITESPACE
    Axis(name='operating.speed_kmh', path='operating.speed', values=(40.0, 80.0, 120.0),
         scale=0.2777777777777778, unit='km/h')
    """
    if not isinstance(text, str) or "=" not in text:
        raise TreadexError(f"vary: expected PATH=VALUES such as road.seed=1,2,3, got {describe(text)}")
    name, _, values = text.partition("=")
    return make_axis(name, values, design)


def make_axis(name, values, design=None):
    """An :class:`Axis` of a name and its values (text as :func:`parse_values` reads, or a sequence of numbers)."""
    path, scale, unit = resolve_path(name, design)
    kind, _ = field_spec(path, design)
    if kind not in (float, int):
        raise TreadexError(f"{name.strip()}: only numeric fields can be swept "
                           f"(this one is {getattr(kind, '__name__', kind)})")
    where = name.strip()
    if isinstance(values, str):
        parsed = parse_values(values, integer=kind is int, where=where)
    else:
        parsed = parse_values(",".join(repr(float(v)) for v in np.ravel(values)), integer=kind is int, where=where)
    return Axis(where, path, parsed, scale, unit)
