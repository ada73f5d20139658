"""From a DXF or SVG tread drawing to T and IT: read, outline by role, lay out the pitches, cover the elements.

:func:`analyse_tread_drawing` is what :func:`core.simulation.build_tread` runs for a
design whose tread is a drawing; its result is a
:class:`~core.tread.pipeline.TreadImageResult` whose pixels are the elements and whose
``drawing`` holds the outlines and the band (:class:`~core.tread.cad.band.DrawnBand`).
"""

from pathlib import Path

import numpy as np

from ...errors import TreadexError
from ..grid import DEFAULT_ELEMENT_SIZE, IT_THRESHOLD
from ..rib_factor import rib_factor_law as _law
from .band import drawing_layout, drawing_on_grid
from .outlines import pitch_outlines

#: Suffixes of the drawings treadex reads.
DRAWING_SUFFIXES = (".dxf", ".svg")


def is_drawing(filename):
    """Whether a file name is a CAD drawing's (.dxf or .svg)."""
    return Path(str(filename)).suffix.lower() in DRAWING_SUFFIXES


def read_drawing(path, unit=None, source=None):
    """The pieces of a DXF or SVG file (:class:`~core.tread.cad.pieces.DrawnPieces`), by its suffix."""
    from .dxf import read_dxf
    from .svg import read_svg

    path = Path(path)
    source = source or str(path)
    if not path.is_file():
        raise TreadexError(f"drawing: file not found: {source}")
    if path.stat().st_size == 0:
        raise TreadexError(f"drawing: empty file: {source}")
    suffix = path.suffix.lower()
    if suffix == ".dxf":
        return read_dxf(path, unit, source)
    if suffix == ".svg":
        return read_svg(path, unit, source)
    raise TreadexError(f"drawing: {source} is not a DXF or SVG drawing (suffix {suffix or 'none'!r})")


def analyse_tread_drawing(path, *, layers=None, unit=None, pitch_length=None, element_size=DEFAULT_ELEMENT_SIZE,
                          rib_factor_law=None, it_threshold=IT_THRESHOLD, pitch_sequence=None, pitch_ratios=None,
                          circumference=None, tire_size=None, name="", source=""):
    """T and IT of a tread drawing, its pitch repeated by the sequence around the band.

    Parameters
    ----------
    path : str or path-like
        A ``.dxf`` or ``.svg`` file.
    layers : mapping, optional
        Layer → role (``contact``, ``void``, ``rib:R``; default
        :data:`~core.tread.cad.outlines.DEFAULT_LAYERS`).
    unit : str, optional
        The drawing's unit when the file states none (``mm``, ``cm``, ``m``, ``in``).
    pitch_length : float, optional
        Length of the drawn pitch from its top [m], instead of a PITCH rectangle.
    element_size : float
        Element size [m] (adjusted to tile the band).
    rib_factor_law : str or RibFactorLaw, optional
        T of a non-contacting rib (default ``"paper"``).
    it_threshold : float
        Contact fraction at or above which IT = 1 [-].
    pitch_sequence : str, optional
        Pitch letters around the band; with neither it nor a circumference the drawing is the whole band.
    pitch_ratios : dict, optional
        Length ratio per letter.
    circumference : float, optional
        Band circumference [m]; exclusive with ``tire_size``.
    tire_size : str, optional
        ISO metric size giving the circumference.
    name, source : str
        Metadata (``source`` defaults to the path).

    Returns
    -------
    core.tread.pipeline.TreadImageResult
        With ``method`` ``"drawing"`` and the band in ``drawing``.
    """
    from ..pattern import TreadPattern
    from ..pipeline import TreadImageResult, _circumference, _element_size, _rescaled

    source = source or str(path)
    law = _law(rib_factor_law)
    element, _ = _element_size(element_size)
    outlines = pitch_outlines(read_drawing(path, unit, source), layers, pitch_length)
    layout = drawing_layout(outlines, pitch_sequence, _circumference(circumference, tire_size), pitch_ratios)
    band = drawing_on_grid(outlines, layout, element, law, it_threshold)
    dx, dy = band.element_size
    pattern = TreadPattern(T=band.T, IT=band.IT, dx=dx, dy=dy, name=name, source=source,
                           pitch_lengths=_rescaled(layout.lengths_m, band.T.shape[0] * dx),
                           pitch_sequence=layout.sequence)
    return TreadImageResult(pattern=pattern, contact=band.contact >= it_threshold, pixel_t=band.T.astype(np.float32),
                            pixel_size=(dx, dy), regions=None, threshold=float("nan"), layout=layout,
                            method="drawing", drawing=band)
