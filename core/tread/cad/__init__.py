"""CAD tread drawings: DXF and SVG outlines by role, on the element grid exactly, one pitch repeated.

The stages, each a module: :mod:`~core.tread.cad.dxf` and :mod:`~core.tread.cad.svg` (read and
flatten, :mod:`~core.tread.cad.pieces`), :mod:`~core.tread.cad.outlines` (join, check, roles,
the pitch), :mod:`~core.tread.cad.band` (the pitches around the band, T and IT) over
:mod:`~core.tread.cad.coverage` (the exact area in every element); :mod:`~core.tread.cad.drawing`
runs them in order.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["band", "coverage", "drawing", "dxf", "library", "outlines", "pieces", "svg"],
    submod_attrs={
        "drawing": ["DRAWING_SUFFIXES", "analyse_tread_drawing", "is_drawing", "read_drawing"],
        "outlines": ["DEFAULT_LAYERS", "PitchOutlines", "parse_role", "pitch_outlines"],
        "band": ["DrawnBand", "drawing_layout", "drawing_on_grid"],
        "coverage": ["cell_areas", "ring_edges"],
        "library": ["drawing_metadata", "list_drawings"],
    },
)
