"""Spectra of excitation histories: amplitude, PSD, orders, 1/3-octave bands, markers.

All functions take a uniformly sampled history and its time step [s] and return
frequencies in Hz. The amplitude spectrum is scaled so that a sinusoid of
amplitude ``a`` whose frequency falls on a spectral line shows a peak of ``a``
(for any window: the window's coherent gain is divided out). Between lines the
peak is lower (scalloping: up to 36 % for the rectangular window, 15 % for Hann,
0.1 % for the flat-top window).

A periodic record (whole periods of its signal, as a run of whole revolutions is
of the tread's excitation) has every tone on a line: analysed with the rectangular
window its values are the record's Fourier amplitudes 2|X_k|/N, exact, and a window
would only smear each line over its neighbours. A record that is not periodic keeps
a window (Hann by default) against leakage.

References
----------
.. [1] IEC 61260-1:2014, Electroacoustics — Octave-band and fractional-octave-band filters.
.. [2] IEC 61672-1:2013, Electroacoustics — Sound level meters, Annex E (A-weighting).
.. [3] P. D. Welch, "The use of fast Fourier transform for the estimation of power
   spectra", IEEE Trans. Audio Electroacoust. 15 (1967) 70-73.
"""

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.fft

from ._checks import as_finite_array, positive_scalar
from .errors import TreadexError, TreadexWarning

#: Nominal 1/3-octave mid-band frequencies of IEC 61260-1 (Hz), 10 Hz to 20 kHz.
NOMINAL_THIRD_OCTAVE_CENTRES = (
    10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80, 100, 125, 160, 200, 250, 315, 400, 500,
    630, 800, 1000, 1250, 1600, 2000, 2500, 3150, 4000, 5000, 6300, 8000, 10000, 12500,
    16000, 20000,
)  # fmt: skip


def _history(name, signal, time_step):
    values = as_finite_array(name, signal)
    if values.ndim != 1 or values.size < 2:
        raise TreadexError(f"{name}: must be a 1-D history of at least 2 samples, got shape {values.shape}")
    return values, positive_scalar("time_step", time_step, "s")


@dataclass(frozen=True)
class Spectrum:
    """A one-sided spectrum: ``values`` at ``frequency`` [Hz], in ``unit``."""

    frequency: np.ndarray  #: [Hz]
    values: np.ndarray  #: amplitude [unit] or PSD [unit²/Hz]
    kind: str  #: "amplitude" or "psd"
    window: str  #: the scipy window used ("boxcar": rectangular)
    unit: str = ""
    periodic: bool = False  #: a periodic record, rectangular window: ``values`` are its Fourier amplitudes 2|X_k|/N

    @property
    def resolution(self):
        """Line spacing [Hz]."""
        return float(self.frequency[1] - self.frequency[0])


#: Names scipy gives the rectangular window; :func:`amplitude_spectrum` records it as "boxcar".
RECTANGULAR = ("boxcar", "box", "ones", "rect", "rectangular")


def amplitude_spectrum(signal, time_step, window=None, detrend=True, unit="", periodic=False):
    """One-sided amplitude spectrum of a history, scaled to sinusoid amplitude.

    ``A_k = c_k·|X_k| / Σw``, with ``X = rfft(w·x)``, ``c_k = 2`` except at DC and
    Nyquist (``c_k = 1``). A sinusoid ``a·sin(2π f t)`` with ``f`` on a line gives
    ``A = a`` at ``f``. With the rectangular window ``Σw = N``: ``A_k = 2|X_k|/N``.

    Parameters
    ----------
    signal : array_like
        History x(t) [unit], uniformly sampled.
    time_step : float
        Sampling step dt [s].
    window : str, optional
        Any window name of :func:`scipy.signal.get_window` ("boxcar", "hann", "flattop", ...);
        default the rectangular window ("boxcar") for a periodic record, Hann otherwise.
    detrend : bool, default True
        Remove the mean first, so the DC line does not leak into low frequencies.
    unit : str
        Unit label of the history, carried into the result.
    periodic : bool, default False
        The record is whole periods of its signal: its lines are exact with the
        rectangular window, the only window it takes (a TreadexError for another).

    Returns
    -------
    Spectrum
        Frequencies [Hz] and amplitudes [unit]; ``periodic`` and ``window`` say how.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(1000) * 1e-3
    >>> s = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 50 * t), 1e-3)
    >>> float(s.frequency[np.argmax(s.values)]), round(float(s.values.max()), 9)
    (50.0, 3.0)
    """
    x, dt = _history("signal", signal, time_step)
    if window is None:
        window = "boxcar" if periodic else "hann"
    rectangular = isinstance(window, str) and window.lower() in RECTANGULAR
    if periodic and not rectangular:
        raise TreadexError(f"window: a periodic record's lines are exact with the rectangular window (boxcar), "
                           f"got {window!r}; analyse it with periodic=False to window it")
    if detrend:
        x = x - x.mean()
    if rectangular:
        spectrum, window = np.abs(scipy.fft.rfft(x)) / x.size, "boxcar"
    else:
        from scipy.signal import get_window  # here: half a second to import, and the command line seldom needs it

        try:
            w = get_window(window, x.size, fftbins=True)
        except ValueError as exc:
            raise TreadexError(f"window: {window!r} is not a scipy window ({exc})") from None
        spectrum = np.abs(scipy.fft.rfft(w * x)) / w.sum()
    spectrum[1 : (x.size + 1) // 2] *= 2.0  # one-sided: fold the negative frequencies (not DC, not Nyquist)
    frequency = scipy.fft.rfftfreq(x.size, dt)
    return Spectrum(frequency, spectrum, "amplitude", str(window), unit, bool(periodic))


def power_spectral_density(signal, time_step, segment_length=None, window="hann", unit=""):
    """One-sided power spectral density by Welch's method [3]_.

    Its integral over frequency is the mean square of the (detrended) history.

    Parameters
    ----------
    signal : array_like
        History x(t) [unit].
    time_step : float
        Sampling step dt [s].
    segment_length : int, optional
        Samples per Welch segment (50 % overlap); default: the whole history up to 1024.
    window : str, default "hann"
        Window of each segment.
    unit : str
        Unit label of the history.

    Returns
    -------
    Spectrum
        Frequencies [Hz] and PSD [unit²/Hz].
    """
    x, dt = _history("signal", signal, time_step)
    nperseg = min(x.size, 1024) if segment_length is None else int(segment_length)
    if not 2 <= nperseg <= x.size:
        raise TreadexError(f"segment_length: must lie in [2, {x.size}], got {segment_length!r}")
    import scipy.signal

    frequency, psd = scipy.signal.welch(
        x, fs=1.0 / dt, window=window, nperseg=nperseg, detrend="constant", scaling="density"
    )
    return Spectrum(frequency, psd, "psd", str(window), f"{unit}²/Hz" if unit else "1/Hz")


def frequency_to_order(frequency, rotation_frequency):
    """Frequencies as orders of wheel rotation: ``order = f / f_rot``.

    Parameters
    ----------
    frequency : array_like
        Frequencies [Hz].
    rotation_frequency : float
        Wheel rotation frequency V / circumference [Hz].

    Returns
    -------
    numpy.ndarray
        Orders [-] (events per revolution).
    """
    return np.asarray(frequency, float) / positive_scalar("rotation_frequency", rotation_frequency, "Hz")


def third_octave_edges(centres=NOMINAL_THIRD_OCTAVE_CENTRES):
    """Exact base-10 mid-band frequencies and band edges of IEC 61260-1 [1]_.

    The exact mid-band frequency of band x is ``f_m = 1000·10^(x/10)`` Hz; the edges
    are ``f_m·10^(∓1/20)``. Nominal centres (``1250`` …) label the bands.

    Parameters
    ----------
    centres : sequence of float
        Nominal mid-band frequencies [Hz], from :data:`NOMINAL_THIRD_OCTAVE_CENTRES`.

    Returns
    -------
    exact, lower, upper : numpy.ndarray
        Exact mid-band, lower-edge and upper-edge frequencies [Hz].
    """
    nominal = np.asarray(centres, float)
    band = np.round(10 * np.log10(nominal / 1000.0))
    exact = 1000.0 * 10 ** (band / 10)
    return exact, exact * 10 ** (-1 / 20), exact * 10 ** (1 / 20)


def _iec_61672_poles():
    """The four pole frequencies f1-f4 of the A and C weightings [Hz], IEC 61672-1 Annex E, Eq. E.1-E.6."""
    reference, low, high = 1000.0, 10**1.5, 10**3.9  # f_r, f_L, f_H
    d = np.sqrt(0.5)  # D² = 1/2
    c = low**2 * high**2
    b = (1 / (1 - d)) * (reference**2 + low**2 * high**2 / reference**2 - d * (low**2 + high**2))
    f1 = np.sqrt((-b - np.sqrt(b**2 - 4 * c)) / 2)
    f4 = np.sqrt((-b + np.sqrt(b**2 - 4 * c)) / 2)
    f_a = 10**2.45
    f2 = (3 - np.sqrt(5)) / 2 * f_a
    f3 = (3 + np.sqrt(5)) / 2 * f_a
    return float(f1), float(f2), float(f3), float(f4)


#: IEC 61672-1 pole frequencies [Hz]: 20.598997, 107.65265, 737.86223, 12194.217 (the 20.6, 107.7,
#: 737.9 and 12194 Hz often quoted are these rounded).
A_WEIGHTING_POLES = _iec_61672_poles()


def _a_response(f2):
    f1, f2_pole, f3, f4 = A_WEIGHTING_POLES
    return f4**2 * f2**2 / ((f2 + f1**2) * np.sqrt((f2 + f2_pole**2) * (f2 + f3**2)) * (f2 + f4**2))


def a_weighting(frequency):
    """A-weighting in dB, IEC 61672-1 Annex E closed form [2]_, with the standard's exact pole frequencies.

    ``A(f) = 20·log10(R_A(f) / R_A(1 kHz))`` with
    ``R_A = f4² f⁴ / ((f² + f1²)·sqrt((f² + f2²)(f² + f3²))·(f² + f4²))``, the poles
    f1-f4 from Eq. E.1-E.6 (:data:`A_WEIGHTING_POLES`), normalised so that A(1 kHz) = 0
    exactly (the standard's A_1000 = −2.000 dB, here computed rather than rounded).

    Parameters
    ----------
    frequency : array_like
        Frequency [Hz], > 0.

    Returns
    -------
    numpy.ndarray
        Weighting [dB]: -19.1 at 100 Hz, 0.0 at 1 kHz, -2.5 at 10 kHz.
    """
    f2 = np.asarray(frequency, float) ** 2
    return 20 * np.log10(_a_response(f2) / _a_response(1000.0**2))


@dataclass(frozen=True)
class BandLevels:
    """1/3-octave band levels of a history."""

    centre: np.ndarray  #: nominal mid-band frequencies [Hz]
    level_db: np.ndarray  #: band level [dB re ``reference``]; -inf where empty
    mean_square: np.ndarray  #: band mean square [unit²]
    reference: float  #: dB reference [unit] (rms)
    weighting: str  #: "Z" (none) or "A"
    unit: str = ""


def third_octave_levels(signal, time_step, reference=1.0, a_weighted=False, unit="", centres=None):
    """1/3-octave band levels from the periodogram of the (detrended) history.

    The band mean square is the sum of ``|X_k|²`` (rectangular window, one-sided,
    Parseval-scaled) over the lines inside the IEC 61260-1 band edges; the level is
    ``10·log10(mean_square / reference²)`` dB re ``reference`` (rms). A-weighting,
    when asked, multiplies each line's power by ``10^(A(f)/10)``. Bands above Nyquist
    are dropped; bands that hold no spectral line have no level (-inf) — lengthen
    the history to resolve them.

    Parameters
    ----------
    signal : array_like
        History x(t) [unit].
    time_step : float
        Sampling step [s].
    reference : float, default 1.0
        dB reference, rms [unit] (e.g. 1 N for a force: dB re 1 N).
    a_weighted : bool, default False
        Apply IEC 61672-1 A-weighting.
    unit : str
        Unit label of the history.
    centres : sequence of float, optional
        Nominal centres to evaluate [Hz]; default all of IEC 61260-1 below Nyquist.

    Returns
    -------
    BandLevels
    """
    x, dt = _history("signal", signal, time_step)
    reference = positive_scalar("reference", reference, unit)
    x = x - x.mean()
    n = x.size
    power = np.abs(scipy.fft.rfft(x)) ** 2 / n**2
    power[1 : (n + 1) // 2] *= 2.0  # one-sided mean-square per line
    frequency = scipy.fft.rfftfreq(n, dt)
    if a_weighted:
        with np.errstate(divide="ignore"):
            power[1:] *= 10 ** (a_weighting(frequency[1:]) / 10)
        power[0] = 0.0
    nominal = np.asarray(NOMINAL_THIRD_OCTAVE_CENTRES if centres is None else centres, float)
    unknown = sorted(set(nominal.tolist()) - set(NOMINAL_THIRD_OCTAVE_CENTRES))
    if unknown:
        raise TreadexError(f"centres: {unknown[0]:g} Hz is not an IEC 61260-1 nominal 1/3-octave centre")
    exact, lower, upper = third_octave_edges(nominal)
    keep = upper <= 0.5 / dt
    nominal, lower, upper = nominal[keep], lower[keep], upper[keep]
    cumulative = np.concatenate([[0.0], np.cumsum(power)])
    first = np.searchsorted(frequency, lower, side="left")
    last = np.searchsorted(frequency, upper, side="left")
    mean_square = cumulative[last] - cumulative[first]
    with np.errstate(divide="ignore"):
        level = 10 * np.log10(mean_square / reference**2)
    level[last == first] = -np.inf
    return BandLevels(nominal, level, mean_square, reference, "A" if a_weighted else "Z", unit)


def harmonic_markers(fundamental, maximum_frequency, count=None):
    """Frequencies of a fundamental and its harmonics up to ``maximum_frequency``.

    Used for the pitch frequency (pitch count × rotation frequency, the mean pitch
    for variable sequences) and its harmonics.

    Parameters
    ----------
    fundamental : float
        Fundamental frequency [Hz].
    maximum_frequency : float
        Highest frequency to mark [Hz].
    count : int, optional
        At most this many markers.

    Returns
    -------
    numpy.ndarray
        k·fundamental for k = 1, 2, … [Hz].
    """
    fundamental = positive_scalar("fundamental", fundamental, "Hz")
    n = int(np.floor(positive_scalar("maximum_frequency", maximum_frequency, "Hz") / fundamental))
    if count is not None:
        n = min(n, int(count))
    return fundamental * np.arange(1, n + 1)


def pitch_frequency(pitch_count, rotation_frequency):
    """Pitch passing frequency: pitch count × rotation frequency.

    Parameters
    ----------
    pitch_count : int
        Pitches around the circumference [-].
    rotation_frequency : float
        Wheel rotation frequency [Hz].

    Returns
    -------
    float
        Pitch frequency [Hz] (of the mean pitch for variable sequences).
    """
    if isinstance(pitch_count, bool) or int(pitch_count) != pitch_count or pitch_count < 1:
        raise TreadexError(f"pitch_count: must be an integer >= 1, got {pitch_count!r}")
    return int(pitch_count) * positive_scalar("rotation_frequency", rotation_frequency, "Hz")


def check_quasi_static(upper_frequency, tread_natural_frequency):
    """Warn when a requested band reaches above the tread's natural frequency.

    Below the quarter-wave frequency of the tread (Fig. 7) the tread responds
    quasi-statically and the method holds; above it the tread's own dynamics,
    which the method leaves out, matter.

    Parameters
    ----------
    upper_frequency : float
        Highest frequency of interest [Hz].
    tread_natural_frequency : float
        Tread fundamental ``C/(4h)`` [Hz].

    Returns
    -------
    bool
        True when the band lies within the quasi-static range.
    """
    upper = positive_scalar("upper_frequency", upper_frequency, "Hz")
    limit = positive_scalar("tread_natural_frequency", tread_natural_frequency, "Hz")
    if upper > limit:
        warnings.warn(
            f"upper frequency {upper:g} Hz lies above the tread natural frequency {limit:g} Hz: "
            "the quasi-static excitation method does not hold there",
            TreadexWarning,
            stacklevel=2,
        )
        return False
    return True


#: Labels of the markers :func:`spectrum_markers` gives (the plots colour them by label).
PITCH_HARMONICS = "pitch harmonics"
QUASI_STATIC_LIMIT = "tread natural frequency (quasi-static limit)"
NYQUIST = "Nyquist"


def spectrum_markers(run, maximum_frequency, harmonics=5):
    """The frequencies a designer reads a run's spectrum against, by label.

    Parameters
    ----------
    run : core.rolling.run.RollingRun
        Gives the pitch frequency, the tread natural frequency C/(4h) and the
        Nyquist frequency of its sampling.
    maximum_frequency : float
        Top of the spectrum shown [Hz]: pitch harmonics are marked up to it.
    harmonics : int, default 5
        At most this many pitch harmonics (0: none).

    Returns
    -------
    dict
        :data:`PITCH_HARMONICS` → k·pitch frequency [Hz] (left out when there are
        none to mark), :data:`QUASI_STATIC_LIMIT` → [C/(4h)] and :data:`NYQUIST`
        → [Nyquist] [Hz].

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> run = SimpleNamespace(pitch_frequency=700.0, tread_natural_frequency=1833.0,
    ...                       kinematics=SimpleNamespace(nyquist=11000.0))
    >>> marks = spectrum_markers(run, 2500.0, harmonics=5)
    >>> marks[PITCH_HARMONICS].tolist(), marks[NYQUIST]
    ([700.0, 1400.0, 2100.0], [11000.0])
    >>> PITCH_HARMONICS in spectrum_markers(run, 500.0)
    False
    """
    maximum = positive_scalar("maximum_frequency", maximum_frequency, "Hz")
    if isinstance(harmonics, bool) or int(harmonics) != harmonics or harmonics < 0:
        raise TreadexError(f"harmonics: must be an integer >= 0, got {harmonics!r}")
    marks = {}
    pitch = float(run.pitch_frequency)
    if harmonics and 0 < pitch <= maximum:
        marks[PITCH_HARMONICS] = harmonic_markers(pitch, maximum, int(harmonics))
    marks[QUASI_STATIC_LIMIT] = [float(run.tread_natural_frequency)]
    marks[NYQUIST] = [float(run.kinematics.nyquist)]
    return marks
