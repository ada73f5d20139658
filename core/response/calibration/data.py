"""Measured belt data read from CSV files: natural frequencies by mode order, and a driving-point mobility.

Every dimensional column carries its unit in the header, either as a suffix
(``frequency_hz``) or in brackets (``frequency [Hz]``); a dimensional column without
a unit is refused, naming it. The orders ``n`` and ``m``, ``damping_ratio`` and
``loss_factor`` are dimensionless. The values are converted to SI on reading.

Modal file: ``n``, ``m``, ``frequency_hz`` and optionally ``damping_ratio`` (ζ) or
``loss_factor`` (η = 2ζ). A row with ``n`` and ``m`` empty is an unlabelled mode,
matched to the model's modes during the fit.

Mobility file: ``frequency_hz`` and either ``mobility_real``/``mobility_imag`` or
``magnitude``/``phase_deg``, the mobility in m s⁻¹ N⁻¹ (``_m_s_n``, or ``[m/(s N)]``).
"""

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...errors import TreadexError

#: Units of each quantity, by the spelling accepted in a header, to SI.
FREQUENCY_UNITS = {"hz": 1.0, "khz": 1e3}
MOBILITY_UNITS = {"m_s_n": 1.0, "m/(s n)": 1.0, "m/s/n": 1.0, "m s^-1 n^-1": 1.0, "m s-1 n-1": 1.0,
                  "mm_s_n": 1e-3, "mm/(s n)": 1e-3, "mm/s/n": 1e-3}
PHASE_UNITS = {"deg": math.pi / 180, "rad": 1.0}
_DIMENSIONAL = {"frequency": FREQUENCY_UNITS, "mobility_real": MOBILITY_UNITS, "mobility_imag": MOBILITY_UNITS,
                "magnitude": MOBILITY_UNITS, "phase": PHASE_UNITS}
_DIMENSIONLESS = ("n", "m", "damping_ratio", "loss_factor")


@dataclass(frozen=True, eq=False)
class ModalData:
    """Measured natural frequencies (SI), one row per mode; ``n``/``m`` NaN where the mode is unlabelled."""

    n: np.ndarray  #: circumferential orders (NaN: unlabelled), (K,)
    m: np.ndarray  #: lateral orders (NaN: unlabelled), (K,)
    frequency: np.ndarray  #: natural frequencies [Hz], (K,)
    loss_factor: np.ndarray = None  #: loss factors η [-] (from ζ: η = 2ζ), (K,), or None
    source: str = "modes"  #: the file's name, for messages and reports

    @property
    def labelled(self):
        """True where the mode's (n, m) is given, (K,)."""
        return ~np.isnan(self.n)

    @property
    def count(self):
        return int(self.frequency.size)


@dataclass(frozen=True, eq=False)
class MobilityData:
    """A measured driving-point mobility v/F (SI): one complex value per frequency."""

    frequency: np.ndarray  #: strictly increasing frequencies [Hz], (F,)
    mobility: np.ndarray  #: complex mobility [m s⁻¹ N⁻¹], (F,)
    source: str = "mobility"  #: the file's name

    @property
    def count(self):
        return int(self.frequency.size)


def _columns(frame, source):
    """{quantity: (column name, SI scale)} of a CSV's header; refuses unknown, unit-less and repeated quantities."""
    found = {}
    for column in frame.columns:
        text = str(column).strip()
        bracket = re.fullmatch(r"(.+?)\s*\[(.+)\]", text)
        stem, unit = (bracket.group(1).strip().lower(), bracket.group(2).strip().lower()) if bracket else \
            (text.lower(), None)
        if stem in _DIMENSIONLESS:
            quantity, scale = stem, 1.0
        else:
            quantity = next((q for q in _DIMENSIONAL if stem == q or stem.startswith(q + "_")), None)
            if quantity is None:
                raise TreadexError(f"{source}: column {text!r} is not one of n, m, frequency, damping_ratio, "
                                   "loss_factor, mobility_real, mobility_imag, magnitude, phase")
            if unit is None:
                unit = stem[len(quantity) + 1:] if stem != quantity else None
            if not unit:
                units = ", ".join(f"{quantity}_{u}" for u in _DIMENSIONAL[quantity] if "_" not in u and "/" not in u
                                  and " " not in u) or f"{quantity}_m_s_n"
                raise TreadexError(f"{source}: column {text!r} has no unit; write the unit in the header "
                                   f"({units})")
            if unit not in _DIMENSIONAL[quantity]:
                raise TreadexError(f"{source}: column {text!r}: unit {unit!r} is not one of "
                                   f"{', '.join(_DIMENSIONAL[quantity])}")
            scale = _DIMENSIONAL[quantity][unit]
        if quantity in found:
            raise TreadexError(f"{source}: columns {found[quantity][0]!r} and {text!r} give the same quantity "
                               "(mixed units?); keep one")
        found[quantity] = (column, scale)
    return found


def _read_frame(path_or_buffer, source):
    import pandas as pd

    try:
        frame = pd.read_csv(path_or_buffer, skipinitialspace=True, comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise TreadexError(f"{source}: not a readable CSV ({str(exc).splitlines()[0]})") from None
    if frame.empty:
        raise TreadexError(f"{source}: no rows")
    return frame


def _numbers(frame, column, source, label):
    import pandas as pd

    values = pd.to_numeric(frame[column], errors="coerce").to_numpy(float)
    bad = np.flatnonzero(np.isnan(values) & frame[column].notna().to_numpy())
    if bad.size:
        raise TreadexError(f"{source}: {label} of row {bad[0] + 1} is not a number: {frame[column].iloc[bad[0]]!r}")
    return values


def _source(path_or_buffer, name):
    if name is not None:
        return name
    return Path(path_or_buffer).name if isinstance(path_or_buffer, (str, Path)) else "modes"


def read_modes(path_or_buffer, name=None):
    """Read a modal CSV (:class:`ModalData`).

    Parameters
    ----------
    path_or_buffer : str, pathlib.Path or file-like
        The CSV: ``n``, ``m``, ``frequency_hz`` and optionally ``damping_ratio`` or ``loss_factor``.
    name : str, optional
        The name messages use (default: the file's name).

    Raises
    ------
    TreadexError
        A column without a unit, a missing column, mixed units, a negative, zero or NaN frequency, a half-labelled
        row, a non-integer or negative order, or a repeated (n, m).

    Examples
    --------
    >>> import io
    >>> data = read_modes(io.StringIO("n,m,frequency_hz\\n0,1,91.5\\n1,1,95.0\\n,,104.8\\n"))
    >>> data.count, data.labelled.tolist()
    (3, [True, True, False])
    """
    source = _source(path_or_buffer, name)
    frame = _read_frame(path_or_buffer, source)
    columns = _columns(frame, source)
    if "frequency" not in columns:
        raise TreadexError(f"{source}: no frequency column; give frequency_hz")
    if "n" not in columns or "m" not in columns:
        raise TreadexError(f"{source}: give the columns n and m (left empty for an unlabelled mode)")
    extra = set(columns) - {"n", "m", "frequency", "damping_ratio", "loss_factor"}
    if extra:
        raise TreadexError(f"{source}: column {columns[sorted(extra)[0]][0]!r} does not belong in a modal file")
    if "damping_ratio" in columns and "loss_factor" in columns:
        raise TreadexError(f"{source}: give damping_ratio or loss_factor, not both")
    frequency = _numbers(frame, columns["frequency"][0], source, "frequency") * columns["frequency"][1]
    for row, f in enumerate(frequency):
        if not (math.isfinite(f) and f > 0):
            raise TreadexError(f"{source}: frequency of row {row + 1} must be a positive number, got {float(f)!r} Hz")
    n = _numbers(frame, columns["n"][0], source, "n")
    m = _numbers(frame, columns["m"][0], source, "m")
    for row in range(n.size):
        if np.isnan(n[row]) != np.isnan(m[row]):
            raise TreadexError(f"{source}: row {row + 1} gives one of n and m; give both, or neither (unlabelled)")
        for label, value in (("n", n[row]), ("m", m[row])):
            if not np.isnan(value) and (value < 0 or value != round(value)):
                raise TreadexError(f"{source}: {label} of row {row + 1} must be a whole number >= 0, "
                                   f"got {float(value)!r}")
    pairs = [(int(a), int(b)) for a, b in zip(n, m) if not np.isnan(a)]
    seen = set()
    for pair in pairs:
        if pair in seen:
            raise TreadexError(f"{source}: mode (n, m) = {pair} is given twice")
        seen.add(pair)
    loss = None
    for key, factor in (("damping_ratio", 2.0), ("loss_factor", 1.0)):
        if key in columns:
            loss = _numbers(frame, columns[key][0], source, key) * factor
            for row, value in enumerate(loss):
                if not (math.isfinite(value) and value > 0):
                    raise TreadexError(f"{source}: {key} of row {row + 1} must be a positive number, "
                                       f"got {float(value)!r}")
    return ModalData(n=n, m=m, frequency=frequency, loss_factor=loss, source=source)


def read_mobility(path_or_buffer, name=None):
    """Read a driving-point mobility CSV (:class:`MobilityData`).

    Parameters
    ----------
    path_or_buffer : str, pathlib.Path or file-like
        The CSV: ``frequency_hz`` and ``mobility_real_m_s_n``/``mobility_imag_m_s_n`` or
        ``magnitude_m_s_n``/``phase_deg``.
    name : str, optional
        The name messages use (default: the file's name).

    Raises
    ------
    TreadexError
        A column without a unit, mixed units, a frequency column that does not strictly increase, a non-positive
        frequency, a NaN value or a zero magnitude.

    Examples
    --------
    >>> import io
    >>> data = read_mobility(io.StringIO("frequency_hz,magnitude_m_s_n,phase_deg\\n100,1e-3,90\\n200,2e-3,0\\n"))
    >>> data.count, abs(complex(data.mobility[0]).imag - 1e-3) < 1e-18
    (2, True)
    """
    source = _source(path_or_buffer, name)
    frame = _read_frame(path_or_buffer, source)
    columns = _columns(frame, source)
    if "frequency" not in columns:
        raise TreadexError(f"{source}: no frequency column; give frequency_hz")
    cartesian, polar = {"mobility_real", "mobility_imag"}, {"magnitude", "phase"}
    given = set(columns) - {"frequency"}
    if given == cartesian:
        keys = ("mobility_real", "mobility_imag")
    elif given == polar:
        keys = ("magnitude", "phase")
    else:
        raise TreadexError(f"{source}: give frequency_hz with mobility_real and mobility_imag, or with magnitude and "
                           f"phase_deg; got {', '.join(str(c) for c in frame.columns)}")
    if keys[0] == "mobility_real" and columns[keys[0]][1] != columns[keys[1]][1]:
        raise TreadexError(f"{source}: columns {columns[keys[0]][0]!r} and {columns[keys[1]][0]!r} are in different "
                           "units (mixed units); give both in one")
    frequency = _numbers(frame, columns["frequency"][0], source, "frequency") * columns["frequency"][1]
    values = [_numbers(frame, columns[k][0], source, k) * columns[k][1] for k in keys]
    for label, array in (("frequency", frequency), (keys[0], values[0]), (keys[1], values[1])):
        bad = np.flatnonzero(~np.isfinite(array))
        if bad.size:
            raise TreadexError(f"{source}: {label} of row {bad[0] + 1} must be a finite number, got "
                               f"{float(array[bad[0]])!r}")
    if frequency[0] <= 0:
        raise TreadexError(f"{source}: frequency of row 1 must be > 0, got {float(frequency[0])!r} Hz")
    steps = np.flatnonzero(np.diff(frequency) <= 0)
    if steps.size:
        row = steps[0] + 2
        raise TreadexError(f"{source}: the frequency column must increase; row {row} gives "
                           f"{float(frequency[row - 1])!r} Hz after {float(frequency[row - 2])!r} Hz")
    if keys[0] == "magnitude":
        if np.any(values[0] <= 0):
            row = int(np.flatnonzero(values[0] <= 0)[0]) + 1
            raise TreadexError(f"{source}: magnitude of row {row} must be > 0, got {float(values[0][row - 1])!r}")
        mobility = values[0] * np.exp(1j * values[1])
    else:
        mobility = values[0] + 1j * values[1]
        if np.any(mobility == 0):
            row = int(np.flatnonzero(mobility == 0)[0]) + 1
            raise TreadexError(f"{source}: the mobility of row {row} is 0")
    return MobilityData(frequency=frequency, mobility=mobility, source=source)
