"""A simulation as sound: the line spectrum of a record of whole revolutions, synthesised exactly at an audio rate.

A record of whole revolutions is one period of a periodic excitation (the tread comes
round again). Its rectangular-window DFT (taken here, not through :mod:`core.spectra`)
gives every line at k/T of the record's length T, with its amplitude and phase, and the
periodic signal is exactly ``x(t) = Re Σ_k a_k·exp(2πi·k·t/T)`` [1]_. The lines kept lie
below the lower of the audio Nyquist and the simulation's band (its upper frequency of
interest, and the response's top band for the belt's sources).

At the audio rate f_s one period is rendered as ``M = round(T·f_s)`` samples by an
inverse real FFT of the lines: the lines sit on the audio FFT's bins, so the period
repeats sample-exactly and a sound of any length is the period read round and round.
Rounding T·f_s to whole samples plays the record at a speed changed by at most
``1/(2·T·f_s)`` (1.2e-4 for one revolution at 80 km/h and 48 kHz); the sound's
:attr:`Sound.speed` and :attr:`Sound.pitch_tone` are the rendered ones.

The road does not repeat audibly: revolutions of their own road seed take turns, each
joined to the next by a raised-cosine crossfade (the two weights add up to one, so the
tread's part, common to both, passes unchanged).

References
----------
.. [1] A. V. Oppenheim, R. W. Schafer, *Discrete-Time Signal Processing*, 3rd ed., Pearson,
   2010, §8.1-8.5 (the discrete Fourier series of a periodic sequence).
"""

import math
from dataclasses import dataclass

import numpy as np
import scipy.fft

from ..errors import TreadexError
from ..response.radiation import AIR_DENSITY, SOUND_SPEED
from ..rolling.run import FLAT_SPECTRUM
from ..spectra import a_weighting
from .request import ListeningRequest

#: The unit of each source's signal.
UNITS = {"leading": "N", "trailing": "N", "total": "N", "velocity": "m/s", "radiated": "Pa"}
#: Road kinds whose heights come from a seed (another seed, another road).
SEEDED_ROADS = ("random", "aggregate")


#: The JSON key of a gain in each unit (the source's unit per full scale).
GAIN_KEYS = {"Pa": "gain_pa_per_fs", "N": "n_per_fs", "m/s": "m_per_s_per_fs"}


def gain_key(unit):
    """The key a gain in ``unit`` per full scale is reported under: gain_pa_per_fs, n_per_fs or m_per_s_per_fs."""
    return GAIN_KEYS[unit]


def source_unit(source):
    """The unit of a source's signal: N (zone forces), m/s (belt velocity) or Pa (pressure at 1 m)."""
    if source not in UNITS:
        raise TreadexError(f"source: {source!r} is not one of {', '.join(UNITS)}")
    return UNITS[source]


@dataclass(frozen=True, eq=False)
class LineSpectrum:
    """The lines of a periodic record: ``x(t) = Re Σ amplitude_k·exp(2πi·frequency_k·t)``.

    Attributes
    ----------
    frequency : numpy.ndarray
        k/T [Hz], k ≥ 1 (no DC: a sound has no mean), (K,).
    amplitude : numpy.ndarray
        Complex one-sided peak amplitudes [unit], (K,).
    period : float
        The record's length T (whole revolutions) [s].
    unit : str
    revolutions : int
        Revolutions of the record [-].
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    period: float
    unit: str
    revolutions: int = 1

    @property
    def order(self):
        """The lines' indices k [-]."""
        return np.rint(self.frequency * self.period).astype(int)


def _whole_revolutions(kinematics):
    revolutions = kinematics.distance / kinematics.circumference
    whole = round(revolutions)
    if whole < 1 or abs(revolutions - whole) > 1e-9 * revolutions:
        raise TreadexError(f"operating: a record to synthesise must be whole revolutions, got {revolutions:.6g}")
    return int(whole)


def _response_of(simulation, source):
    try:
        return simulation.response
    except TreadexError as exc:
        raise TreadexError(f"source: {source!r} needs the belt's response, which cannot be solved "
                           f"({str(exc).splitlines()[0]})") from None


def record_lines(simulation, source="leading", point="centre"):
    """The line spectrum of a simulation's record for one source (its whole revolutions as one period).

    Parameters
    ----------
    simulation : core.simulation.Simulation
        A run of whole revolutions.
    source : str
        ``leading``, ``trailing`` or ``total`` (the zone's force [N], the rectangular-window DFT
        of the record up to the design's ``analysis.upper_frequency`` and the record's Nyquist;
        lines below :data:`~core.rolling.run.FLAT_SPECTRUM` of the load are round-off, and are 0);
        ``velocity`` (the belt's radial velocity at ``point`` [m/s]) or ``radiated`` (the
        radiated-power proxy's pressure at 1 m [Pa], free field: ``|p| = sqrt(ρ0·c0·P/(2π))``
        per line, with the phase of the velocity at the patch centre) from
        :attr:`~core.simulation.Simulation.response`.
    point : str
        ``leading``, ``centre`` or ``trailing`` (the velocity's output point).

    Returns
    -------
    LineSpectrum
    """
    run = simulation.run
    kinematics = run.kinematics
    revolutions = _whole_revolutions(kinematics)
    period = kinematics.duration
    unit = source_unit(source)
    if source in ("leading", "trailing", "total"):
        result = run.result
        history = result.total_force if source == "total" else result.zone_force[source]
        steps = history.size
        spectrum = scipy.fft.rfft(np.asarray(history, float)) * (2.0 / steps)
        frequency = scipy.fft.rfftfreq(steps, kinematics.time_step)
        top = min(run.upper_frequency, kinematics.nyquist)
        keep = (frequency > 0) & (frequency < top * (1 + 1e-12)) & (np.arange(frequency.size) < steps / 2)
        spectrum[np.abs(spectrum) <= FLAT_SPECTRUM * result.setup.load] = 0.0  # round-off (the total: Eq. 5)
        return LineSpectrum(frequency[keep], spectrum[keep], period, unit, revolutions)
    response = _response_of(simulation, source)
    frequency = response.frequency
    if source == "velocity":
        amplitude = response.point_velocity[point]
    else:
        phase = np.exp(1j * np.angle(response.point_velocity["centre"]))
        amplitude = np.sqrt(AIR_DENSITY * SOUND_SPEED * np.asarray(response.radiated_power) / (2 * math.pi)) * phase
    keep = (frequency > 0) & (np.arange(frequency.size) < response.steps / 2)
    return LineSpectrum(frequency[keep], np.asarray(amplitude)[keep], period, unit, revolutions)


@dataclass(frozen=True, eq=False)
class Sound:
    """A rendered sound in its source's unit (not yet scaled to full scale).

    Attributes
    ----------
    samples : numpy.ndarray
        The signal [unit], float64.
    rate : int
        Sampling rate [Hz].
    source : str
    unit : str
    period_samples : int
        Samples of one record period M [-].
    revolutions : int
        Revolutions per period [-].
    pitch_count : int
        Pitches round the tread [-].
    circumference : float
        The tread band's length [m].
    a_weighted : bool
    lines : tuple of LineSpectrum
        The records' lines, one per road.
    rendered_lines : numpy.ndarray
        The orders k kept (below the audio Nyquist and the band) [-].
    """

    samples: np.ndarray
    rate: int
    source: str
    unit: str
    period_samples: int
    revolutions: int
    pitch_count: int
    circumference: float
    a_weighted: bool
    lines: tuple
    rendered_lines: np.ndarray

    @property
    def seconds(self):
        return self.samples.size / self.rate

    @property
    def time(self):
        """Time of every sample [s]."""
        return np.arange(self.samples.size) / self.rate

    @property
    def revolution_frequency(self):
        """Revolutions per second as rendered [Hz]."""
        return self.revolutions * self.rate / self.period_samples

    @property
    def speed(self):
        """The rolling speed as rendered [m/s] (the design's, rounded to a whole-sample period)."""
        return self.revolution_frequency * self.circumference

    @property
    def pitch_tone(self):
        """The pitch-passing tone N·V/C as rendered [Hz]."""
        return self.pitch_count * self.revolution_frequency

    @property
    def peak(self):
        """max |x| [unit]."""
        return float(np.max(np.abs(self.samples))) if self.samples.size else 0.0


def _period(lines, samples, band, weighted, rate):
    """One period of M samples from the lines below ``band``, A-weighted at their rendered frequencies."""
    k = lines.order
    rendered = k * rate / samples  # k·f_s/M [Hz]
    keep = (k < samples / 2) & (rendered <= band)
    amplitude = lines.amplitude[keep].astype(complex)
    if weighted:
        amplitude = amplitude * 10 ** (a_weighting(rendered[keep]) / 20)
    spectrum = np.zeros(samples // 2 + 1, complex)
    spectrum[k[keep]] = amplitude * (samples / 2.0)
    return scipy.fft.irfft(spectrum, n=samples), k[keep]


def render(lines, request, pitch_count, circumference):
    """The sound of one or more records (one per road): periods read round, joined by crossfades.

    Parameters
    ----------
    lines : sequence of LineSpectrum
        One per road, all of one period (the same tread at the same speed).
    request : ListeningRequest
        The rate, the length, the band and the weighting.
    pitch_count : int
        Pitches round the tread [-].
    circumference : float
        The tread band's length [m].

    Returns
    -------
    Sound
    """
    lines = tuple(lines)
    if not lines:
        raise TreadexError("lines: no record to render")
    first = lines[0]
    for other in lines[1:]:
        if abs(other.period - first.period) > 1e-9 * first.period or other.revolutions != first.revolutions:
            raise TreadexError(f"lines: records of {first.period:.6g} s and {other.period:.6g} s cannot take turns")
    rate = request.rate
    period = int(round(first.period * rate))
    if period < 2:
        raise TreadexError(f"rate: {rate} Hz renders a record of {first.period:.3g} s in fewer than 2 samples")
    band = math.inf if request.band is None else request.band
    periods, orders = zip(*(_period(one, period, band, request.a_weighting, rate) for one in lines))
    periods = np.stack(periods)
    total = int(round(request.seconds * rate))
    n = np.arange(total)
    position = n % period
    roads = len(lines)
    samples = periods[(n // period) % roads, position] if roads > 1 else periods[0, position]
    fade = min(int(round(request.crossfade * rate)), period) // 2 * 2
    if roads > 1 and fade:
        boundary = (n + period // 2) // period  # the nearest revolution boundary
        offset = n - boundary * period
        near = (np.abs(offset + 0.5) < fade / 2) & (boundary >= 1)
        at, b, d = n[near], boundary[near], offset[near]
        weight = 0.5 * (1 - np.cos(np.pi * (d + fade / 2 + 0.5) / fade))  # 0 → 1 across the boundary
        samples = samples.copy()
        samples[at] = (1 - weight) * periods[(b - 1) % roads, position[at]] + weight * periods[b % roads, position[at]]
    return Sound(samples=samples, rate=rate, source="", unit=first.unit, period_samples=period,
                 revolutions=first.revolutions, pitch_count=int(pitch_count), circumference=float(circumference),
                 a_weighted=request.a_weighting, lines=lines, rendered_lines=orders[0])


def record_design(design, road=0):
    """The design of the ``road``-th record: one revolution, on the road of seed ``road.seed + road``."""
    changes = {"operating.revolutions": 1.0, "operating.distance": None, "operating.duration": None}
    if design.road.kind in SEEDED_ROADS and road:
        from ..design.sections import MAX_SEED

        changes["road.seed"] = (design.road.seed + road) % (MAX_SEED + 1)
    return design.replace(changes)


def listen(design, request=None, cache=None, progress=None):
    """A design's excitation as sound: the one path every face takes.

    Parameters
    ----------
    design : core.design.Design
    request : ListeningRequest, optional
        Default: ``ListeningRequest()`` (the leading zone, 5 s at 48 kHz).
    cache : core.cache.ResultCache, optional
        Where the records' stages are kept (default: the process's shared cache).
    progress : callable, optional
        ``progress(fraction, message)`` after each record; it may raise to stop.

    Returns
    -------
    Sound
        In the source's unit; scale it with :func:`shared_gain` and write it with
        :func:`core.sound.wav.write_wav`.

    Examples
    --------
    >>> from core import Design
    >>> design = Design().replace({"road.kind": "smooth", "tread.element_size": 4e-3,
    ...                            "analysis.upper_frequency": 1500.0})
    >>> sound = listen(design, ListeningRequest(seconds=0.5, rate=48000))
    >>> sound.samples.size, sound.unit, abs(sound.pitch_tone / 738.9 - 1) < 1e-3
    (24000, 'N', True)
    """
    import warnings

    from ..simulation import simulate

    request = ListeningRequest() if request is None else request
    roads = request.roads if design.road.kind in SEEDED_ROADS else 1
    lines = []
    for road in range(roads):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the records' notes are the design's own (simulate lists them)
            simulation = simulate(record_design(design, road), cache=cache, warn=False)
        lines.append(record_lines(simulation, request.source, request.point))
        if progress is not None:
            progress((road + 1) / roads, f"record {road + 1} of {roads} ({request.source})")
    pattern = simulation.pattern
    sound = render(lines, request, pattern.pitch_count, pattern.circumferential_length)
    return _named(sound, request.source)


def _named(sound, source):
    object.__setattr__(sound, "source", source)
    return sound


def shared_gain(sounds, request, signals=None):
    """The one gain [unit per full scale] of sounds compared: the calibrated one, or the peak's.

    With ``request.gain`` every sound must fit in full scale; otherwise the loudest
    sound's peak lands on ``request.level_peak_dbfs``. ``signals`` (one array per sound,
    e.g. their pass-by pressures) are scaled instead of the sounds' own samples.

    Raises
    ------
    TreadexError
        A sound too loud for the calibrated gain, or a silent sound to normalise.
    """
    sounds = list(sounds)
    peaks = [s.peak for s in sounds] if signals is None else [
        float(np.max(np.abs(x))) if np.size(x) else 0.0 for x in signals]
    peak = max(peaks)
    if request.gain is not None:
        if peak > request.gain:
            loudest = sounds[int(np.argmax(peaks))]
            raise TreadexError(f"gain: {request.gain:g} {loudest.unit} per full scale clips the {loudest.source} "
                               f"sound (its peak is {20 * math.log10(peak / request.gain):+.2f} dBFS)")
        return request.gain
    if peak <= 0:
        raise TreadexError(f"source: the {sounds[0].source} signal is silent (constant over the run: the total force "
                           "is the load at every step), so it has no peak to normalise; give a calibrated gain")
    return peak / 10 ** (request.level_peak_dbfs / 20)


def listen_all(designs, request=None, cache=None, progress=None):
    """Several designs' sounds at one gain (:func:`shared_gain`): what an A/B (or before/after) player plays.

    Returns
    -------
    tuple
        ``(sounds, gain)``: a list of :class:`Sound`, gain [unit per full scale].
    """
    request = ListeningRequest() if request is None else request
    designs = list(designs)
    sounds = []
    for index, design in enumerate(designs):
        part = None if progress is None else (
            lambda f, m, i=index: progress((i + f) / len(designs), f"sound {i + 1} of {len(designs)}: {m}"))
        sounds.append(listen(design, request, cache, part))
    return sounds, shared_gain(sounds, request)


def listen_pair(design_a, design_b, request=None, cache=None, progress=None):
    """Two designs' sounds at one gain (A/B comparisons are fair only at the same gain).

    Returns
    -------
    tuple
        ``(sound_a, sound_b, gain)``, gain [unit per full scale] (:func:`shared_gain`).
    """
    request = ListeningRequest() if request is None else request
    half = None if progress is None else (lambda part: (lambda f, m: progress(0.5 * (part + f), f"{'AB'[part]}: {m}")))
    a = listen(design_a, request, cache, None if half is None else half(0))
    b = listen(design_b, request, cache, None if half is None else half(1))
    return a, b, shared_gain((a, b), request)
