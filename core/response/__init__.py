"""The treadless tire's response: Kropp's tensioned orthotropic plate on an elastic foundation (or the ring).

:mod:`~core.response.belt` holds the belt's parameters and its natural-frequency
equation, :mod:`~core.response.modes` the mode shapes and modal masses,
:mod:`~core.response.forcing` the projection of the rolled patch forces on the modes,
:mod:`~core.response.rotation` the Doppler shift of the rotating belt's waves,
:mod:`~core.response.receptance` the modal receptances, :mod:`~core.response.spindle`
the spindle force, :mod:`~core.response.radiation` the radiated-power proxy and the coincidence frequency,
:mod:`~core.response.cavity` the air cavity's first mode, and
:mod:`~core.response.response` the forced response that composes them, and
:mod:`~core.response.summary` its plain values;
:mod:`~core.response.calibration` fits the belt to a measured tire.
:func:`core.simulation.respond` is the one path from a design to its response.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["belt", "calibration", "cavity", "forcing", "modes", "radiation", "receptance", "response",
                "rotation", "spindle",
                "summary"],
    submod_attrs={
        "belt": ["Belt", "MODELS", "natural_frequency", "plate_stiffness"],
        "cavity": ["cavity_frequency"],
        "radiation": ["coincidence_frequency"],
        "modes": ["BeltModes", "belt_modes"],
        "forcing": ["field_modal_forces", "rolled_modal_forces"],
        "receptance": ["modal_receptance", "point_receptance"],
        "response": ["BeltResponse", "Radiation", "belt_response", "field_response", "modal_response",
                     "patch_points"],
        "summary": ["response_summary"],
    },
)
