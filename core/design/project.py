"""The design as a whole and its project file: one immutable, serialisable description of a result.

A :class:`Design` holds, in SI, the tread source (a library pattern, or image bytes
with their SHA-256) with its segmentation, annotations and pitch layout; the
footprint (parametric, or a measured map's bytes); the road (a generator with its
parameters and seed, or a height file's bytes) and how its heights become the
texture pressure R (a Winkler bedding or an elastic half-space); the operating
point; the compound; the analysis options; the tread section of the FE mechanics; and
the belt that the excitation drives. :func:`core.simulation.simulate` is the one
path from a design to its result, so the same design gives the same numbers in the
app, the command line, the report and scripts.

``Design.to_json()`` / ``Design.from_json()`` *is* the ``.treadex.json`` project
format (version 2; version 1 files, written by the app before designs existed,
are read too). Its canonical form leaves out every field at its default.
``design.key`` is a SHA-256 of that canonical JSON and the input files' bytes.
An uploaded image's segmentation defaults to ``auto`` and is always written; a file
whose upload names no method was written before that, and reads as ``otsu``.
"""

import dataclasses
import functools
import hashlib
import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from .._settings import canonical_digest
from ..errors import TreadexError, describe
from ..jsonfile import parse_json
from ..rich import html_of, text_of
from ..rolling.run import TreadCompound
from .fileformat import FORMAT, MAX_NESTING, MAX_PROJECT_BYTES, VERSION
from .sections import (
    SAVED_UPLOAD_METHOD,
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


@functools.lru_cache(maxsize=64)
def library_image_digest(name, _stamp=None):
    """SHA-256 of a library pattern's image (part of a design's key)."""
    from ..tread.library import pattern_metadata

    return hashlib.sha256(Path(pattern_metadata(name)["image_path"]).read_bytes()).hexdigest()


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

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    def __post_init__(self):
        for name, cls in SECTIONS.items():
            if not isinstance(getattr(self, name), cls):
                raise TreadexError(f"{name}: expected a {cls.__name__}, got {describe(getattr(self, name))}")
        if self.units not in UNIT_SYSTEMS:
            raise TreadexError(f"units: expected 'SI' or 'US', got {describe(self.units)}")

    # ---------------------------------------------------------------- JSON
    def to_dict(self, embed=True):
        """The design as plain JSON values (files as base64 records, or name and SHA-256 only).

        The canonical form: a field at its default is left out, and so is a section
        that holds only defaults (:meth:`core._settings.Section.to_dict`).
        """
        body = {"format": FORMAT, "version": VERSION, "units": self.units}
        for name in SECTIONS:
            values = getattr(self, name).to_dict(embed)
            if values:  # the canonical rule: a section at its default is left out like a field
                body[name] = values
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
            from .v1 import v1_to_v2

            data = v1_to_v2(data, source)
        tread = data.get("tread")
        if isinstance(tread, dict) and tread.get("image") is not None and "method" not in tread:
            # every file since uploads defaulted to auto names an upload's method: one without it keeps its otsu
            data = {**data, "tread": {**tread, "method": SAVED_UPLOAD_METHOD}}
        unknown = sorted(set(data) - {"format", "version", "units", *SECTIONS})
        if unknown:
            raise TreadexError(f"{source}: unknown section {unknown[0]!r}; valid: {', '.join(SECTIONS)}")
        values = {"units": data.get("units", "SI")}
        try:
            for name, section in SECTIONS.items():
                if name in data:
                    values[name] = section.from_dict(data[name], name)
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

    @staticmethod
    def json_schema():
        """The JSON Schema (draft 2020-12) of a project file, from the field declarations (:mod:`core.design.schema`).

        Examples
        --------
        >>> Design.json_schema()["$defs"]["operating"]["properties"]["load"]["maximum"]
        1000000.0
        """
        import copy

        from .schema import project_schema

        return copy.deepcopy(project_schema())

    # ---------------------------------------------------------------- identity
    @cached_property
    def key(self):
        """SHA-256 of the canonical JSON (units aside) and of every input file's bytes."""
        body = self.to_dict(embed=False)
        body.pop("units")
        if self.tread.pattern is not None:  # the library image's bytes, as an uploaded image's are in its record
            body.setdefault("tread", {})["library_image_sha256"] = library_image_digest(self.tread.pattern)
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
        >>> Design().replace("road.colour", 1)  # doctest: +NORMALIZE_WHITESPACE
        Traceback (most recent call last):
        ...
        core.errors.TreadexError: road.colour: unknown setting; valid: kind, mpd, seed, wavelength, amplitude,
        direction, stone_size, coverage, hurst, rolloff, file, file_spacing, file_lateral_spacing, file_unit,
        stiffness, reference_percentile, contact, poisson, contact_element_size
        """
        from .edit import replace

        return replace(self, changes, value)
