"""The library's CAD drawings: one-pitch DXF and SVG tread drawings in ``patterns/library/drawings``, with their truth.

Each drawing has a JSON record (its file, pitch, description and the role areas computed from
its shapes by closed forms) written by ``patterns/generate.py`` (:mod:`patterns.drawings`).
"""

import json
from pathlib import Path

from ...errors import TreadexError


def drawings_dir():
    """Folder of the library's drawings."""
    from patterns import LIBRARY_DIR

    return Path(LIBRARY_DIR) / "library" / "drawings"


def list_drawings():
    """Names of the library's drawings, sorted.

    Examples
    --------
    >>> list_drawings()
    ['block-tiebar-pitch', 'directional-pitch']
    """
    return sorted(p.stem for p in drawings_dir().glob("*.json"))


def drawing_metadata(name):
    """The record of library drawing ``name``, with ``path`` the drawing file's absolute path."""
    names = list_drawings()
    if name not in names:
        raise TreadexError(f"drawing: unknown library drawing {name!r}; valid: {', '.join(names)}")
    meta = json.loads((drawings_dir() / f"{name}.json").read_text(encoding="utf-8"))
    meta["path"] = str(drawings_dir() / meta["drawing"])
    return meta
