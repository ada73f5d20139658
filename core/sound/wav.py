"""WAV files of sounds: 16-bit PCM or 32-bit float, with the calibrated gain in a LIST/INFO chunk.

:func:`scipy.io.wavfile.write` writes the format and the data; it writes no metadata,
so the LIST/INFO chunk (RIFF's list of text fields [1]_) is appended here and the RIFF
size updated. :func:`scipy.io.wavfile.read` skips a LIST chunk, so any reader still
reads the file; :func:`read_wav` reads the samples and the fields back.

The comment field ``ICMT`` holds ``key=value`` pairs separated by ``; ``, e.g.
``gain=0.0123; gain_unit=Pa/FS; source=radiated; a_weighting=no``: a sample s of the
file stands for ``s·gain`` in the source's unit (full scale is 1.0).

References
----------
.. [1] Microsoft, IBM, *Multimedia Programming Interface and Data Specifications 1.0*
   (1991), the RIFF LIST chunk and its INFO fields (INAM, ICMT, ISFT).
"""

import math
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import TreadexError

#: Full scale of 16-bit PCM.
PCM16_FULL_SCALE = 32767


def _info_chunk(fields):
    body = b"INFO"
    for key, text in fields.items():
        data = str(text).encode("utf-8") + b"\0"
        if len(data) % 2:
            data += b"\0"
        body += key.encode("ascii") + struct.pack("<I", len(data)) + data
    return b"LIST" + struct.pack("<I", len(body)) + body


def comment(values):
    """The ``key=value; …`` text of the ICMT field."""
    return "; ".join(f"{k}={v}" for k, v in values.items())


def wav_bytes(samples, rate, float32=False, title="", values=None):
    """The bytes of a mono WAV file of samples in full-scale units (|s| ≤ 1), with a LIST/INFO chunk.

    Parameters
    ----------
    samples : array_like
        The signal in full-scale units (1.0 = full scale), (N,).
    rate : int
        Sampling rate [Hz].
    float32 : bool
        32-bit float samples; False: 16-bit PCM (rounded to the nearest step of 1/32767).
    title : str
        The INAM field.
    values : dict, optional
        ``key → value`` pairs for the ICMT field (the gain and what the sound is).

    Returns
    -------
    bytes
    """
    import io

    import scipy.io.wavfile

    x = np.asarray(samples, float)
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise TreadexError("samples: must be a finite 1-D signal")
    peak = float(np.max(np.abs(x))) if x.size else 0.0
    if peak > 1.0 + 1e-12:
        raise TreadexError(f"samples: the peak {20 * math.log10(peak):+.2f} dBFS lies above full scale")
    data = x.astype(np.float32) if float32 else np.rint(np.clip(x, -1, 1) * PCM16_FULL_SCALE).astype(np.int16)
    buffer = io.BytesIO()
    scipy.io.wavfile.write(buffer, int(rate), data)
    riff = buffer.getvalue()
    if len(riff) % 2:  # chunks start on even offsets
        riff += b"\0"
    fields = {"INAM": title or "treadex sound", "ISFT": "treadex"}
    if values:
        fields["ICMT"] = comment(values)
    riff += _info_chunk(fields)
    return riff[:4] + struct.pack("<I", len(riff) - 8) + riff[8:]


def write_wav(path, samples, rate, float32=False, title="", values=None):
    """Write :func:`wav_bytes` to ``path`` (a .wav file); the path."""
    path = Path(path)
    if path.suffix.lower() != ".wav":
        raise TreadexError(f"out: {path} is not a .wav file")
    path.write_bytes(wav_bytes(samples, rate, float32, title, values))
    return path


@dataclass(frozen=True)
class WavInfo:
    """A WAV file read back: the samples in full-scale units, the rate and the LIST/INFO fields."""

    samples: np.ndarray  #: full-scale units (16-bit PCM divided by 32767)
    rate: int  #: [Hz]
    fields: dict = field(default_factory=dict)  #: INFO field id → text
    bits: int = 16

    @property
    def values(self):
        """The ``key=value`` pairs of the ICMT field."""
        text = self.fields.get("ICMT", "")
        return dict(part.split("=", 1) for part in text.split("; ") if "=" in part)

    @property
    def gain(self):
        """The source's unit per full scale written in the file, or None."""
        value = self.values.get("gain")
        return None if value is None else float(value)

    @property
    def signal(self):
        """The samples in the source's unit (samples × gain)."""
        gain = self.gain
        if gain is None:
            raise TreadexError("wav: the file states no gain")
        return self.samples * gain


def _info_fields(raw):
    fields, at = {}, 0
    while at < len(raw):
        chunk = raw[at:at + 8]
        if len(chunk) < 8:
            break
        size = struct.unpack("<I", chunk[4:8])[0]
        if chunk[:4] == b"LIST" and raw[at + 8:at + 12] == b"INFO":
            inner, end = at + 12, at + 8 + size
            while inner + 8 <= end:
                key = raw[inner:inner + 4].decode("ascii", "replace")
                length = struct.unpack("<I", raw[inner + 4:inner + 8])[0]
                fields[key] = raw[inner + 8:inner + 8 + length].split(b"\0", 1)[0].decode("utf-8", "replace")
                inner += 8 + length + (length % 2)
        at += 8 + size + (size % 2)
    return fields


def read_wav(source):
    """Read a WAV file written by :func:`write_wav` (or any mono PCM16 / float WAV): a path or the file's bytes.

    Returns
    -------
    WavInfo
    """
    import io

    import scipy.io.wavfile

    raw = bytes(source) if isinstance(source, (bytes, bytearray)) else Path(source).read_bytes()
    if raw[:4] != b"RIFF" or raw[8:12] != b"WAVE":
        raise TreadexError("wav: not a RIFF WAVE file")
    rate, data = scipy.io.wavfile.read(io.BytesIO(raw))
    if data.dtype == np.int16:
        samples, bits = data.astype(float) / PCM16_FULL_SCALE, 16
    else:
        samples, bits = data.astype(float), 8 * data.dtype.itemsize
    return WavInfo(samples=samples, rate=int(rate), fields=_info_fields(raw[12:]), bits=bits)


def ab_sequence(a, b, rate, segment=2.0, fade=0.02, repeats=2):
    """A/B/A/B…: ``segment`` seconds of each sound in turn, each faded in and out (raised cosine, ``fade`` s).

    Parameters
    ----------
    a, b : array_like
        Two sounds at one gain (full-scale units or the source's unit), at ``rate`` [Hz].
    rate : int
        [Hz].
    segment, fade : float
        Length of each part and of its fades [s].
    repeats : int
        Pairs A, B [-].

    Returns
    -------
    numpy.ndarray
        The sequence, (2·repeats·segment·rate,) (shorter sounds give shorter parts).
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = min(int(round(segment * rate)), a.size, b.size)
    ramp = min(int(round(fade * rate)), length // 2)
    window = np.ones(length)
    if ramp:
        rise = 0.5 * (1 - np.cos(np.pi * (np.arange(ramp) + 0.5) / ramp))
        window[:ramp], window[length - ramp:] = rise, rise[::-1]
    return np.concatenate([part[:length] * window for _ in range(int(repeats)) for part in (a, b)])
