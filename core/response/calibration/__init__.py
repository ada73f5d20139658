"""Calibrating the belt to a measured tire: Kropp's plate (or the ring) fitted to modal frequencies and mobilities.

:mod:`~core.response.calibration.data` reads the measured CSV files,
:mod:`~core.response.calibration.model` holds what the fit varies,
:mod:`~core.response.calibration.fit` fits (:func:`fit_belt`, a :class:`BeltFit`),
:mod:`~core.response.calibration.design` fits a design's belt (:func:`fit_design`, the one path of every face), and
:mod:`~core.response.calibration.synthetic` generates data of known truth (never "measured").
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["data", "design", "fit", "model", "synthetic"],
    submod_attrs={
        "data": ["ModalData", "MobilityData", "read_mobility", "read_modes"],
        "design": ["design_belt", "fit_design"],
        "fit": ["BeltFit", "check_identifiable", "fit_belt", "free_parameters"],
        "model": ["FITTABLE", "STIFFNESSES", "drive_point_mobility", "stiffness_basis"],
        "synthetic": ["mobility_csv", "modes_csv", "synthetic_mobility", "synthetic_modes"],
    },
)
