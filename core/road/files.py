"""Road height files: CSV (grid, x,y,z or x,z profile), ``.npy`` and OpenCRG ``.crg``.

:func:`read_height_file` reads the heights (``.npy`` is numeric and never unpickled);
:func:`load_road` area-averages them onto the element grid. 1-D profiles are
extruded laterally (:func:`road_from_profile`) with an
:class:`~core.road.surface.ExtrudedProfileWarning`, recorded in ``RoadSurface.warnings``.

References
----------
.. [1] ASAM OpenCRG 1.2 file format (KRBI/KDBI binary, LRFI/LDFI text).
"""

import math
import warnings
from pathlib import Path

import numpy as np

from .. import _checks
from ..budget import ROAD_BYTES_PER_ELEMENT
from ..errors import TreadexError
from ..grid import resample
from .surface import ExtrudedProfileWarning, RoadSurface, check_length


def _grid_spacing(name, values, unit):
    values = np.unique(values)
    if values.size < 2:
        return values * unit, None
    steps = np.diff(values)
    if not np.allclose(steps, steps[0], rtol=1e-6, atol=0):
        raise TreadexError(f"{name}: coordinates are not evenly spaced (steps {steps.min():g} to {steps.max():g})")
    return values * unit, float(steps[0] * unit)


def _read_csv(path, unit):
    """(values, dx, dy): a grid (2-D, no header), x,y,z columns, or a profile (1 column, or x,z)."""
    import pandas as pd

    try:
        with open(path, encoding="utf-8") as stream:
            first = stream.readline()
            stream.read()  # the whole file is text, not only its first line
    except UnicodeDecodeError:
        raise TreadexError(f"{path}: not a CSV file (not UTF-8 text)") from None
    cells = [c.strip().lower() for c in first.split(",")]
    has_header = all(c and not _is_number(c) for c in cells)  # a mixed row is a broken grid
    if not has_header:
        values = _checks.read_csv_grid(path) * unit
        return (values[:, 0], None, None) if values.shape[1] == 1 else (values, None, None)
    try:
        table = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise TreadexError(f"{path}: cannot read CSV: {str(exc).splitlines()[0]}") from None
    _checks.complete_table(str(path), table)
    columns = {str(c).strip().lower(): c for c in table.columns}
    try:
        numbers = {k: pd.to_numeric(table[c]).to_numpy(dtype=float) for k, c in columns.items()}
    except (ValueError, TypeError):
        raise TreadexError(f"{path}: CSV columns {list(columns)} hold non-numbers") from None
    for key, column in numbers.items():
        _checks.as_finite_array(f"{path} column {key!r}", column)
    height = next((k for k in ("z", "h", "height") if k in numbers), None)
    if height is None or "x" not in numbers:
        raise TreadexError(f"{path}: CSV header must name x,y,z (grid points) or x,z (profile), got {list(columns)}")
    x_values, dx = _grid_spacing(f"{path} x", numbers["x"], unit)
    if "y" not in numbers:  # x,z profile
        order = np.argsort(numbers["x"])
        if x_values.size != numbers["x"].size:
            raise TreadexError(f"{path}: profile x values repeat")
        return numbers[height][order] * unit, dx, None
    y_values, dy = _grid_spacing(f"{path} y", numbers["y"], unit)
    ix = np.searchsorted(x_values, numbers["x"] * unit)
    iy = np.searchsorted(y_values, numbers["y"] * unit)
    grid = np.full((x_values.size, y_values.size), np.nan)
    grid[ix, iy] = numbers[height] * unit
    counts = np.zeros(grid.shape, dtype=int)
    np.add.at(counts, (ix, iy), 1)
    if np.any(counts != 1):
        missing, repeated = int(np.sum(counts == 0)), int(np.sum(counts > 1))
        raise TreadexError(
            f"{path}: x,y,z points are not a full grid ({missing} grid points missing, {repeated} repeated)"
        )
    return grid, dx, dy


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def _read_npy(path, unit):
    with open(path, "rb") as handle:
        if handle.read(6) != b"\x93NUMPY":  # numpy would take any other file for a pickle
            raise TreadexError(f"{path}: not a .npy file (no NumPy header)")
    try:
        values = np.load(path, allow_pickle=False)
    except ValueError as exc:
        if "allow_pickle" in str(exc):
            raise TreadexError(f"{path}: .npy holds Python objects; "
                               "only numeric arrays are read (no pickles)") from None
        raise TreadexError(f"{path}: not a readable .npy file: {str(exc).splitlines()[0]}") from None
    if not isinstance(values, np.ndarray) or values.dtype.kind not in "biuf":
        raise TreadexError(f"{path}: .npy must hold numbers, got dtype {getattr(values, 'dtype', type(values))}")
    if values.ndim not in (1, 2):
        raise TreadexError(f"{path}: .npy must hold a 1-D profile or a 2-D grid, got shape {values.shape}")
    return _checks.as_finite_array(str(path), values) * unit, None, None


def _read_crg(path):
    try:
        import pyopencrg
    except ImportError:
        raise TreadexError(f"{path}: reading OpenCRG needs the package pyopencrg (pip install pyopencrg)") from None
    try:
        # OpenCRG's own checks refuse increments under 1 mm, which texture needs: check here instead.
        road = pyopencrg.read(str(path), check=False)
    except (ValueError, OSError, EOFError, KeyError, IndexError) as exc:
        if isinstance(exc, FileNotFoundError):
            raise
        raise TreadexError(f"{path}: not a readable OpenCRG file: {str(exc).splitlines()[0]}") from None
    z = np.asarray(road.z, dtype=float)
    u, v = np.asarray(road.u, dtype=float), np.asarray(road.v, dtype=float)
    if z.ndim != 2 or u.size < 2 or v.size < 2:
        raise TreadexError(f"{path}: OpenCRG grid must have at least 2 x 2 points, got shape {z.shape}")
    z = _checks.as_finite_array(str(path), z)
    return z, float(u[1] - u[0]), float(v[1] - v[0])


def read_height_file(path, unit=1e-3, dx=None, dy=None):
    """Read raw heights from a file at the file's own resolution.

    * ``.csv`` without header: a grid, rows along the road, columns lateral
      (one column: a 1-D profile); needs ``dx`` (and ``dy`` for a grid).
    * ``.csv`` with header ``x,y,z``: grid points (any order, each once, evenly
      spaced); with ``x,z``: a profile. Coordinates and heights in ``unit``.
    * ``.npy``: a numeric 1-D profile or 2-D grid (``allow_pickle=False``); needs dx (dy).
    * ``.crg``: OpenCRG (all four formats), in metres; u is along the road,
      columns in increasing v (OpenCRG: right to left); reference-line slope,
      banking and elevation are ignored (texture is relative height).

    Parameters
    ----------
    path : str or Path
        File name.
    unit : float, default 1e-3
        Metres per file unit of CSV and .npy values (default: millimetres).
    dx, dy : float, optional
        Sample spacing along and across the road [m] for files that do not carry it.

    Returns
    -------
    heights : numpy.ndarray
        1-D profile or 2-D grid [m].
    dx, dy : float or None
        Spacing [m] (dy is None for a profile).

    Raises
    ------
    TreadexError
        On a NaN, a CSV that is not a grid, a pickled .npy, or missing spacing.
    """
    path = Path(path)
    if not path.is_file():
        raise TreadexError(f"{path}: file not found")
    unit = _checks.positive_scalar("unit", unit, "m")
    suffix = path.suffix.lower()
    if suffix == ".csv":
        values, file_dx, file_dy = _read_csv(path, unit)
    elif suffix == ".npy":
        values, file_dx, file_dy = _read_npy(path, unit)
    elif suffix == ".crg":
        values, file_dx, file_dy = _read_crg(path)
    else:
        raise TreadexError(f"{path}: unknown road file type {suffix!r} (expected .csv, .npy or .crg)")
    file_dx = file_dx if file_dx is not None else dx
    if file_dx is None:
        raise TreadexError(f"{path}: the file has no coordinates; give the sample spacing dx")
    file_dx = _checks.positive_scalar("dx", file_dx, "m")
    if values.ndim == 1:
        return values, file_dx, None
    file_dy = file_dy if file_dy is not None else dy
    if file_dy is None:
        raise TreadexError(f"{path}: the file has no coordinates; give the lateral sample spacing dy")
    return values, file_dx, _checks.positive_scalar("dy", file_dy, "m")


def road_from_grid(heights, dx, dy, element_size, element_width=None, length=None, width=None, parameters=None):
    """Area-average a measured height grid onto the element grid.

    The element grid starts at the first row and is centred across the grid;
    it holds whole elements inside the data only.

    Parameters
    ----------
    heights : array_like
        Heights h[row, col] [m], rows along the road.
    dx, dy : float
        Spacing of the data [m].
    element_size : float
        Element length [m].
    element_width : float, optional
        Element width [m], default element_size.
    length, width : float, optional
        Road length and width wanted [m]; default all the data. Longer or wider
        than the data raises.
    parameters : dict, optional
        Recorded in the result.

    Returns
    -------
    RoadSurface
    """
    heights = _checks.as_finite_array("heights", heights)
    dx = _checks.positive_scalar("dx", dx, "m")
    dy = _checks.positive_scalar("dy", dy, "m")
    ex = _checks.positive_scalar("element_size", element_size, "m")
    ey = ex if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    data_length, data_width = heights.shape[0] * dx, heights.shape[1] * dy
    length = data_length if length is None else _checks.positive_scalar("length", length, "m")
    width = data_width if width is None else _checks.positive_scalar("width", width, "m")
    check_length(data_length, length)
    if width > data_width * (1 + 1e-9):
        raise TreadexError(f"road: the data is {data_width * 1e3:g} mm wide, "
                           f"narrower than the {width * 1e3:g} mm needed")
    _checks.grid_size("road", length / ex, width / ey, ROAD_BYTES_PER_ELEMENT)  # before the resampling allocates
    rows = int(math.floor(length / ex + 1e-9))
    cols = int(math.floor(width / ey + 1e-9))
    if rows < 1 or cols < 1:
        raise TreadexError(f"road: {length * 1e3:g} x {width * 1e3:g} mm holds no whole "
                           f"{ex * 1e3:g} x {ey * 1e3:g} mm element")
    offset = (0.0, 0.5 * (data_width - cols * ey))
    values = resample(heights, dx, dy, ex, ey, (rows, cols), offset)
    record = dict(parameters or {}) | dict(data_dx=dx, data_dy=dy, data_shape=tuple(heights.shape))
    return RoadSurface(values, ex, ey, record)


def road_from_profile(profile, dx, width, element_size, element_width=None, length=None, parameters=None):
    """A road from one longitudinal (laser) profile, copied across the width.

    Warns with :class:`ExtrudedProfileWarning` and records the warning: the
    road has no lateral texture, so every column meets the same asperities at
    once and R is fully correlated across the patch.

    Parameters
    ----------
    profile : array_like
        Heights h[n] along the road [m].
    dx : float
        Sample spacing [m].
    width : float
        Road width to extrude to [m].
    element_size : float
        Element length [m].
    element_width : float, optional
        Element width [m], default element_size.
    length : float, optional
        Road length wanted [m]; default the whole profile.
    parameters : dict, optional
        Recorded in the result.

    Returns
    -------
    RoadSurface
    """
    profile = _checks.as_finite_array("profile", profile)
    if profile.ndim != 1:
        raise TreadexError(f"profile: must be 1-D, got shape {profile.shape}")
    width = _checks.positive_scalar("width", width, "m")
    ey = element_size if element_width is None else element_width
    message = (
        f"1-D profile extruded laterally over {width * 1e3:g} mm: the road has no lateral texture "
        "(every column is the same profile)"
    )
    warnings.warn(message, ExtrudedProfileWarning, stacklevel=2)
    grid = np.repeat(profile[:, None], 2, axis=1)  # two identical columns spanning the width
    road = road_from_grid(grid, dx, width / 2, element_size, ey, length, width, parameters)
    return RoadSurface(road.heights, road.dx, road.dy, dict(road.parameters) | {"extruded": True}, (message,))


def load_road(path, element_size, element_width=None, length=None, width=None, unit=1e-3, dx=None, dy=None,
              profile_width=None):
    """Read a road file (see :func:`read_height_file`) onto the element grid.

    A 1-D profile is extruded to ``width`` (or ``profile_width`` when width is
    None) with an :class:`ExtrudedProfileWarning`.

    Parameters
    ----------
    path : str or Path
        File name (.csv, .npy, .crg).
    element_size : float
        Element length [m].
    element_width : float, optional
        Element width [m], default element_size.
    length, width : float, optional
        Road length and width wanted [m] (checked against the data).
    unit : float, default 1e-3
        Metres per CSV/.npy unit.
    dx, dy : float, optional
        Data spacing [m] for files without coordinates.
    profile_width : float, optional
        Extrusion width of a 1-D profile when ``width`` is None [m].

    Returns
    -------
    RoadSurface
    """
    values, file_dx, file_dy = read_height_file(path, unit, dx, dy)
    record = dict(kind="file", file=str(path), unit=unit)
    if values.ndim == 1:
        width = profile_width if width is None else width
        if width is None:
            raise TreadexError(f"{path}: a 1-D profile needs the road width to extrude it to")
        return road_from_profile(values, file_dx, width, element_size, element_width, length, record)
    return road_from_grid(values, file_dx, file_dy, element_size, element_width, length, width, record)


def save_road_npy(road, path, unit=1e-3):
    """Write the heights to ``.npy`` in ``unit`` (default mm), readable by :func:`load_road`."""
    np.save(path, np.asarray(road.heights) / unit, allow_pickle=False)


# ---------------------------------------------------------------- the patch on the road


