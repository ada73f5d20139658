"""What a listener asks for: the source, the rate, the length and the level of a sound, checked on its own.

A listening request is not a design setting: it renders a simulation and determines
none of its results (as a plot's axis does not), so it stays out of the design, its
key and its schema. Its checks give the one-line :class:`~core.errors.TreadexError` of
every face.
"""

import math
from dataclasses import dataclass

from ..errors import TreadexError

#: The sources a sound is made from: three zone forces, the belt's velocity at a point, the proxy's pressure at 1 m.
SOURCES = ("leading", "trailing", "total", "velocity", "radiated")
#: The sources that need the belt's response (:mod:`core.response`).
RESPONSE_SOURCES = ("velocity", "radiated")
#: The output points of the belt's velocity (:func:`core.response.response.patch_points`).
POINTS = ("leading", "centre", "trailing")
#: The audio budget: the longest sound rendered [s] (like the memory budget, it bounds what one request may ask).
MAX_SECONDS = 600.0
#: The audio rates accepted [Hz].
MIN_RATE, MAX_RATE = 8000, 192000
#: The most road revolutions of their own seed rendered for one sound [-].
MAX_ROADS = 64


def _number(name, value, unit=""):
    if isinstance(value, bool):
        raise TreadexError(f"{name}: expected a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise TreadexError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(number):
        raise TreadexError(f"{name}: must be finite, got {value!r}{unit}")
    return number


@dataclass(frozen=True)
class ListeningRequest:
    """How to render a design's excitation as sound (SI).

    Attributes
    ----------
    source : str
        One of :data:`SOURCES`: ``leading``, ``trailing``, ``total`` (zone forces [N]; the
        total is constant by Eq. 5, so it is silent), ``velocity`` (the belt's radial velocity
        at ``point`` [m/s]) or ``radiated`` (the radiated-power proxy's pressure at 1 m [Pa]).
    seconds : float
        Length of the sound [s], at most :data:`MAX_SECONDS`.
    rate : int
        Audio sampling rate [Hz], :data:`MIN_RATE` to :data:`MAX_RATE` (44100 or 48000 usually).
    a_weighting : bool
        Weight every line by IEC 61672-1 A-weighting (:func:`core.spectra.a_weighting`).
    band : float, optional
        Keep only the lines up to this frequency [Hz] (besides the audio Nyquist and the
        simulation's upper frequency).
    peak_dbfs : float, optional
        Normalise the peak to this level [dBFS] (≤ 0); the default when no ``gain`` is given: -1 dBFS.
    gain : float, optional
        A calibrated gain instead: the source's unit per full scale (Pa, N or m/s per 1.0).
    roads : int
        Revolutions of their own road seed (``road.seed``, ``road.seed + 1``, …) joined in turn;
        a road without a seed (smooth, sine, a file) has one.
    point : str
        The output point of the ``velocity`` source, one of :data:`POINTS`.
    crossfade : float
        Length of the raised-cosine crossfade between revolutions of two roads [s].
    """

    source: str = "leading"
    seconds: float = 5.0
    rate: int = 48000
    a_weighting: bool = False
    band: float = None
    peak_dbfs: float = None
    gain: float = None
    roads: int = 4
    point: str = "centre"
    crossfade: float = 0.01

    def __post_init__(self):
        if self.source not in SOURCES:
            raise TreadexError(f"source: {self.source!r} is not one of {', '.join(SOURCES)}")
        if self.point not in POINTS:
            raise TreadexError(f"point: {self.point!r} is not one of {', '.join(POINTS)}")
        seconds = _number("seconds", self.seconds, " s")
        if not 0 < seconds <= MAX_SECONDS:
            raise TreadexError(f"seconds: {self.seconds!r} s lies outside the audio budget (0, {MAX_SECONDS:g}] s")
        rate = _number("rate", self.rate, " Hz")
        if rate != int(rate) or not MIN_RATE <= rate <= MAX_RATE:
            raise TreadexError(f"rate: {self.rate!r} Hz is not a whole number of Hz in {MIN_RATE}-{MAX_RATE}")
        object.__setattr__(self, "seconds", seconds)
        object.__setattr__(self, "rate", int(rate))
        object.__setattr__(self, "a_weighting", bool(self.a_weighting))
        if self.band is not None:
            band = _number("band", self.band, " Hz")
            if band <= 0:
                raise TreadexError(f"band: must be > 0 Hz, got {self.band!r}")
            object.__setattr__(self, "band", band)
        if self.peak_dbfs is not None and self.gain is not None:
            raise TreadexError("peak_dbfs: give a peak in dBFS or a calibrated gain, not both")
        if self.peak_dbfs is not None:
            peak = _number("peak_dbfs", self.peak_dbfs, " dBFS")
            if not -120.0 <= peak <= 0.0:
                raise TreadexError(f"peak_dbfs: {self.peak_dbfs!r} dBFS lies outside [-120, 0]")
            object.__setattr__(self, "peak_dbfs", peak)
        if self.gain is not None:
            gain = _number("gain", self.gain)
            if gain <= 0:
                raise TreadexError(f"gain: must be > 0 (the unit per full scale), got {self.gain!r}")
            object.__setattr__(self, "gain", gain)
        roads = self.roads
        if isinstance(roads, bool) or _number("roads", roads) != int(roads) or not 1 <= int(roads) <= MAX_ROADS:
            raise TreadexError(f"roads: must be a whole number in 1-{MAX_ROADS}, got {roads!r}")
        object.__setattr__(self, "roads", int(roads))
        crossfade = _number("crossfade", self.crossfade, " s")
        if not 0 <= crossfade <= 1.0:
            raise TreadexError(f"crossfade: {self.crossfade!r} s lies outside [0, 1] s")
        object.__setattr__(self, "crossfade", crossfade)

    @property
    def level_peak_dbfs(self):
        """The peak asked for [dBFS], or None with a calibrated gain."""
        if self.gain is not None:
            return None
        return -1.0 if self.peak_dbfs is None else self.peak_dbfs

    @property
    def needs_response(self):
        return self.source in RESPONSE_SOURCES
