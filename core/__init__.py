"""treadex core: the paper's tread-excitation method on plain numpy arrays, in SI.

The public API is importable from here (``from core import solve_excitation``);
each stage lives in a module named for its physics. Data flows one way:
tread → footprint and road → equilibrium → rolling → spectra.

Names load lazily (PEP 562), so the command line starts without importing
scipy.signal, scikit-image or scikit-fem until a command needs them.
"""

import importlib

from . import units
from .errors import TreadexError, TreadexWarning

#: Public name → module that defines it.
_EXPORTS = {
    "TreadDiscretisation": "tread_dynamics",
    "discretise": "tread_dynamics",
    "element_size": "tread_dynamics",
    "frequency_resolution": "tread_dynamics",
    "nyquist_frequency": "tread_dynamics",
    "rod_natural_frequencies": "tread_dynamics",
    "spectral_lines": "tread_dynamics",
    "time_increment": "tread_dynamics",
    "wave_speed": "tread_dynamics",
    "wave_speed_from_density": "tread_dynamics",
    "wavelength": "tread_dynamics",
    "Excitation": "excitation",
    "average_pressure": "excitation",
    "element_pressure": "excitation",
    "solve_excitation": "excitation",
    "total_force": "excitation",
    "TreadPattern": "tread_pattern",
    "TreadImageResult": "tread_pipeline",
    "analyse_tread_file": "tread_pipeline",
    "analyse_tread_image": "tread_pipeline",
    "tread_pattern_from_image": "tread_pipeline",
    "load_annotations": "tread_regions",
    "save_annotations": "tread_regions",
    "RibFactorLaw": "rib_factor",
    "TableRibFactorLaw": "rib_factor",
    "rib_factor_law": "rib_factor",
    "parse_pitch_sequence": "pitch",
    "pitch_lengths": "pitch",
    "tire_circumference": "pitch",
    "tire_outer_diameter": "pitch",
    "analyse_pattern": "library",
    "list_patterns": "library",
    "load_pattern": "library",
    "Footprint": "footprint",
    "parametric_footprint": "footprint",
    "footprint_from_map": "measured_footprint",
    "load_measured_footprint": "measured_footprint",
    "RoadSurface": "road",
    "aggregate_road": "road",
    "load_road": "road",
    "random_road": "road",
    "sinusoidal_road": "road",
    "smooth_road": "road",
    "texture_spectrum": "texture",
    "texture_statistics": "texture",
    "RoadPressure": "road_pressure",
    "bedding_stiffness": "road_pressure",
    "road_pressure": "road_pressure",
    "texture_excitation": "road_pressure",
    "RollingKinematics": "kinematics",
    "rolling_kinematics": "kinematics",
    "RollingInput": "rolling",
    "roll": "rolling",
    "RollingResult": "rolling_result",
    "RollingOptions": "rolling_setup",
    "RollingRun": "rolling_setup",
    "TreadCompound": "rolling_setup",
    "simulate_rolling": "rolling_setup",
    "a_weighting": "spectra",
    "amplitude_spectrum": "spectra",
    "frequency_to_order": "spectra",
    "harmonic_markers": "spectra",
    "pitch_frequency": "spectra",
    "power_spectral_density": "spectra",
    "third_octave_levels": "spectra",
    "TreadSection": "tread_section",
    "rib_analysis": "tread_fe_static",
    "single_block": "tread_fe_static",
    "tread_frf": "tread_fe_dynamic",
    "Project": "project",
    "ProjectFile": "project",
    "load_project": "project",
    "save_project": "project",
}

__all__ = ["units", "TreadexError", "TreadexWarning", *_EXPORTS]
__version__ = "0.1.0"


def __getattr__(name):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'core' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
