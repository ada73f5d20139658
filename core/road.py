"""Road surface height fields h(x, y) [m] on the element grid.

A :class:`RoadSurface` holds ``heights[row, col]``: row 0 is the first road row
the tire reaches and rows run along the road (x, spacing dx); columns are
lateral (y, spacing dy), centred on the road axis. Every value is the area
average of the surface over its element. Sources:

* generators — :func:`smooth_road`, :func:`sinusoidal_road` (exact cell
  averages), :func:`random_road` (isotropic Gaussian macrotexture with a
  self-affine spectrum, scaled to a target MPD) and :func:`aggregate_road`
  (chip-seal stones, scaled to a target MPD); each is reproducible from its
  parameters (the random ones from ``seed``, via ``numpy.random.default_rng``);
* files — :func:`read_height_file` for CSV (grid, or x,y,z), ``.npy`` (numeric,
  never pickles) and OpenCRG ``.crg`` (via pyopencrg), and 1-D laser profiles;
  :func:`load_road` area-averages them onto the element grid;
* 1-D profiles are extruded laterally (:func:`road_from_profile`) with an
  :class:`ExtrudedProfileWarning`, recorded in ``RoadSurface.warnings``.

References
----------
.. [1] B. N. J. Persson et al., "On the nature of surface roughness with
   application to contact mechanics, sealing, rubber friction and adhesion",
   J. Phys.: Condens. Matter 17 (2005) R1: self-affine spectrum with roll-off,
   C(q) ∝ q^(−2(1+H)), H ≈ 0.8 for asphalt.
.. [2] ISO 13473-1:2019 (MPD), used to scale the random surfaces.
.. [3] ASAM OpenCRG 1.2 file format (KRBI/KDBI binary, LRFI/LDFI text).
"""

import functools
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import numpy as np
import scipy.fft

from . import _checks
from .errors import TreadexError, describe
from .errors import TreadexWarning
from .grid_resample import area_average
from .texture import mean_profile_depth, texture_statistics


class RoadWarning(TreadexWarning):
    """A road was built, but with an approximation the user should know about."""


class ExtrudedProfileWarning(RoadWarning):
    """A 1-D profile was copied across the width: the road has no lateral texture."""


@dataclass(frozen=True, eq=False)  # holds arrays: compare fields explicitly
class RoadSurface:
    """Road heights on the element grid (row 0 = first road row reached), SI."""

    heights: np.ndarray  #: surface height h[row, col] [m]
    dx: float  #: element length along the road [m]
    dy: float  #: element width [m]
    parameters: Mapping = field(default_factory=dict)  #: how the road was made
    warnings: tuple = ()  #: approximations made (e.g. a 1-D profile extruded)

    def __post_init__(self):
        heights = _checks.as_finite_array("heights", self.heights)
        if heights.ndim != 2:
            raise TreadexError(f"heights: must be a 2-D [row, column] array, got shape {heights.shape}")
        object.__setattr__(self, "heights", _checks.readonly(heights))
        object.__setattr__(self, "dx", _checks.positive_scalar("dx", self.dx, "m"))
        object.__setattr__(self, "dy", _checks.positive_scalar("dy", self.dy, "m"))
        object.__setattr__(self, "parameters", MappingProxyType(dict(self.parameters)))
        object.__setattr__(self, "warnings", tuple(str(w) for w in self.warnings))

    @property
    def shape(self):
        """(rows, cols)."""
        return self.heights.shape

    @property
    def length(self):
        """Road length rows·dx [m]."""
        return self.shape[0] * self.dx

    @property
    def width(self):
        """Road width cols·dy [m]."""
        return self.shape[1] * self.dy

    @property
    def x(self):
        """Row centres from the road start [m]."""
        return (np.arange(self.shape[0]) + 0.5) * self.dx

    @property
    def y(self):
        """Column centres from the road axis [m]."""
        return (np.arange(self.shape[1]) + 0.5 - self.shape[1] / 2) * self.dy

    def statistics(self):
        """ISO 13473-1 MPD, ETD and RMS of the longitudinal profiles (see :mod:`core.texture`)."""
        return texture_statistics(self.heights, self.dx)


def _grid(length, width, element_size, element_width):
    length = _checks.positive_scalar("length", length, "m")
    width = _checks.positive_scalar("width", width, "m")
    dx = _checks.positive_scalar("element_size", element_size, "m")
    dy = dx if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    _checks.grid_size("road", length / dx, width / dy)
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


def smooth_road(length, width, element_size, element_width=None):
    """A perfectly smooth road, h = 0.

    Parameters
    ----------
    length, width : float
        Road length and width [m].
    element_size : float
        Element length dx [m].
    element_width : float, optional
        Element width dy [m], default dx.

    Returns
    -------
    RoadSurface
    """
    rows, cols, dx, dy = _grid(length, width, element_size, element_width)
    return RoadSurface(np.zeros((rows, cols)), dx, dy, dict(kind="smooth", length=length, width=width))


def sinusoidal_road(length, width, element_size, wavelength, amplitude, direction=0.0, phase=0.0, element_width=None):
    """A sinusoidal surface ``h = a·cos(k·(x cos θ + y sin θ) + φ)``, as exact element averages.

    The average of the cosine over an element is its centre value times
    ``sinc(kx·dx/2π)·sinc(ky·dy/2π)`` (numpy's normalised sinc), so the grid
    holds the true area averages.

    Parameters
    ----------
    length, width : float
        Road length and width [m].
    element_size : float
        Element length dx [m].
    wavelength : float
        Wavelength λ = 2π/k [m].
    amplitude : float
        Amplitude a [m], ≥ 0.
    direction : float, default 0
        Angle θ of the wave vector from the rolling direction [degrees]; 0 gives
        crests across the road (transverse ridges).
    phase : float, default 0
        Phase φ [rad] at x = 0 (the road start) and y = 0 (the axis).
    element_width : float, optional
        Element width dy [m], default dx.

    Returns
    -------
    RoadSurface

    Examples
    --------
    >>> road = sinusoidal_road(0.2, 0.01, 0.001, wavelength=0.01, amplitude=1e-3)
    >>> round(road.statistics().mpd * 1e3, 4)  # a·sinc(dx/λ)·cos(π·dx/λ), crests between samples
    0.9355
    """
    rows, cols, dx, dy = _grid(length, width, element_size, element_width)
    wavelength = _checks.positive_scalar("wavelength", wavelength, "m")
    amplitude = float(_checks.as_finite_array("amplitude", amplitude))
    if amplitude < 0:
        raise TreadexError(f"amplitude: must be >= 0, got {amplitude!r} m")
    theta = math.radians(float(_checks.as_finite_array("direction", direction)))
    phase = float(_checks.as_finite_array("phase", phase))
    k = 2 * math.pi / wavelength
    kx, ky = k * math.cos(theta), k * math.sin(theta)
    x = (np.arange(rows) + 0.5) * dx
    y = (np.arange(cols) + 0.5 - cols / 2) * dy
    averaging = np.sinc(kx * dx / (2 * math.pi)) * np.sinc(ky * dy / (2 * math.pi))
    heights = amplitude * averaging * np.cos(kx * x[:, None] + ky * y[None, :] + phase)
    parameters = dict(
        kind="sine", length=length, width=width, wavelength=wavelength, amplitude=amplitude,
        direction=math.degrees(theta), phase=phase,
    )
    return RoadSurface(heights, dx, dy, parameters)


def macrotexture_spectrum(q, rolloff_wavelength=0.02, cutoff_wavelength=1e-3, hurst=0.8):
    """Relative isotropic height spectrum C(q) of road macrotexture [-] (Persson's self-affine form).

    ``C = 1`` for q < q0, ``C = (q/q0)^(−2(1+H))`` for q0 ≤ q ≤ q1 and 0 above,
    with q0 = 2π/rolloff_wavelength and q1 = 2π/cutoff_wavelength. The absolute
    level is set afterwards by the target MPD.

    Parameters
    ----------
    q : array_like
        Wave-vector magnitude [rad/m].
    rolloff_wavelength : float, default 0.02
        Roll-off wavelength λ0 [m], about the largest aggregate size.
    cutoff_wavelength : float, default 0.001
        Shortest wavelength λ1 [m].
    hurst : float, default 0.8
        Hurst exponent H [-], in (0, 1].

    Returns
    -------
    numpy.ndarray
        C(q) [-].

    Examples
    --------
    >>> import numpy as np
    >>> q0 = 2 * np.pi / 0.02
    >>> macrotexture_spectrum(np.array([0.5, 2.0]) * q0).round(6).tolist()  # 2**-3.6 at 2·q0
    [1.0, 0.082469]
    """
    q = np.asarray(q, dtype=float)
    q0, q1 = 2 * np.pi / rolloff_wavelength, 2 * np.pi / cutoff_wavelength
    c = np.where(q < q0, 1.0, (np.maximum(q, q0) / q0) ** (-2 * (1 + hurst)))
    return np.where(q <= q1, c, 0.0)


def random_road(
    length,
    width,
    element_size,
    mpd=0.8e-3,
    seed=1,
    rolloff_wavelength=0.02,
    cutoff_wavelength=None,
    hurst=0.8,
    element_width=None,
):
    """Random isotropic macrotexture (Gaussian, spectrum :func:`macrotexture_spectrum`), scaled to a target MPD.

    Fourier coefficients with independent normal real and imaginary parts
    (``numpy.random.default_rng(seed)``) are shaped by √C(q) and by the element
    averaging factor ``sinc(qx·dx/2π)·sinc(qy·dy/2π)``, so the grid holds exact
    element averages of a band-limited surface; the field is periodic in x and y.
    The heights are finally scaled so that the ISO 13473-1 MPD of the grid is ``mpd``.

    Parameters
    ----------
    length, width : float
        Road length and width [m].
    element_size : float
        Element length dx [m].
    mpd : float, default 0.0008
        Target mean profile depth [m].
    seed : int, default 1
        Random seed.
    rolloff_wavelength : float, default 0.02
        Roll-off wavelength λ0 [m].
    cutoff_wavelength : float, optional
        Shortest wavelength λ1 [m]; default 2·max(dx, dy) (the grid's Nyquist limit).
    hurst : float, default 0.8
        Hurst exponent H [-], in (0, 1].
    element_width : float, optional
        Element width dy [m], default dx.

    Returns
    -------
    RoadSurface
    """
    rows, cols, dx, dy = _grid(length, width, element_size, element_width)
    rolloff_wavelength = _checks.positive_scalar("rolloff_wavelength", rolloff_wavelength, "m")
    nyquist = 2 * max(dx, dy)
    cutoff = nyquist if cutoff_wavelength is None else _checks.positive_scalar("cutoff_wavelength", cutoff_wavelength, "m")
    if cutoff < nyquist * (1 - 1e-9):
        raise TreadexError(
            f"cutoff_wavelength: {cutoff * 1e3:g} mm is shorter than the grid resolves (2 elements = {nyquist * 1e3:g} mm)"
        )
    hurst = float(hurst)
    if not 0 < hurst <= 1:
        raise TreadexError(f"hurst: must lie in (0, 1], got {hurst!r}")
    seed = _seed(seed)
    rng = np.random.default_rng(seed)
    amplitude = _coefficient_amplitudes(rows, cols, dx, dy, rolloff_wavelength, cutoff, hurst)
    coefficients = amplitude * (rng.standard_normal(amplitude.shape) + 1j * rng.standard_normal(amplitude.shape))
    heights = scipy.fft.irfft2(coefficients, s=(rows, cols), workers=-1)
    heights = _scale_to_mpd(heights, dx, mpd, "random road")
    parameters = dict(
        kind="random", length=length, width=width, mpd=mpd, seed=seed, rolloff_wavelength=rolloff_wavelength,
        cutoff_wavelength=cutoff, hurst=hurst, spectrum="C(q) = 1 (q < q0), (q/q0)^(-2(1+H)) (q0 <= q <= q1)",
    )
    return RoadSurface(heights, dx, dy, parameters)


@functools.lru_cache(maxsize=4)  # a new seed on the same grid reuses them
def _coefficient_amplitudes(rows, cols, dx, dy, rolloff_wavelength, cutoff, hurst):
    """√C(q) times the element averaging factor, per rfft2 coefficient [-]; zero at q = 0 (zero mean). Read-only."""
    qx = 2 * np.pi * np.fft.fftfreq(rows, dx)[:, None]
    qy = 2 * np.pi * np.fft.rfftfreq(cols, dy)[None, :]
    amplitude = np.sqrt(macrotexture_spectrum(np.hypot(qx, qy), rolloff_wavelength, cutoff, hurst))
    amplitude = amplitude * np.sinc(qx * dx / (2 * np.pi)) * np.sinc(qy * dy / (2 * np.pi))
    amplitude[0, 0] = 0.0
    amplitude.flags.writeable = False
    return amplitude


def _seed(seed):
    try:
        value = int(seed)
    except (TypeError, ValueError):
        raise TreadexError(f"seed: expected a non-negative integer, got {describe(seed)}") from None
    if value != seed or value < 0:
        raise TreadexError(f"seed: expected a non-negative integer, got {describe(seed)}")
    return value


def aggregate_road(
    length,
    width,
    element_size,
    stone_size=0.010,
    coverage=0.7,
    mpd=0.8e-3,
    seed=1,
    size_spread=0.3,
    flatness=0.5,
    oversample=2,
    element_width=None,
):
    """Random aggregate stones on a flat binder, like a chip seal, scaled to a target MPD.

    Stones are half-ellipsoids ``h = f·R·sqrt(1 − r²/R²)`` of plan radius
    R = (size/2)·U(1 − spread, 1) and flatness f (chips lie flat), centred at
    uniform random positions; the surface is the highest stone or the binder
    (h = 0). Stone centres form a Poisson (Boolean) model, which covers the share
    1 − exp(−n·mean(πR²)) of the road for n stones per area, so
    ``n = −ln(1 − coverage) / mean(πR²)`` makes ``coverage`` the expected covered
    share; the share reached is recorded as ``parameters["covered"]``. The stones are drawn on a grid
    ``oversample`` times finer, area-averaged onto the elements, and the heights
    are scaled so the ISO 13473-1 MPD is ``mpd`` (None keeps the drawn heights):
    size and coverage set the plan view, the MPD sets the protrusion.

    Parameters
    ----------
    length, width : float
        Road length and width [m].
    element_size : float
        Element length dx [m].
    stone_size : float, default 0.010
        Largest stone diameter [m].
    coverage : float, default 0.7
        Expected area share covered by stones [-], in (0, 0.99].
    mpd : float or None, default 0.0008
        Target mean profile depth [m].
    seed : int, default 1
        Random seed.
    size_spread : float, default 0.3
        Relative spread of stone radii [-], in [0, 1).
    flatness : float, default 0.5
        Stone height / plan radius before MPD scaling [-].
    oversample : int, default 2
        Drawing grid refinement [-], ≥ 1.
    element_width : float, optional
        Element width dy [m], default dx.

    Returns
    -------
    RoadSurface
    """
    rows, cols, dx, dy = _grid(length, width, element_size, element_width)
    stone_size = _checks.positive_scalar("stone_size", stone_size, "m")
    coverage = _checks.positive_scalar("coverage", coverage)
    if coverage > 0.99:
        raise TreadexError(f"coverage: must lie in (0, 0.99], got {coverage!r}")
    size_spread = float(size_spread)
    if not 0 <= size_spread < 1:
        raise TreadexError(f"size_spread: must lie in [0, 1), got {size_spread!r}")
    flatness = _checks.positive_scalar("flatness", flatness)
    oversample = int(oversample)
    if oversample < 1:
        raise TreadexError(f"oversample: must be >= 1, got {oversample}")
    seed = _seed(seed)
    rng = np.random.default_rng(seed)
    fx, fy = dx / oversample, dy / oversample
    n_x, n_y = rows * oversample, cols * oversample
    r_max = stone_size / 2
    mean_area = np.pi * r_max**2 * (1 - size_spread + size_spread**2 / 3)  # E[R²] for R ~ U((1−s)r, r)
    count = int(round(-math.log(1 - coverage) * rows * dx * cols * dy / mean_area))
    radius = r_max * rng.uniform(1 - size_spread, 1.0, count)
    centre_x = rng.uniform(0.0, n_x * fx, count)
    centre_y = rng.uniform(0.0, n_y * fy, count)
    fine = np.zeros((n_x, n_y))
    for cx, cy, r in zip(centre_x, centre_y, radius):
        i0, i1 = max(int((cx - r) / fx), 0), min(int((cx + r) / fx) + 1, n_x)
        j0, j1 = max(int((cy - r) / fy), 0), min(int((cy + r) / fy) + 1, n_y)
        if i0 >= i1 or j0 >= j1:
            continue
        u = ((np.arange(i0, i1) + 0.5) * fx - cx)[:, None] / r
        v = ((np.arange(j0, j1) + 0.5) * fy - cy)[None, :] / r
        cap = flatness * r * np.sqrt(np.clip(1 - u**2 - v**2, 0.0, None))
        np.maximum(fine[i0:i1, j0:j1], cap, out=fine[i0:i1, j0:j1])
    covered = float(np.mean(fine > 0))
    heights = area_average(fine, fx, fy, dx, dy, (rows, cols)) if oversample > 1 else fine
    heights = _scale_to_mpd(heights, dx, mpd, "aggregate road")
    parameters = dict(
        kind="aggregate", length=length, width=width, stone_size=stone_size, coverage=coverage, covered=covered,
        stones=count, mpd=mpd, seed=seed, size_spread=size_spread, flatness=flatness, oversample=oversample,
    )
    return RoadSurface(heights, dx, dy, parameters)


# ---------------------------------------------------------------- files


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

    with open(path, encoding="utf-8") as stream:
        first = stream.readline()
    cells = [c.strip().lower() for c in first.split(",")]
    has_header = all(c and not _is_number(c) for c in cells)  # a mixed row is a broken grid
    if not has_header:
        values = _checks.read_csv_grid(path) * unit
        return (values[:, 0], None, None) if values.shape[1] == 1 else (values, None, None)
    try:
        table = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise TreadexError(f"{path}: cannot read CSV: {str(exc).splitlines()[0]}") from None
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
            raise TreadexError(f"{path}: .npy holds Python objects; only numeric arrays are read (no pickles)") from None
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
        raise TreadexError(f"road: the data is {data_width * 1e3:g} mm wide, narrower than the {width * 1e3:g} mm needed")
    rows = int(math.floor(length / ex + 1e-9))
    cols = int(math.floor(width / ey + 1e-9))
    if rows < 1 or cols < 1:
        raise TreadexError(f"road: {length * 1e3:g} x {width * 1e3:g} mm holds no whole {ex * 1e3:g} x {ey * 1e3:g} mm element")
    offset = (0.0, 0.5 * (data_width - cols * ey))
    values = area_average(heights, dx, dy, ex, ey, (rows, cols), offset)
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


def required_length(rolled_distance, patch_length):
    """Road length a roll needs: rolled distance + one patch length [m]."""
    return float(rolled_distance) + float(patch_length)


def check_length(available, needed, what="road"):
    """Raise TreadexError unless ``available`` ≥ ``needed`` [m]."""
    if available < needed * (1 - 1e-9):
        raise TreadexError(
            f"{what}: {available:.6g} m long, shorter than the {needed:.6g} m needed "
            "(rolled distance + one patch length)"
        )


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
    check_length(rows * road.dx, (start_row + n_rows) * road.dx)
    if n_cols > cols:
        raise TreadexError(f"road: {road.width * 1e3:g} mm wide, narrower than the {n_cols * road.dy * 1e3:g} mm patch")
    first = (cols - n_cols) // 2
    return np.asarray(road.heights[start_row : start_row + n_rows, first : first + n_cols])[::-1]
