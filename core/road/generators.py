"""Road generators: smooth, sinusoidal, random (self-affine) and aggregate surfaces.

Each is reproducible from its parameters (the random ones from ``seed``, via
``numpy.random.default_rng``) and returns a :class:`~core.road.surface.RoadSurface`
of exact element averages.

References
----------
.. [1] B. N. J. Persson et al., "On the nature of surface roughness with
   application to contact mechanics, sealing, rubber friction and adhesion",
   J. Phys.: Condens. Matter 17 (2005) R1: self-affine spectrum with roll-off,
   C(q) ∝ q^(−2(1+H)), H ≈ 0.8 for asphalt.
.. [2] ISO 13473-1:2019 (MPD), used to scale the random surfaces.
"""

import functools
import math

import numpy as np
import scipy.fft

from .. import _checks
from ..errors import TreadexError, describe
from ..grid import band_row_centres, lateral_centres, resample
from .surface import RoadSurface, _grid, _scale_to_mpd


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
    x = band_row_centres(rows, dx)
    y = lateral_centres(cols, dy)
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
    if cutoff_wavelength is None:
        cutoff = nyquist
    else:
        cutoff = _checks.positive_scalar("cutoff_wavelength", cutoff_wavelength, "m")
    if cutoff < nyquist * (1 - 1e-9):
        raise TreadexError(
            f"cutoff_wavelength: {cutoff * 1e3:g} mm is shorter than the grid resolves "
            f"(2 elements = {nyquist * 1e3:g} mm)"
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
    heights = resample(fine, fx, fy, dx, dy, (rows, cols)) if oversample > 1 else fine
    heights = _scale_to_mpd(heights, dx, mpd, "aggregate road")
    parameters = dict(
        kind="aggregate", length=length, width=width, stone_size=stone_size, coverage=coverage, covered=covered,
        stones=count, mpd=mpd, seed=seed, size_spread=size_spread, flatness=flatness, oversample=oversample,
    )
    return RoadSurface(heights, dx, dy, parameters)


# ---------------------------------------------------------------- files


