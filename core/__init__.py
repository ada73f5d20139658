"""treadex core: the paper's tread-excitation method on plain numpy arrays, in SI.

The pipeline runs one way, a subpackage per stage::

    tread (image → T, IT) ─┐
    contact (G, Eq. 4-8) ──┼─► rolling (Eq. 7-8 at every step) ─► spectra ─► response (the belt)
    road (h → R) ──────────┘
    mechanics (Eq. 1-3, FE of the tread section: where the method holds)
    pitch (the pitch sequence's design), sweep (many designs, one dataset)

A :class:`~core.design.Design` describes everything that determines a result, and
:func:`~core.simulation.simulate` is the one path from a design to it. The names below
are the workflow; everything else is in the subpackages (``core.tread``,
``core.contact``, ``core.road``, ``core.rolling``, ``core.mechanics``,
``core.response``, ``core.sweep``, ``core.cli``) and the small shared modules
(``units``, ``errors``, ``grid``, ``spectra``, ``paper``, ``design``, ``simulation``,
``pitch``, ``cache``, ``budget``, …).

Names load lazily, so the command line starts without importing scipy.signal,
scikit-image or scikit-fem until a command needs them.
"""

import lazy_loader as _lazy

from .errors import TreadexError as TreadexError
from .errors import TreadexWarning as TreadexWarning

__version__ = "0.1.0"

_getattr, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["budget", "cache", "cli", "cluster", "contact", "design", "embedded", "errors", "grid", "jobs",
                "jsonfile", "mechanics", "paper", "pitch", "plotting", "response", "rich", "road", "rolling",
                "roundoff", "simulation", "sound", "spectra", "stages", "sweep", "tread", "units"],
    submod_attrs={
        "design": ["Design", "EmbeddedFile"],
        "simulation": ["Simulation", "simulate"],
        "tread": ["TreadPattern", "analyse_tread_file", "list_patterns", "load_pattern"],
        "contact": ["parametric_footprint", "solve_excitation"],
        "road": ["load_road", "random_road"],
        "rolling": ["RollingOptions", "simulate_rolling"],
        "mechanics": ["TreadSection", "discretise", "wave_speed"],
        "spectra": ["amplitude_spectrum", "third_octave_levels"],
        "sweep": ["run_sweep", "compare"],
    },
)
__all__ = sorted([*__all__, "TreadexError", "TreadexWarning"])


def __getattr__(name):
    try:
        return _getattr(name)
    except AttributeError:
        raise AttributeError(f"module 'core' has no attribute {name!r}") from None
