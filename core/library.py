"""The pattern library: named tread patterns shipped in ``patterns/library``.

Each pattern is a PNG and a JSON metadata file (physical size, mode, pitches
or sequence, annotations, provenance) written reproducibly by
``patterns/generate.py``.
"""

import json
from pathlib import Path

from .errors import TreadexError

#: Keys of a metadata file that become options of the image pipeline.
_OPTION_KEYS = (
    "width_mm",
    "length_mm",
    "invert",
    "threshold",
    "image_pitches_mm",
    "image_pitch_letters",
    "pitch_sequence",
    "tire_size",
    "circumference_mm",
)


def library_dir():
    """Folder of the library's PNG and JSON files."""
    from patterns import LIBRARY_DIR

    return Path(LIBRARY_DIR) / "library"


def list_patterns():
    """Names of the library patterns, sorted.

    Examples
    --------
    >>> "slick" in list_patterns()
    True
    """
    return sorted(p.stem for p in library_dir().glob("*.json"))


def pattern_metadata(name):
    """The metadata dict of library pattern ``name``.

    Raises
    ------
    TreadexError
        For an unknown name (the message lists the valid ones).
    """
    names = list_patterns()
    if name not in names:
        raise TreadexError(f"pattern: unknown library pattern {name!r}; valid: {', '.join(names)}")
    path = library_dir() / f"{name}.json"
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise TreadexError(f"pattern: {path} is not valid JSON: {exc}") from None
    meta["image_path"] = str(library_dir() / meta.get("image", f"{name}.png"))
    return meta


def pattern_options(name):
    """Image path and pipeline options (scale, mode, pitches, annotations) of a library pattern."""
    from .tread_regions import parse_annotations

    meta = pattern_metadata(name)
    options = {key: meta[key] for key in _OPTION_KEYS if meta.get(key) is not None}
    options["depth_map"] = meta.get("mode") == "depth-map"
    options["annotations"] = parse_annotations(meta.get("annotations", []), source=f"{name}.annotations")
    options["name"] = name
    options["source"] = f"library:{name}"
    return meta["image_path"], options


def analyse_pattern(name, **overrides):
    """Build library pattern ``name``: its :class:`~core.tread_pipeline.TreadImageResult`.

    Parameters
    ----------
    name : str
        Library name (see :func:`list_patterns`).
    **overrides
        Options of :func:`core.tread_pipeline.analyse_tread_image` replacing the
        metadata's (e.g. ``element_mm=2``, ``rib_factor_law="table"``).

    Examples
    --------
    >>> result = analyse_pattern("block-tiebar", element_mm=2)
    >>> sorted({round(r.t, 2) for r in result.regions.regions})
    [0.0, 0.6, 0.95]
    """
    from .tread_pipeline import analyse_tread_file

    path, options = pattern_options(name)
    if "circumference_mm" in overrides or "tire_size" in overrides:
        options.pop("circumference_mm", None)
        options.pop("tire_size", None)
    options.update(overrides)
    return analyse_tread_file(path, **options)


def load_pattern(name, **overrides):
    """The :class:`~core.tread_pattern.TreadPattern` of library pattern ``name``.

    Same options as :func:`analyse_pattern`.

    Examples
    --------
    >>> load_pattern("slick").t_mean
    1.0
    """
    return analyse_pattern(name, **overrides).pattern
