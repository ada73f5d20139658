"""Hear the tread: a simulation as a sound signal, a pass-by, and WAV files with their gain.

:mod:`~core.sound.request` holds what a listener asks for (:class:`ListeningRequest`,
checked on its own: it renders a result and determines none, so it is not part of the
design), :mod:`~core.sound.synthesis` the line spectrum of a record of whole
revolutions and its exact periodic synthesis at an audio rate,
:mod:`~core.sound.passby` the moving source past a microphone (ISO 362-1 geometry) and
:mod:`~core.sound.wav` the WAV files, whose calibrated gain is written in a LIST/INFO chunk, and
:mod:`~core.sound.files` designs heard at one gain as WAV files (the command line's and the app's path).
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["files", "passby", "request", "synthesis", "wav"],
    submod_attrs={
        "request": ["ListeningRequest", "SOURCES", "MAX_SECONDS", "MIN_RATE", "MAX_RATE"],
        "synthesis": ["LineSpectrum", "Sound", "gain_key", "listen", "listen_all", "listen_pair", "record_lines",
                      "render", "shared_gain", "source_unit"],
        "passby": ["PassBy", "pass_by", "a_weighted", "fast_level"],
        "files": ["PassBySettings", "RenderedSounds", "render_files"],
        "wav": ["WavInfo", "read_wav", "wav_bytes", "write_wav", "ab_sequence"],
    },
)
