"""A sound moved past a microphone: ISO 362-1 geometry, the propagation delay r(t)/c, spreading and the ground.

The source drives along a straight lane at a constant speed v; the microphone stands
``distance`` from the lane's centre line and ``height`` above the road (ISO 362-1 [1]_:
7.5 m and 1.2 m). The sound emitted at time τ from x_s(τ) = x_0 + v·τ arrives at
t = τ + r(τ)/c, so the microphone hears

    p(t) = s(τ(t))·r_ref / r(τ(t))   (+ Q·s(τ'(t))·r_ref / r'(τ'(t)) from the image source),

with s the source's signal at r_ref = 1 m. The emission time τ(t) is the retarded root of
``c²(t − τ)² = (x_0 + vτ)² + D²`` (closed form), which gives the Doppler shift
f·c/(c ∓ v·cos θ). s between its samples is read by band-limited fractional-delay
interpolation: a Kaiser-windowed sinc [2]_ whose cut-off, 0.9·(c − v)/c of the Nyquist
frequency, leaves room for the largest compression dτ/dt = c/(c − v) of an approaching
source, so that nothing is aliased above the Nyquist frequency. (scipy's resamplers,
:func:`scipy.signal.resample_poly` and :func:`scipy.signal.resample`, resample at one
constant ratio, not at a ratio that changes sample by sample, so they do not fit.)

Left out: the source's directivity and the convective amplification of a moving
source, the horn between the tyre and the road, air absorption, wind and turbulence:
a free-field point source (with an optional ideal image in the road).

References
----------
.. [1] ISO 362-1:2015, Measurement of noise emitted by accelerating road vehicles —
   Engineering method — Part 1: M and N categories (the microphone positions).
.. [2] T. I. Laakso, V. Välimäki, M. Karjalainen, U. K. Laine, "Splitting the unit delay",
   IEEE Signal Processing Magazine 13 (1996) 30-60 (windowed-sinc fractional delay).
"""

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError
from ..response.radiation import SOUND_SPEED
from ..spectra import a_weighting

#: Reference sound pressure of the levels [Pa].
REFERENCE_PRESSURE = 20e-6
#: The time constant of the "fast" time weighting, IEC 61672-1 [s].
FAST = 0.125
#: Half-width of the interpolation kernel at no compression [samples].
HALF_WIDTH = 16
#: Kaiser window's β of the kernel, and the share of the Nyquist band it passes.
KAISER_BETA, PASSBAND = 8.0, 0.9
#: Fractional offsets tabulated for the kernel [-].
PHASES = 1024


def _positive(name, value, unit, zero_ok=False):
    number = float(value)
    if not math.isfinite(number) or number < 0 or (number == 0 and not zero_ok):
        raise TreadexError(f"{name}: must be {'>= 0' if zero_ok else '> 0'} {unit}, got {value!r}")
    return number


def a_weighted(signal, rate):
    """The signal A-weighted (IEC 61672-1, :func:`core.spectra.a_weighting`) by a zero-phase FFT filter, (N,).

    The signal is padded to at least twice its length so that the FFT's circular wrap does not
    fold its end onto its start.
    """
    import scipy.fft

    x = np.asarray(signal, float)
    n = scipy.fft.next_fast_len(2 * x.size, real=True)
    frequency = scipy.fft.rfftfreq(n, 1.0 / rate)
    gain = np.zeros(frequency.size)
    gain[1:] = 10 ** (a_weighting(frequency[1:]) / 20)
    return scipy.fft.irfft(scipy.fft.rfft(x, n) * gain, n)[: x.size]


def fast_level(signal, rate, reference=REFERENCE_PRESSURE, time_constant=FAST):
    """Exponentially time-weighted level, ``10·log10((1/τ)∫p²(ξ)·e^(−(t−ξ)/τ)dξ / p_ref²)`` [dB], (N,).

    Parameters
    ----------
    signal : array_like
        p(t) [Pa] (A-weight it first for L_A).
    rate : float
        [Hz].
    reference : float
        p_ref [Pa].
    time_constant : float
        τ [s]: 0.125 for "fast" (IEC 61672-1).
    """
    import scipy.signal

    alpha = 1 - math.exp(-1.0 / (time_constant * rate))
    mean_square = scipy.signal.lfilter([alpha], [1.0, alpha - 1.0], np.asarray(signal, float) ** 2)
    with np.errstate(divide="ignore"):
        return 10 * np.log10(np.maximum(mean_square, 0.0) / reference**2)


def emission_time(t, x0, speed, lateral, sound_speed=SOUND_SPEED):
    """The emission time τ [s] of the sound heard at t [s]: the retarded root of c²(t − τ)² = (x0 + vτ)² + D².

    Parameters
    ----------
    t : array_like
        Reception times [s].
    x0 : float
        The source's position along the lane at τ = 0, from the microphone's foot [m].
    speed : float
        v [m/s], below c.
    lateral : float
        D, the distance from the lane to the microphone across and up [m].
    sound_speed : float
        c [m/s].
    """
    t = np.asarray(t, float)
    c2, v = sound_speed**2, speed
    a = c2 - v**2
    b = c2 * t + x0 * v
    c = c2 * t**2 - x0**2 - lateral**2
    return (b - np.sqrt(np.maximum(b**2 - a * c, 0.0))) / a


def _kernel_table(cutoff, half, phases=PHASES):
    """Kaiser-windowed sinc taps, low-passed at ``cutoff`` (share of Nyquist), at ``phases + 1`` fractional offsets.

    Row p holds the 2·half taps for a position ``p / phases`` past a sample, (phases + 1, 2·half).
    """
    fraction = np.arange(phases + 1) / phases
    taps = np.arange(-half + 1, half + 1)
    x = fraction[:, None] - taps[None, :]
    from scipy.special import i0

    window = i0(KAISER_BETA * np.sqrt(np.clip(1 - (x / half) ** 2, 0.0, 1.0))) / i0(KAISER_BETA)
    return cutoff * np.sinc(cutoff * x) * window


def _interpolate(signal, position, cutoff, half):
    """Windowed-sinc values of ``signal`` at fractional sample ``position``s, low-passed at ``cutoff``.

    The taps come from a table of :data:`PHASES` fractional offsets, linearly
    interpolated between its rows (the kernel is smooth: the error is far below 16-bit
    resolution).
    """
    table = _kernel_table(cutoff, half)
    padded = np.concatenate([np.zeros(half), signal, np.zeros(half + 1)])
    taps = np.arange(-half + 1, half + 1)
    out = np.empty(position.size)
    for start in range(0, position.size, 65536):
        q = position[start:start + 65536]
        base = np.floor(q).astype(int)
        phase = (q - base) * PHASES
        row = np.minimum(phase.astype(int), PHASES - 1)
        weight = (phase - row)[:, None]
        kernel = (1 - weight) * table[row] + weight * table[row + 1]
        out[start:start + 65536] = np.einsum("ij,ij->i", padded[base[:, None] + taps[None, :] + half], kernel)
    return out


@dataclass(frozen=True, eq=False)
class PassBy:
    """The microphone's signal of a pass-by and its A-weighted level history.

    Attributes
    ----------
    pressure : numpy.ndarray
        p(t) at the microphone [Pa, when the source signal is a pressure at 1 m], (N,).
    rate : int
        [Hz].
    time : numpy.ndarray
        Reception time since the source set off [s], (N,).
    la : numpy.ndarray
        L_A(t), A-weighted, fast (125 ms) [dB re 20 µPa], (N,).
    la_max : float
        max L_A [dB].
    closest_approach : float
        When the sound emitted at the closest approach arrives [s].
    speed, distance, height, source_height, length : float
        The geometry [m/s, m].
    reflection : float or None
        The ground's reflection factor Q (None: free field).
    """

    pressure: np.ndarray
    rate: int
    time: np.ndarray
    la: np.ndarray
    la_max: float
    closest_approach: float
    speed: float
    distance: float
    height: float
    source_height: float
    length: float
    reflection: float = None


def pass_by(signal, rate, speed, distance=7.5, height=1.2, length=None, source_height=0.0, reflection=None,
            sound_speed=SOUND_SPEED):
    """Move a sound past a microphone along a straight lane (ISO 362-1 geometry).

    Parameters
    ----------
    signal : array_like
        The source's signal s at 1 m [Pa], sampled at ``rate``, (N,).
    rate : float
        Sampling rate [Hz].
    speed : float
        Vehicle speed v [m/s], 0 < v < c.
    distance : float
        From the lane's centre line to the microphone [m] (ISO 362-1: 7.5).
    height : float
        Microphone height [m] (ISO 362-1: 1.2).
    length : float, optional
        The lane driven, centred on the microphone [m]; default the whole signal, v·N/rate.
    source_height : float
        The source's height above the road [m] (0: the tyre-road contact).
    reflection : float, optional
        The road's reflection factor Q of an image source at −source_height (1: rigid);
        None: free field.
    sound_speed : float
        c [m/s].

    Returns
    -------
    PassBy

    Examples
    --------
    >>> import numpy as np
    >>> rate = 8000
    >>> tone = np.sin(2 * np.pi * 1000 * np.arange(8 * rate) / rate)  # 1 Pa at 1 m
    >>> passing = pass_by(tone, rate, speed=20.0)  # at 72 km/h, 7.5 m from the lane
    >>> round(passing.closest_approach, 3), round(passing.la_max)  # 1/(√2·7.6 m) rms: 73.4 dB
    (4.022, 73)
    """
    s = np.asarray(signal, float)
    if s.ndim != 1 or s.size < 2 or not np.all(np.isfinite(s)):
        raise TreadexError("signal: must be a finite 1-D signal of at least 2 samples")
    rate = _positive("rate", rate, "Hz")
    speed = float(speed)
    if not math.isfinite(speed) or speed <= 0:
        raise TreadexError(f"speed: a pass-by needs a speed > 0 m/s, got {speed!r}")
    c = _positive("sound_speed", sound_speed, "m/s")
    if speed >= c:
        raise TreadexError(f"speed: {speed:g} m/s is not below the speed of sound {c:g} m/s")
    distance = _positive("distance", distance, "m")
    height = _positive("height", height, "m", zero_ok=True)
    source_height = _positive("source_height", source_height, "m", zero_ok=True)
    available = speed * s.size / rate
    length = available if length is None else _positive("length", length, "m")
    if length > available * (1 + 1e-9):
        raise TreadexError(f"length: {length:g} m needs {length / speed:.4g} s of sound at {speed:g} m/s, "
                           f"the signal lasts {s.size / rate:.4g} s")
    if reflection is not None:
        reflection = float(reflection)
        if not math.isfinite(reflection) or not -1 <= reflection <= 1:
            raise TreadexError(f"reflection: the ground's reflection factor must lie in [-1, 1], got {reflection!r}")
    x0, drive = -length / 2, length / speed
    paths = [(math.hypot(distance, height - source_height), 1.0)]
    if reflection is not None:
        paths.append((math.hypot(distance, height + source_height), reflection))
    far = max(math.hypot(length / 2, lateral) for lateral, _ in paths)
    count = int(math.ceil((drive + far / c) * rate))
    # dτ/dt is at most c/(c − v) (approaching): one cut-off for the whole pass-by keeps it free of aliases
    cutoff = PASSBAND * (c - speed) / c
    time = np.arange(count) / rate
    pressure = np.zeros(count)
    for lateral, factor in paths:
        tau = emission_time(time, x0, speed, lateral, c)
        inside = (tau >= 0) & (tau <= drive)
        value = _interpolate(s, tau[inside] * rate, cutoff, int(math.ceil(HALF_WIDTH / cutoff)))
        r = np.hypot(x0 + speed * tau[inside], lateral)
        pressure[inside] += factor * value / r  # s is the pressure at 1 m: spreading 1/r
    la = fast_level(a_weighted(pressure, rate), rate)
    return PassBy(pressure=pressure, rate=int(rate), time=time, la=la, la_max=float(np.max(la)),
                  closest_approach=float(-x0 / speed + paths[0][0] / c), speed=speed, distance=distance,
                  height=height, source_height=source_height, length=length, reflection=reflection)
