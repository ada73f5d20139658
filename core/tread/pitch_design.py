"""Pitch-sequence analysis: the order spectrum, the tonal peak, the modulation spectrum and the mould's statistics.

A tread band is ``N`` pitches of a few sizes laid around the circumference ``C``.
Pitch ``j`` has the length ratio ``r_j``; its length is ``ℓ_j = C·r_j/Σr`` and it
starts at ``s_j = ℓ_0 + … + ℓ_{j-1}`` (``s_0 = 0``). The tread-passing excitation
is taken as a unit impulse at every pitch start, so its order-``h`` coefficient
(``h`` cycles per revolution) is

    c_h = |(1/N) Σ_j exp(−2πi·h·s_j/C)|                                  [-]

A constant pitch gives ``c_h = 1`` at multiples of ``N`` and 0 elsewhere; a good
variable sequence spreads the tone of order ``N`` over its neighbours. The
**tonal peak** is ``max c_h`` over the orders ``[⌈N/2⌉, 4N]`` (Varterasian [1]_,
Landers [2]_). The **modulation spectrum** is that of the accumulated arc-length
deviation (Bridgestone [3]_, Knisley [4]_), in mean pitches,

    d_k = (s_k − k·C/N)/(C/N),   k = 0 … N−1                               [-]
    m_q = (2/N)·|Σ_k d_k exp(−2πi·q·k/N)|,   q = 1 … 20 (and q < N/2)        [-]

so a deviation ``d_k = A·cos(2πqk/N)`` gives ``m_q = A``: the amplitude, in
pitches, of the slow drift of the pitch starts that makes the low-order force
and stiffness variation around the tire. Both spectra are unchanged by rotating
or reversing the sequence (the tire is a ring). The runs and neighbours counted
are cyclic, for the same reason.

Sequences are letters (``"SMLLMS"``) or, for many at once, integer codes into
the list of sizes: an ``(n_sequences, N)`` array, which every function here
takes whole (10,000 sequences of 64 pitches in well under a second).

References
----------
.. [1] J. H. Varterasian, "Quieting noise mathematically — its application to
   snow tires", SAE Technical Paper 690520, 1969.
.. [2] S. P. Landers, "Method of reducing tire noise by variable pitch", US
   patent 4,327,792, 1982.
.. [3] Bridgestone, "Pneumatic tire" (pitch variation by the accumulated
   arc-length deviation), US patent 7,769,567, 2010.
.. [4] T. Knisley, "Tire tread pitch sequence design", US patent 11,186,123, 2021.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError, describe
from .pitch import PITCH_RATIOS, parse_pitch_sequence

#: Highest modulation order analysed [cycles per revolution].
MODULATION_ORDERS = 20
#: Sequences analysed at once (bounds the working arrays to about 100 MB).
_BATCH_ELEMENTS = 2_000_000


def tonal_orders(n_pitches, orders=None):
    """The orders ``[lo, hi]`` the tonal peak is taken over: ``[⌈N/2⌉, 4N]`` unless given.

    Examples
    --------
    >>> tonal_orders(64)
    (32, 256)
    >>> tonal_orders(64, (40, 80))
    (40, 80)
    """
    if orders is None:
        return math.ceil(n_pitches / 2), 4 * n_pitches
    try:
        lo, hi = (int(v) for v in orders)
    except (TypeError, ValueError):
        raise TreadexError(f"orders: expected LO:HI, two whole orders, got {describe(orders)}") from None
    if not 1 <= lo <= hi or hi > 100 * n_pitches:
        raise TreadexError(f"orders: need 1 <= LO <= HI <= {100 * n_pitches} (100 N), got {lo}:{hi}")
    return lo, hi


def ratio_vector(sizes, ratios=None):
    """Length ratios [-] of ``sizes`` (letters), from ``ratios`` (default :data:`PITCH_RATIOS`)."""
    table = {str(k).upper(): v for k, v in (PITCH_RATIOS if ratios is None else ratios).items()}
    missing = [s for s in sizes if s not in table]
    if missing:
        raise TreadexError(f"ratios: no ratio for pitch size(s) {''.join(missing)}; given: {', '.join(table)}")
    values = np.array([float(table[s]) for s in sizes])
    if not np.all(np.isfinite(values) & (values > 0)):
        raise TreadexError(f"ratios: must be positive finite numbers, got {dict(zip(sizes, values.tolist()))}")
    return values


def encode(sequence, sizes):
    """Integer codes (index into ``sizes``) of a letter sequence.

    Examples
    --------
    >>> encode("SMLLMS", "SML").tolist()
    [0, 1, 2, 2, 1, 0]
    """
    letters = parse_pitch_sequence(sequence, {s: 1.0 for s in sizes})
    index = {s: i for i, s in enumerate(sizes)}
    return np.array([index[c] for c in letters], dtype=np.int64)


def decode(codes, sizes):
    """Letters of one sequence of integer codes."""
    return "".join(sizes[int(c)] for c in np.asarray(codes))


def pitch_starts(codes, ratio_values):
    """Pitch starts as fractions of the circumference, ``s_j/C`` [-], of every sequence (rows).

    Parameters
    ----------
    codes : array_like of int, shape (n_sequences, N) or (N,)
        Size index of each pitch.
    ratio_values : array_like of float
        Length ratio of each size [-].

    Returns
    -------
    numpy.ndarray, shape like ``codes``
        ``s_j / C`` in [0, 1); ``s_0 = 0``.
    """
    lengths = np.asarray(ratio_values, float)[np.asarray(codes)]
    total = lengths.sum(axis=-1, keepdims=True)
    starts = np.cumsum(lengths, axis=-1) - lengths
    return starts / total


def order_spectrum(codes, ratio_values, orders):
    """The order coefficients ``c_h = |(1/N) Σ_j exp(−2πi·h·s_j/C)|`` [-] of every sequence.

    Parameters
    ----------
    codes : array_like of int, shape (n_sequences, N) or (N,)
        Size index of each pitch.
    ratio_values : array_like of float
        Length ratio of each size [-].
    orders : tuple of int
        ``(lo, hi)``: the orders ``h = lo … hi`` [cycles per revolution].

    Returns
    -------
    numpy.ndarray, shape (n_sequences, hi − lo + 1) or (hi − lo + 1,)
        ``c_h`` for each order.

    Notes
    -----
    The phasors ``z_j = exp(−2πi·s_j/C)`` are raised to ``lo`` once and then
    multiplied by ``z_j`` order by order: one complex product per pitch and order
    instead of an exponential (the tests check it against ``exp`` directly).

    Examples
    --------
    >>> order_spectrum([0, 0, 0, 0], [1.0], (3, 5)).round(12).tolist()  # constant pitch: order N only
    [0.0, 1.0, 0.0]
    """
    codes = np.asarray(codes)
    single = codes.ndim == 1
    codes = np.atleast_2d(codes)
    lo, hi = orders
    n_sequences, n = codes.shape
    out = np.empty((n_sequences, hi - lo + 1))
    batch = max(1, _BATCH_ELEMENTS // max(n, 1))
    for first in range(0, n_sequences, batch):
        starts = pitch_starts(codes[first : first + batch], ratio_values)
        step = np.exp(-2j * np.pi * starts)
        phasor = np.exp(-2j * np.pi * lo * starts)
        for column in range(hi - lo + 1):
            out[first : first + batch, column] = np.abs(phasor.sum(axis=1))
            phasor *= step
    out /= n
    return out[0] if single else out


def modulation_spectrum(codes, ratio_values, max_order=MODULATION_ORDERS):
    """Amplitudes ``m_q`` [pitches] of the accumulated arc-length deviation at orders ``q = 1 … max_order``.

    ``d_k = (s_k − k·C/N)/(C/N)`` and ``m_q = (2/N)·|Σ_k d_k exp(−2πi·q·k/N)|``
    (module docstring); orders at or above ``N/2`` are left out, so fewer than
    ``max_order`` columns come back for a short sequence.

    Returns
    -------
    numpy.ndarray, shape (n_sequences, n_orders) or (n_orders,)

    Examples
    --------
    >>> modulation_spectrum([0, 0, 0, 0, 0, 0], [1.0]).tolist()  # constant pitch: no deviation
    [0.0, 0.0]
    """
    codes = np.asarray(codes)
    single = codes.ndim == 1
    codes = np.atleast_2d(codes)
    n = codes.shape[1]
    top = min(int(max_order), (n - 1) // 2)
    deviation = (pitch_starts(codes, ratio_values) - np.arange(n) / n) * n
    spectrum = np.abs(np.fft.rfft(deviation, axis=1))[:, 1 : top + 1] * (2 / n)
    return spectrum[0] if single else spectrum


def run_lengths(codes):
    """Cyclic runs of equal pitches of one sequence: ``(size codes, lengths)`` in order around the ring.

    A constant sequence is one run of length ``N``.

    Examples
    --------
    >>> [r.tolist() for r in run_lengths([1, 0, 0, 2, 1])]  # the last 1 joins the first
    [[0, 2, 1], [2, 1, 2]]
    """
    codes = np.asarray(codes)
    n = codes.size
    change = np.flatnonzero(codes != np.roll(codes, 1))  # a run starts where the pitch differs from the one before
    if change.size == 0:
        return codes[:1].copy(), np.array([n])
    ends = np.append(change[1:], change[0] + n)
    return codes[change], ends - change


def neighbour_counts(codes, n_sizes):
    """How often each ordered pair of sizes is adjacent around the ring, one sequence: an ``(n_sizes, n_sizes)``
    table."""
    codes = np.asarray(codes)
    table = np.zeros((n_sizes, n_sizes), dtype=np.int64)
    np.add.at(table, (codes, np.roll(codes, -1)), 1)
    return table


@dataclass(frozen=True)
class PitchAnalysis:
    """What :func:`analyse` finds in one sequence (SI: orders in cycles per revolution)."""

    sequence: str
    sizes: str
    ratios: dict
    counts: dict
    orders: tuple
    amplitudes: np.ndarray  #: c_h at orders[0] … orders[1] [-]
    modulation: np.ndarray  #: m_q at q = 1 … [pitches]
    max_run: int
    min_run: int
    neighbours: dict  #: "SM" -> times S is followed by M (cyclic)

    @property
    def n_pitches(self):
        return len(self.sequence)

    @property
    def tonal_peak(self):
        return float(self.amplitudes.max())

    @property
    def tonal_peak_order(self):
        """The lowest order at the tonal peak (to rounding: a constant pitch peaks at every multiple of N)."""
        return int(self.orders[0] + np.flatnonzero(self.amplitudes >= self.tonal_peak - 1e-12)[0])

    @property
    def modulation_peak(self):
        return float(self.modulation.max()) if self.modulation.size else 0.0

    @property
    def modulation_peak_order(self):
        return int(np.argmax(self.modulation)) + 1 if self.modulation.size else None

    def summary(self):
        """The JSON-ready figures ``treadex pitch analyse --json`` prints."""
        return {"sequence": self.sequence, "n_pitches": self.n_pitches, "counts": self.counts,
                "ratios": self.ratios, "tonal_peak": self.tonal_peak, "tonal_peak_order": self.tonal_peak_order,
                "modulation_peak": self.modulation_peak, "modulation_peak_order": self.modulation_peak_order,
                "max_run": self.max_run, "min_run": self.min_run, "neighbours": self.neighbours,
                "orders": list(range(self.orders[0], self.orders[1] + 1)),
                "amplitudes": self.amplitudes.tolist(), "modulation": self.modulation.tolist()}


def sizes_of(ratios=None):
    """Pitch sizes (letters) in ascending order of ratio.

    Examples
    --------
    >>> sizes_of({"L": 1.2, "S": 0.8, "M": 1.0})
    'SML'
    """
    table = {str(k).upper(): v for k, v in (PITCH_RATIOS if ratios is None else ratios).items()}
    try:
        return "".join(sorted(table, key=lambda size: (float(table[size]), size)))
    except (TypeError, ValueError):
        raise TreadexError(f"ratios: must be numbers, got {describe(table)}") from None


def analyse(sequence, ratios=None, orders=None):
    """The order and modulation spectra and the cyclic run and neighbour statistics of one pitch sequence.

    Parameters
    ----------
    sequence : str
        Pitch letters, e.g. ``"SMLLMS"``.
    ratios : dict, optional
        Length ratio of each letter [-] (default :data:`~core.tread.pitch.PITCH_RATIOS`).
    orders : tuple of int, optional
        ``(lo, hi)`` orders of the tonal peak (default ``[⌈N/2⌉, 4N]``).

    Examples
    --------
    >>> result = analyse("M" * 60)
    >>> round(result.tonal_peak, 12), result.tonal_peak_order, result.max_run
    (1.0, 60, 60)
    """
    sizes = sizes_of(ratios)
    values = ratio_vector(sizes, ratios)
    codes = encode(sequence, sizes)
    present = sorted(set(codes.tolist()))
    lo_hi = tonal_orders(codes.size, orders)
    runs_of, runs = run_lengths(codes)
    table = neighbour_counts(codes, len(sizes))
    return PitchAnalysis(
        sequence=decode(codes, sizes), sizes=sizes, ratios={s: float(v) for s, v in zip(sizes, values)},
        counts={sizes[i]: int((codes == i).sum()) for i in present}, orders=lo_hi,
        amplitudes=order_spectrum(codes, values, lo_hi), modulation=modulation_spectrum(codes, values),
        max_run=int(runs.max()), min_run=int(runs.min()),
        neighbours={sizes[a] + sizes[b]: int(table[a, b]) for a in present for b in present if table[a, b]})
