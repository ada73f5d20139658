"""A design's belt fitted to measurements: the one path the command line, the app and scripts take."""

import math

from ...errors import TreadexError
from .fit import fit_belt


def design_belt(design, model=None):
    """The :class:`~core.response.belt.Belt` of ``design`` (its radius and width resolved on the tread band).

    ``model`` ("plate" or "ring") replaces the design's belt model.
    """
    from ...simulation import evaluate

    section = design.belt if model is None else design.replace({"belt.model": model}).belt
    if section.radius is not None and section.width is not None:
        return section.parameters(2 * math.pi * section.radius, section.width)
    pattern = evaluate(design, "tread").pattern
    return section.parameters(pattern.circumferential_length, pattern.width)


def fit_design(design, modes=None, mobility=None, lateral=0.0, model=None, free=None, fixed=None, belt_mass=None,
               mass_per_area=None, mobility_cutoff=None, progress=None):
    """Fit the belt of ``design`` to measured modes and/or a mobility (:func:`~.fit.fit_belt`).

    Parameters
    ----------
    design : core.design.Design
        Its belt is the start and gives the values held; its tread band the radius and width left ``None``.
    modes, mobility : ModalData, MobilityData, optional
        The measurements (:mod:`~core.response.calibration.data`).
    lateral : float
        The mobility's drive position from the centre line [m].
    model : str, optional
        "plate" or "ring" (default: the design's).
    free : sequence of str, optional
        The parameters to fit (default: :func:`~.fit.free_parameters`).
    fixed : dict, optional
        Parameters held at these values (SI).
    belt_mass : float, optional
        The belt's mass [kg]: holds m'' = mass / (2πR·b).
    mass_per_area : float, optional
        Holds m'' at this value [kg/m²].
    mobility_cutoff : float, optional
        As in :func:`~.fit.fit_belt` [Hz].
    progress : callable, optional
        As in :func:`~.fit.fit_belt`: ``progress(fraction, message)``.

    Returns
    -------
    BeltFit
        ``fit.apply(design)`` is the design with the fitted belt.
    """
    belt = design_belt(design, model)
    fixed = dict(fixed or {})
    if belt_mass is not None and mass_per_area is not None:
        raise TreadexError("belt fit: give the belt's mass or its mass per area, not both")
    if belt_mass is not None:
        if not (math.isfinite(belt_mass) and belt_mass > 0):
            raise TreadexError(f"--belt-mass-kg: must be > 0, got {belt_mass!r}")
        mass_per_area = belt_mass / (belt.circumference * belt.width)
    if mass_per_area is not None:
        if not (math.isfinite(mass_per_area) and mass_per_area > 0):
            raise TreadexError(f"--mass-per-area-kg-m2: must be > 0, got {mass_per_area!r}")
        if "mass_per_area" in fixed:
            raise TreadexError("belt fit: the mass is given twice (a mass option and --fix mass_per_area)")
        fixed["mass_per_area"] = mass_per_area
    return fit_belt(belt, modes=modes, mobility=mobility, lateral=lateral, free=free, fixed=fixed,
                    mobility_cutoff=mobility_cutoff, progress=progress)
