"""The JSON Schema (draft 2020-12) of a ``.treadex.json`` project file, generated from the field declarations.

Every field's schema comes from its :func:`~core._settings.setting`: its JSON type
(``null`` too where the field is optional), its SI unit in the description, its
bounds as ``minimum``/``exclusiveMinimum``/``maximum``/``exclusiveMaximum``, its
choices as ``enum`` and its default. A project that the design refuses for a bound
or a choice does not validate; rules between fields (one run length, one tread
source) are the design's and are not repeated here. Version 1 files (written by the
app before designs existed) validate against the version 1 branch, whose settings
are the ones :mod:`core.design.v1` translates.

Examples
--------
>>> schema = project_schema()
>>> schema["$schema"]
'https://json-schema.org/draft/2020-12/schema'
>>> road = schema["$defs"]["road"]["properties"]
>>> road["mpd"]["exclusiveMinimum"], road["mpd"]["maximum"], road["mpd"]["default"]
(0.0, 0.05, 0.0008)
"""

import dataclasses
import functools

from .._settings import Section, encode, new_section
from ..units import DISPLAY

_NUMBER = {"type": "number"}
#: The record of an embedded input file (:class:`core.embedded.EmbeddedFile`).
FILE_SCHEMA = {
    "type": "object",
    "description": "An input file's bytes: its name, SHA-256 (checked on reading) and base64 content.",
    "properties": {"filename": {"type": "string"}, "sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
                   "base64": {"type": "string"}},
    "required": ["sha256", "base64"],
    "additionalProperties": False,
}
_POINT = {"type": "array", "items": _NUMBER, "minItems": 2, "maxItems": 2}
_STRUCTURED = {
    "file": FILE_SCHEMA,
    "annotations": {
        "type": "array",
        "items": {"type": "object", "properties": {"at_m": _POINT, "at_mm": _POINT,
                                                   "rib_height_ratio": {"type": "number", "minimum": 0, "maximum": 1},
                                                   "note": {"type": "string"}},
                  "required": ["rib_height_ratio"], "additionalProperties": False},
    },
    "strokes": {
        "type": "array",
        "items": {"type": "object", "properties": {"mode": {"enum": ["paint", "erase"]},
                                                   "width": {"type": "number", "exclusiveMinimum": 0},
                                                   "points": {"type": "array", "items": _POINT, "minItems": 1}},
                  "required": ["mode", "width", "points"], "additionalProperties": False},
    },
    "lengths": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}, "minItems": 1},
    "mapping": {"type": "object", "additionalProperties": {"type": "string", "minLength": 1}, "minProperties": 1},
    "probes": {"type": "array", "items": {"type": "array", "items": {"type": "integer", "minimum": 0},
                                          "minItems": 2, "maxItems": 2}},
}
_JSON_TYPES = {float: "number", int: "integer", bool: "boolean", str: "string"}


def field_schema(spec, default=None):
    """The schema of one field from its declaration ``spec`` (a :func:`~core._settings.setting`'s metadata).

    Examples
    --------
    >>> from core.design import field_at
    >>> field_schema(field_at("tread.it_threshold").spec, 0.5)["exclusiveMinimum"]
    0.0
    """
    kind = spec["kind"]
    if isinstance(kind, type) and issubclass(kind, Section):
        return section_schema(kind, default)
    if kind in _STRUCTURED:
        schema = dict(_STRUCTURED[kind])
    else:
        schema = {"type": _JSON_TYPES[kind]}
        if spec["choices"] is not None:
            schema["enum"] = list(spec["choices"])
        for bound, open_, closed_key, open_key in (("low", "low_open", "minimum", "exclusiveMinimum"),
                                                   ("high", "high_open", "maximum", "exclusiveMaximum")):
            if spec[bound] is not None:
                schema[open_key if spec[open_] else closed_key] = spec[bound]
    if spec["optional"]:
        if "type" in schema:
            schema["type"] = [schema["type"], "null"]
        if "enum" in schema:
            schema["enum"] = schema["enum"] + [None]
    unit = DISPLAY[spec["quantity"]][0] if spec["quantity"] else spec["unit"]
    schema["description"] = spec["doc"] + (f" [{unit}]" if unit else "")
    if default is not None or spec["optional"]:
        schema["default"] = encode(default, False)
    return schema


def section_schema(cls, default=None):
    """The schema of a section: an object of its declared fields, no others, each optional in the file."""
    default = new_section(cls) if default is None else default
    properties = {}
    for f in dataclasses.fields(cls):
        if f.metadata:
            properties[f.name] = field_schema(f.metadata, getattr(default, f.name))
    schema = {"type": "object", "properties": properties, "additionalProperties": False}
    if cls.__doc__:
        schema["description"] = cls.__doc__.strip().splitlines()[0]
    return schema


@functools.cache
def project_schema():
    """The JSON Schema of a project file (cached: treat it as read-only)."""
    from .fileformat import FORMAT, VERSION
    from .sections import SECTIONS, UNIT_SYSTEMS
    from .v1 import _FIELDS as V1_SETTINGS

    defs = {name: section_schema(cls) for name, cls in SECTIONS.items()}
    current = {
        "type": "object",
        "properties": {"format": {"const": FORMAT}, "version": {"const": VERSION},
                       "units": {"enum": list(UNIT_SYSTEMS), "default": "SI",
                                 "description": "How the app and reports show the values (presentation only)."},
                       **{name: {"$ref": f"#/$defs/{name}"} for name in SECTIONS}},
        "required": ["format", "version"],
        "additionalProperties": False,
    }
    legacy = {
        "type": "object",
        "description": "Version 1: the app's settings per sidebar section, read and translated to version 2.",
        "properties": {
            "format": {"const": FORMAT}, "version": {"const": 1}, "units": {"enum": list(UNIT_SYSTEMS)},
            "settings": {"type": "object", "additionalProperties": False,
                         "properties": {section: {"type": "object", "additionalProperties": False,
                                                  "properties": {name: {} for name in names}}
                                        for section, names in V1_SETTINGS.items()}},
            "annotations": {"type": "array"},
            "files": {"type": "object", "additionalProperties": FILE_SCHEMA},
        },
        "required": ["format", "version"],
        "additionalProperties": False,
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "treadex project",
        "description": "A treadex design: everything that determines a result, in SI. A field left out takes its "
                       "default.",
        "oneOf": [current, legacy],
        "$defs": defs,
    }
