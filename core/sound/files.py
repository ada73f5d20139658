"""Designs heard at one gain, as WAV files: the one path of the command line's and the app's sounds.

:func:`render_files` renders the sounds (:func:`~core.sound.synthesis.listen_all`), moves
them past a microphone when asked (:func:`~core.sound.passby.pass_by`), takes the one gain
of them all (:func:`~core.sound.synthesis.shared_gain`) and writes each as WAV bytes with
that gain in its LIST/INFO chunk (:func:`~core.sound.wav.wav_bytes`).
"""

from dataclasses import dataclass

from ..errors import TreadexError
from .request import ListeningRequest


@dataclass(frozen=True)
class PassBySettings:
    """Where the microphone of a pass-by stands (ISO 362-1 by default) and the road's reflection (SI)."""

    distance: float = 7.5  #: from the lane's centre line [m]
    height: float = 1.2  #: above the road [m]
    reflection: float = None  #: the road's reflection factor Q (None: free field)


@dataclass(frozen=True, eq=False)
class RenderedSounds:
    """What :func:`render_files` made: the sounds, their pass-bys, the signals written, the gain and the files."""

    sounds: list  #: :class:`~core.sound.synthesis.Sound` of each design
    passes: list  #: :class:`~core.sound.passby.PassBy` of each design (empty without a pass-by)
    signals: list  #: the signals written, in the source's unit (the sounds' or their pass-bys' pressures)
    gain: float  #: the source's unit per full scale, shared
    files: list  #: WAV bytes of each design
    unit: str  #: the source's unit

    @property
    def gain_values(self):
        """The LIST/INFO ``key=value`` pairs every file carries."""
        return {"gain": repr(self.gain), "gain_unit": f"{self.unit}/FS"}


def render_files(designs, request=None, titles=None, passing=None, float32=False, cache=None, progress=None):
    """Designs' sounds at one gain as WAV files (and their pass-bys).

    Parameters
    ----------
    designs : sequence of core.design.Design
    request : ListeningRequest, optional
    titles : sequence of str, optional
        The files' INAM titles (default "treadex: <source>").
    passing : PassBySettings, optional
        Move each sound past a microphone at its design's speed (the source must be a
        pressure: ``radiated``).
    float32 : bool
        32-bit float samples; default 16-bit PCM.
    cache, progress
        As in :func:`~core.sound.synthesis.listen`.

    Returns
    -------
    RenderedSounds
    """
    from .passby import pass_by
    from .synthesis import listen_all, shared_gain
    from .wav import wav_bytes

    request = ListeningRequest() if request is None else request
    designs = list(designs)
    if passing is not None and request.source != "radiated":
        raise TreadexError(f"pass-by: the source must be a pressure at 1 m (radiated), got {request.source}")
    sounds, gain = listen_all(designs, request, cache, progress)
    signals, passes = [s.samples for s in sounds], []
    if passing is not None:
        passes = [pass_by(s.samples, s.rate, d.operating.speed, distance=passing.distance, height=passing.height,
                          reflection=passing.reflection) for s, d in zip(sounds, designs)]
        signals = [p.pressure for p in passes]
        gain = shared_gain(sounds, request, signals)
    titles = list(titles) if titles is not None else [f"treadex: {request.source}"] * len(designs)
    unit = sounds[0].unit
    values = {"gain": repr(gain), "gain_unit": f"{unit}/FS", "source": request.source,
              "a_weighting": "yes" if request.a_weighting else "no", "pass_by": "no" if passing is None else "yes"}
    files = [wav_bytes(x / gain, request.rate, float32, title,
                       values | {"pitch_tone_hz": f"{s.pitch_tone:.6g}", "design_key": d.key})
             for x, s, d, title in zip(signals, sounds, designs, titles)]
    return RenderedSounds(sounds=sounds, passes=passes, signals=signals, gain=gain, files=files, unit=unit)
