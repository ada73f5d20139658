"""treadex core: the paper's tread-excitation method on plain numpy arrays, in SI.

The public API is re-exported here, so ``from core import solve_excitation``
works; each stage lives in a module named for its physics.
"""

from . import units
from .errors import TreadexError
from .excitation import (
    Excitation,
    average_pressure,
    element_pressure,
    solve_excitation,
    total_force,
)
from .tread_dynamics import (
    TreadDiscretisation,
    discretise,
    element_size,
    frequency_resolution,
    nyquist_frequency,
    rod_natural_frequencies,
    spectral_lines,
    time_increment,
    wave_speed,
    wave_speed_from_density,
    wavelength,
)

__version__ = "0.1.0"
