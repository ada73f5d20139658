"""Tread dynamics: compressive wave speed, FE discretisation and the rod model.

Implements Eq. 1-3 of the paper and the quarter-wavelength rod of its Fig. 7.
Everything is SI: Pa, kg/m³, N/m³, m, s, Hz.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Eq. 1-3, Fig. 7.
"""

from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._checks import positive_scalar
from ..errors import TreadexError
from ..paper import UPPER_FREQUENCY
from ..units import STANDARD_GRAVITY

#: Elements per wavelength needed for undistorted transient waves [1]_.
ELEMENTS_PER_WAVELENGTH = 16
#: Time steps per wavelength: two per element [1]_.
STEPS_PER_WAVELENGTH = 32


def _finite(speed, modulus, density, density_name):
    """The wave speed, or TreadexError naming the inputs when it overflows."""
    return _checks.finite_result(
        speed, f"{density_name}: {density!r} with modulus {modulus!r} Pa gives an infinite wave speed (too small)"
    )


def wave_speed(modulus, weight_density, gravity=STANDARD_GRAVITY):
    """Compressive wave speed from the weight density, Eq. 1: ``C = sqrt(E·g/r)``.

    Parameters
    ----------
    modulus : float
        Modulus of elasticity E of the tread compound [Pa].
    weight_density : float
        Weight density r (weight per volume) of the compound [N/m³].
    gravity : float, default 9.80665
        Gravitational acceleration g [m/s²].

    Returns
    -------
    float
        Wave speed C [m/s].

    Examples
    --------
    The paper's compound, 520 psi and 0.0415 lbf/in³:

    >>> from core import units
    >>> E = units.psi_to_pa(520)
    >>> r = 0.0415 * units.POUND_FORCE / units.CUBIC_INCH
    >>> round(wave_speed(E, r), 1)
    55.9
    """
    modulus = positive_scalar("modulus", modulus, "Pa")
    weight_density = positive_scalar("weight_density", weight_density, "N/m^3")
    gravity = positive_scalar("gravity", gravity, "m/s^2")
    with np.errstate(over="ignore"):  # an overflow is refused by _finite
        speed = np.sqrt(modulus * gravity / weight_density)
    return float(_finite(speed, modulus, weight_density, "weight_density"))


def wave_speed_from_density(modulus, density):
    """Compressive wave speed from the mass density, Eq. 1 with ``r = ρ·g``: ``C = sqrt(E/ρ)``.

    Parameters
    ----------
    modulus : float
        Modulus of elasticity E [Pa].
    density : float
        Mass density ρ [kg/m³].

    Returns
    -------
    float
        Wave speed C [m/s].
    """
    modulus = positive_scalar("modulus", modulus, "Pa")
    density = positive_scalar("density", density, "kg/m^3")
    with np.errstate(over="ignore"):  # an overflow is refused by _finite
        speed = np.sqrt(modulus / density)
    return float(_finite(speed, modulus, density, "density"))


def wavelength(wave_speed, frequency):
    """Shortest wavelength of interest, Eq. 2: ``L = C/f``.

    Parameters
    ----------
    wave_speed : float
        Wave speed C [m/s].
    frequency : float
        Upper frequency of interest f [Hz].

    Returns
    -------
    float
        Wavelength L [m].
    """
    return positive_scalar("wave_speed", wave_speed, "m/s") / positive_scalar(
        "frequency", frequency, "Hz"
    )


def time_increment(wavelength, wave_speed):
    """FE time increment, Eq. 3: ``t = (L/C)/32`` (32 steps per wavelength).

    Parameters
    ----------
    wavelength : float
        Wavelength L [m].
    wave_speed : float
        Wave speed C [m/s].

    Returns
    -------
    float
        Time increment t [s].
    """
    period = positive_scalar("wavelength", wavelength, "m") / positive_scalar(
        "wave_speed", wave_speed, "m/s"
    )
    return period / STEPS_PER_WAVELENGTH


def element_size(wavelength):
    """FE element size for 16 elements per wavelength: ``L/16`` (text after Eq. 3).

    Parameters
    ----------
    wavelength : float
        Wavelength L [m].

    Returns
    -------
    float
        Largest element size [m].
    """
    return positive_scalar("wavelength", wavelength, "m") / ELEMENTS_PER_WAVELENGTH


def _step_count(steps):
    if isinstance(steps, bool) or not np.isfinite(steps) or int(steps) != steps or steps < 2:
        raise TreadexError(f"steps: must be an integer >= 2, got {steps!r}")
    return int(steps)


def frequency_resolution(time_step, steps):
    """Spectral line spacing of ``steps`` samples at ``time_step``: ``1/(N·t)``.

    Parameters
    ----------
    time_step : float
        Sampling increment t [s].
    steps : int
        Number of time steps N [-].

    Returns
    -------
    float
        Frequency resolution [Hz].
    """
    return 1.0 / (_step_count(steps) * positive_scalar("time_step", time_step, "s"))


def nyquist_frequency(time_step):
    """Nyquist frequency of sampling at ``time_step``: ``1/(2t)``.

    Parameters
    ----------
    time_step : float
        Sampling increment t [s].

    Returns
    -------
    float
        Nyquist frequency [Hz].
    """
    return 0.5 / positive_scalar("time_step", time_step, "s")


def spectral_lines(steps):
    """Number of spectral lines of an N-point real FFT below Nyquist: ``N/2``.

    Parameters
    ----------
    steps : int
        Number of time steps N [-].

    Returns
    -------
    int
        Number of lines [-].
    """
    return _step_count(steps) // 2


def rod_natural_frequencies(wave_speed, tread_height, modes=3):
    """Natural frequencies of a quarter-wavelength rod, ``f_n = (2n−1)·C/(4h)`` (Fig. 7).

    The tread is a rod fixed to an infinite medium at the carcass line and free at
    the contact surface; its fundamental is the tread natural frequency, below
    which the tread responds quasi-statically and the excitation method holds.

    Parameters
    ----------
    wave_speed : float
        Wave speed C [m/s].
    tread_height : float
        Tread (rod) height h [m].
    modes : int, default 3
        Number of modes n = 1..modes [-].

    Returns
    -------
    numpy.ndarray
        Natural frequencies f_1..f_modes [Hz].

    Examples
    --------
    >>> from core import units
    >>> round(rod_natural_frequencies(units.in_to_m(2200), units.in_to_m(0.3))[0])
    1833
    """
    wave_speed = positive_scalar("wave_speed", wave_speed, "m/s")
    tread_height = positive_scalar("tread_height", tread_height, "m")
    if isinstance(modes, bool) or not np.isfinite(modes) or int(modes) != modes or not 1 <= modes <= 1000:
        raise TreadexError(f"modes: must be an integer in [1, 1000], got {modes!r}")
    n = np.arange(1, int(modes) + 1)
    with np.errstate(over="ignore"):  # an overflow is refused just below
        frequencies = (2 * n - 1) * wave_speed / (4 * tread_height)
    return _checks.finite_result(
        frequencies,
        f"tread_height: {tread_height!r} m gives infinite natural frequencies (too small)",
    )


@dataclass(frozen=True)
class TreadDiscretisation:
    """Eq. 1-3 applied to one compound and frequency range (all SI)."""

    wave_speed: float  #: C [m/s]
    upper_frequency: float  #: f [Hz]
    wavelength: float  #: L [m]
    element_size: float  #: L/16 [m]
    time_step: float  #: t [s]
    steps: int  #: N [-]
    frequency_resolution: float  #: 1/(N·t) [Hz]
    nyquist: float  #: 1/(2t) [Hz]
    spectral_lines: int  #: N/2 [-]
    natural_frequencies: tuple  #: rod f_n [Hz], empty without a tread height


def discretise(wave_speed, upper_frequency=UPPER_FREQUENCY, steps=128, tread_height=None, modes=3):
    """Chain Eq. 2-3 and the rod model for one wave speed (the paper's worked example).

    Parameters
    ----------
    wave_speed : float
        Wave speed C [m/s], from :func:`wave_speed` (Eq. 1).
    upper_frequency : float, default 2500
        Upper frequency of interest f [Hz].
    steps : int, default 128
        Number of time steps N [-].
    tread_height : float, optional
        Tread height h [m]; gives the rod natural frequencies.
    modes : int, default 3
        Number of rod modes [-].

    Returns
    -------
    TreadDiscretisation
    """
    length = wavelength(wave_speed, upper_frequency)
    step = time_increment(length, wave_speed)
    natural = ()
    if tread_height is not None:
        natural = tuple(rod_natural_frequencies(wave_speed, tread_height, modes).tolist())
    return TreadDiscretisation(
        wave_speed=float(wave_speed),
        upper_frequency=float(upper_frequency),
        wavelength=length,
        element_size=element_size(length),
        time_step=step,
        steps=_step_count(steps),
        frequency_resolution=frequency_resolution(step, steps),
        nyquist=nyquist_frequency(step),
        spectral_lines=spectral_lines(steps),
        natural_frequencies=natural,
    )
