"""The machinery of a design's sections: fields with units and ranges, checked on construction, to and from JSON.

A section is a frozen dataclass whose fields are made with :func:`setting` (unit,
type, range, choices, doc). :class:`Section` checks and converts every field when
a section is made (a one-line :class:`~core.errors.TreadexError` naming
``section.field`` and the value), and writes and reads its JSON values.
"""

import dataclasses
import hashlib
import json
import math
from dataclasses import field

import numpy as np

from .embedded import EmbeddedFile
from .errors import TreadexError, describe
from .tread.regions import Annotation, parse_annotations


def setting(default, unit="", kind=float, low=None, high=None, low_open=False, high_open=False, choices=None,
            optional=False, doc=""):
    """A design field with its unit, type and valid range (checked whenever a design is made)."""
    spec = dict(unit=unit, kind=kind, low=low, high=high, low_open=low_open, high_open=high_open,
                choices=choices, optional=optional, doc=doc)
    if isinstance(default, (list, dict)):
        raise TypeError("settings hold immutable defaults")
    return field(default=default, metadata=spec)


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


class Section:
    """Checks every field on construction; JSON in and out; dotted replacement."""

    _name = ""

    def __post_init__(self):
        for f in dataclasses.fields(self):
            if f.metadata:
                object.__setattr__(self, f.name, coerce(f"{self._name}.{f.name}", getattr(self, f.name), f.metadata))
        self._check()

    def _check(self):
        """Rules between fields (subclasses)."""

    def to_dict(self, embed=True):
        """The section as plain JSON values (files as base64 records, or name and SHA-256 only)."""
        out = {}
        for f in dataclasses.fields(self):
            out[f.name] = encode(getattr(self, f.name), embed)
        return out

    @classmethod
    def from_dict(cls, data, where=None):
        """The section of a project file's JSON values, every setting checked."""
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
            values[key] = decode(value, kind, f"{where}.{key}", names[key])
        try:
            return cls(**values)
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
    if message.startswith((name + ".", name + ":")):
        return where + message[len(name):]
    return f"{where}: {message}"


def encode(value, embed):
    if isinstance(value, (EmbeddedFile, Section)):
        return value.to_dict(embed)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: encode(getattr(value, f.name), embed) for f in dataclasses.fields(value)}
    if isinstance(value, tuple):
        return [a.to_dict("m") if isinstance(a, Annotation) else encode(a, embed) for a in value]
    return value


def decode(value, kind, where, f):
    if value is None:
        return None
    if kind == "file":
        return EmbeddedFile.from_dict(value, where)
    if kind == "annotations":
        return parse_annotations(value, source=where)
    if kind == "strokes":
        from .tread.corrections import parse_strokes

        return parse_strokes(value, source=where)
    if isinstance(kind, type) and issubclass(kind, Section):
        return kind.from_dict(value, where)
    if isinstance(kind, type) and dataclasses.is_dataclass(kind):
        return dataclass_from_dict(kind, value, where)
    if kind is None:  # a plain dataclass field (the compound, the FE section)
        return value
    if kind in ("lengths", "probes") and isinstance(value, list):
        return tuple(tuple(v) if isinstance(v, list) else v for v in value)
    return value


def dataclass_from_dict(cls, data, where):
    """A plain frozen dataclass of numbers (the compound, the FE section) from JSON, type-checked."""
    if not isinstance(data, dict):
        raise TreadexError(f"{where}: expected an object of settings, got {describe(data)}")
    names = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise TreadexError(f"{where}: unknown setting {unknown[0]!r}; valid: {', '.join(names)}")
    for key, value in data.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TreadexError(f"{where}.{key}: expected a number, got {describe(value)}")
    try:
        return cls(**data)
    except TreadexError as exc:
        raise TreadexError(f"{where}.{exc}" if not str(exc).startswith(where) else str(exc)) from None


def canonical_digest(value):
    """SHA-256 of the canonical JSON of plain values (sorted keys, exact float repr)."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
