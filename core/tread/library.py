"""The pattern library: named tread patterns shipped in ``patterns/library``.

Each pattern is a PNG and a JSON metadata file (physical size, mode, pitches
or sequence, annotations, provenance) written reproducibly by
``patterns/generate.py``.
"""

import json
from pathlib import Path

from ..errors import TreadexError
from ..units import MILLIMETRE

#: Keys of a metadata file (lengths in mm, the file's unit) → options of the image pipeline (SI).
_LENGTH_KEYS = {"width_mm": "width", "length_mm": "length", "circumference_mm": "circumference"}
_PLAIN_KEYS = ("invert", "threshold", "image_pitch_letters", "pitch_sequence", "tire_size", "method", "deskew",
               "crop")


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
    """Image path and pipeline options (scale, mode, pitches, annotations; SI) of a library pattern."""
    from .regions import parse_annotations

    meta = pattern_metadata(name)
    options = {key: meta[key] for key in _PLAIN_KEYS if meta.get(key) is not None}
    options |= {si: meta[key] * MILLIMETRE for key, si in _LENGTH_KEYS.items() if meta.get(key) is not None}
    if meta.get("image_pitches_mm"):
        options["image_pitches"] = [v * MILLIMETRE for v in meta["image_pitches_mm"]]
    options["depth_map"] = meta.get("mode") == "depth-map"
    options["annotations"] = parse_annotations(meta.get("annotations", []), source=f"{name}.annotations")
    options["name"] = name
    options["source"] = f"library:{name}"
    return meta["image_path"], options


def analyse_pattern(name, **overrides):
    """Build library pattern ``name``: its :class:`~core.tread.pipeline.TreadImageResult`.

    Parameters
    ----------
    name : str
        Library name (see :func:`list_patterns`).
    **overrides
        Options of :func:`core.tread.pipeline.analyse_tread_image` replacing the
        metadata's (e.g. ``element_size=2e-3``, ``rib_factor_law="table"``).

    Examples
    --------
    >>> result = analyse_pattern("block-tiebar", element_size=2e-3)
    >>> sorted({round(r.t, 2) for r in result.regions.regions})
    [0.0, 0.6, 0.95]
    """
    from .pipeline import analyse_tread_file

    path, options = pattern_options(name)
    if "circumference" in overrides or "tire_size" in overrides:
        options.pop("circumference", None)
        options.pop("tire_size", None)
    options.update(overrides)
    return analyse_tread_file(path, **options)


def load_pattern(name, **overrides):
    """The :class:`~core.tread.pattern.TreadPattern` of library pattern ``name``.

    Same options as :func:`analyse_pattern`.

    Examples
    --------
    >>> load_pattern("slick").t_mean
    1.0
    """
    return analyse_pattern(name, **overrides).pattern
