"""The design: one immutable, serialisable description of everything that determines a result.

- :mod:`core.design.sections`: the sections, every field declared once with
  :func:`~core._settings.setting` (unit, bounds, label, help, CLI stem, app form);
- :mod:`core.design.project`: :class:`Design`, its project file (``.treadex.json``) and key
  (:mod:`core.design.fileformat`: the file's tag, version and limits);
- :mod:`core.design.v1`: reading version 1 project files;
- :mod:`core.design.edit`: dotted-path edits and the declared fields' table;
- :mod:`core.design.schema`: the JSON Schema of the project file, from the declarations.

Examples
--------
>>> d = Design().replace("road.seed", 3)
>>> d.road.seed, d.operating.load
(3, 4000.0)
>>> Design.from_json(d.to_json()) == d
True
>>> Design.from_json(d.to_json()).key == d.key
True
>>> d.to_dict()["road"]  # the canonical form: only what differs from the defaults
{'seed': 3}
"""

from .._settings import canonical_digest
from ..embedded import EmbeddedFile
from .edit import DeclaredField, design_fields, field_at
from .fileformat import FORMAT, MAX_NESTING, MAX_PROJECT_BYTES, VERSION
from .project import Design, library_image_digest
from .sections import (
    BANDS,
    CONTACT_MODELS,
    LATERAL_PROFILES,
    LONGITUDINAL_PROFILES,
    MAX_DISTANCE,
    MAX_DURATION,
    MAX_FREQUENCY,
    MAX_LOAD,
    MAX_REVOLUTIONS,
    MAX_SEED,
    MAX_SPEED,
    MIN_LOAD,
    MIN_SPEED,
    ROAD_KINDS,
    SECTIONS,
    UNIT_SYSTEMS,
    AnalysisDesign,
    BeltDesign,
    CalculatorDesign,
    FootprintDesign,
    MechanicsDesign,
    OperatingDesign,
    RoadDesign,
    TreadDesign,
)

__all__ = [
    "BANDS", "CONTACT_MODELS", "FORMAT", "LATERAL_PROFILES", "LONGITUDINAL_PROFILES", "MAX_DISTANCE", "MAX_DURATION",
    "MAX_FREQUENCY", "MAX_LOAD", "MAX_NESTING", "MAX_PROJECT_BYTES", "MAX_REVOLUTIONS", "MAX_SEED", "MAX_SPEED",
    "MIN_LOAD", "MIN_SPEED", "ROAD_KINDS", "SECTIONS", "UNIT_SYSTEMS", "VERSION", "AnalysisDesign", "BeltDesign",
    "CalculatorDesign", "DeclaredField", "Design", "EmbeddedFile", "FootprintDesign", "MechanicsDesign",
    "OperatingDesign", "RoadDesign", "TreadDesign", "canonical_digest", "design_fields", "field_at",
    "library_image_digest",
]
