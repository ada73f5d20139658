"""The road surface: height fields h(x, y) [m] on the element grid.

A :class:`RoadSurface` holds ``heights[row, col]``: row 0 is the first road row
the tire reaches and rows run along the road (x, spacing dx); columns are
lateral (y, spacing dy), centred on the road axis. Every value is the area
average of the surface over its element. The generators are in
:mod:`core.road.generators`, the file readers in :mod:`core.road.files`.
"""

import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

import numpy as np

from .. import _checks
from ..budget import ROAD_BYTES_PER_ELEMENT
from ..errors import TreadexError, TreadexWarning
from ..grid import GridCoordinates
from ..rich import html_of, text_of
from .texture import mean_profile_depth, texture_statistics


class RoadWarning(TreadexWarning):
    """A road was built, but with an approximation the user should know about."""


class ExtrudedProfileWarning(RoadWarning):
    """A 1-D profile was copied across the width: the road has no lateral texture."""


@dataclass(frozen=True, eq=False)  # holds arrays: compare fields explicitly
class RoadSurface(GridCoordinates):
    """Road heights on the element grid (row 0 = first road row reached), SI.

    Its coordinates (``shape``, ``x`` from the road start, ``y`` from the road axis,
    ``length``, ``width``) are those of :class:`~core.grid.GridCoordinates`.
    """

    grid_array = "heights"
    rows_from = "band"

    heights: np.ndarray  #: surface height h[row, col] [m]
    dx: float  #: element length along the road [m]
    dy: float  #: element width [m]
    parameters: Mapping = field(default_factory=dict)  #: how the road was made
    warnings: tuple = ()  #: approximations made (e.g. a 1-D profile extruded)

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    def __post_init__(self):
        heights = _checks.as_finite_array("heights", self.heights)
        if heights.ndim != 2:
            raise TreadexError(f"heights: must be a 2-D [row, column] array, got shape {heights.shape}")
        object.__setattr__(self, "heights", _checks.readonly(heights))
        object.__setattr__(self, "dx", _checks.positive_scalar("dx", self.dx, "m"))
        object.__setattr__(self, "dy", _checks.positive_scalar("dy", self.dy, "m"))
        object.__setattr__(self, "parameters", MappingProxyType(dict(self.parameters)))
        object.__setattr__(self, "warnings", tuple(str(w) for w in self.warnings))

    def statistics(self):
        """ISO 13473-1 MPD, ETD and RMS of the longitudinal profiles (see :mod:`core.road.texture`)."""
        return texture_statistics(self.heights, self.dx)


def coarsen_road(road, sx, sy):
    """The road on elements of sx × sy of its cells: each element the mean of its cells [m].

    Heights are area averages, so the mean of a block of cells is the area average
    over the element. Rows or columns left over at the far end and side (fewer than
    sx or sy) are dropped. Used when the half-space contact grid is finer than the
    element grid: the road is built on the contact grid and the elements hold its
    averages.

    Parameters
    ----------
    road : RoadSurface
        The road on the fine grid.
    sx, sy : int
        Cells per element along and across the road [-], ≥ 1.

    Returns
    -------
    RoadSurface
        On elements of sx·dx × sy·dy, with the same parameters and warnings.

    Examples
    --------
    >>> fine = RoadSurface(np.arange(16.0).reshape(4, 4) * 1e-3, 0.5e-3, 0.5e-3)
    >>> coarse = coarsen_road(fine, 2, 2)
    >>> coarse.shape, coarse.dx, (coarse.heights * 1e3).round(9).tolist()   # [mm]
    ((2, 2), 0.001, [[2.5, 4.5], [10.5, 12.5]])
    """
    sx, sy = int(sx), int(sy)
    if sx < 1 or sy < 1:
        raise TreadexError(f"subdivision: expected cells per element >= 1, got {sx} x {sy}")
    if (sx, sy) == (1, 1):
        return road
    rows, cols = road.shape[0] // sx, road.shape[1] // sy
    if rows == 0 or cols == 0:
        raise TreadexError(f"road: {road.shape[0]} x {road.shape[1]} cells hold no element of {sx} x {sy} cells")
    heights = np.asarray(road.heights)[: rows * sx, : cols * sy].reshape(rows, sx, cols, sy).mean(axis=(1, 3))
    return RoadSurface(heights, road.dx * sx, road.dy * sy, road.parameters, road.warnings)


def _grid(length, width, element_size, element_width):
    length = _checks.positive_scalar("length", length, "m")
    width = _checks.positive_scalar("width", width, "m")
    dx = _checks.positive_scalar("element_size", element_size, "m")
    dy = dx if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    _checks.grid_size("road", length / dx, width / dy, ROAD_BYTES_PER_ELEMENT)
    rows, cols = int(math.ceil(length / dx - 1e-9)), int(math.ceil(width / dy - 1e-9))
    if length < dx or width < dy:
        raise TreadexError(
            f"road: {length * 1e3:g} x {width * 1e3:g} mm is smaller than one element "
            f"({dx * 1e3:g} x {dy * 1e3:g} mm)"
        )
    return rows, cols, dx, dy


def _scale_to_mpd(heights, dx, mpd, name):
    """Scale heights so their ISO MPD is exactly ``mpd`` (MPD is positively homogeneous)."""
    if mpd is None:
        return heights
    mpd = _checks.positive_scalar("mpd", mpd, "m")
    natural = mean_profile_depth(heights, dx)
    if natural <= 0:
        raise TreadexError(f"{name}: the generated surface is flat, it cannot be scaled to MPD {mpd * 1e3:g} mm")
    return heights * (mpd / natural)


def required_length(rolled_distance, patch_length):
    """Road length a roll needs: rolled distance + one patch length [m]."""
    return float(rolled_distance) + float(patch_length)


def check_length(available, needed, what="road", why=""):
    """Raise TreadexError unless ``available`` ≥ ``needed`` [m]; ``why`` says what needs that length."""
    if available < needed * (1 - 1e-9):
        reason = f" ({why})" if why else ""
        raise TreadexError(f"{what}: {available:.6g} m long, shorter than the {needed:.6g} m needed{reason}")


def patch_heights(road, n_rows, n_cols, start_row=0):
    """Road heights under a patch in footprint orientation (row 0 = leading edge).

    The patch covers road rows ``start_row … start_row + n_rows − 1``; rolling
    forward, its leading edge is over the farthest of them, so the rows are
    reversed. The columns are centred on the road axis.

    Parameters
    ----------
    road : RoadSurface
        The road.
    n_rows, n_cols : int
        Patch grid shape.
    start_row : int, default 0
        First road row under the trailing edge (rolled distance / dx).

    Returns
    -------
    numpy.ndarray
        Heights [m], shape (n_rows, n_cols).
    """
    n_rows, n_cols, start_row = int(n_rows), int(n_cols), int(start_row)
    rows, cols = road.shape
    if start_row < 0:
        raise TreadexError(f"start_row: must be >= 0, got {start_row}")
    check_length(rows * road.dx, (start_row + n_rows) * road.dx, why="the patch rows from the start row")
    if n_cols > cols:
        raise TreadexError(f"road: {road.width * 1e3:g} mm wide, narrower than the {n_cols * road.dy * 1e3:g} mm patch")
    first = (cols - n_cols) // 2
    return np.asarray(road.heights[start_row : start_row + n_rows, first : first + n_cols])[::-1]
