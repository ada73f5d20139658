"""A belt response as plain values: the one summary of the command line, the app and the report."""

from .modes import belt_modes


def response_summary(simulation, response):
    """A design's belt response as plain values (SI): what ``treadex response --json`` prints, the app shows
    and the report lists.

    Parameters
    ----------
    simulation : core.simulation.Simulation
        The design's simulation.
    response : core.response.response.BeltResponse
        Its belt response (:func:`core.simulation.respond`).

    Returns
    -------
    dict
        ``model``, ``rotation``, ``design_key``, ``pattern``, ``parameters`` (the belt's, SI), ``calibration``
        (what the belt was fitted to, None when its parameters are chosen),
        ``modes_used``, ``mode_cutoff_hz``, ``natural_frequencies_hz`` (``{n, m, f}`` below
        2 kHz), ``velocity_levels_db`` (bands and each output point's levels, dB re 1e-9 m/s),
        ``overall_velocity_level_db``, ``spindle_force_peak_hz``, ``radiated_power_proxy_db``
        (dB re 1 pW) and ``warnings``.
    """
    belt = response.belt
    levels = {name: response.velocity_levels(name) for name in response.points}
    bands = next(iter(levels.values())).centre
    return {
        "model": belt.model,
        "rotation": response.rotation_speed > 0,
        "design_key": simulation.design.key,
        "pattern": simulation.run.tread.name,
        "parameters": belt.as_dict(),
        "calibration": simulation.design.belt.calibration,
        "modes_used": response.modes.count,
        "mode_cutoff_hz": response.modes.cutoff,
        "natural_frequencies_hz": belt_modes(belt, 2000.0).natural_frequencies(2000.0),
        "velocity_levels_db": {
            "reference_m_s": 1e-9,
            "bands_hz": bands.tolist(),
            "points": {name: {"x_m": response.points[name][0], "y_m": response.points[name][1],
                              "levels": band.level_db.tolist()} for name, band in levels.items()},
        },
        "overall_velocity_level_db": response.overall_velocity_level,
        "spindle_force_peak_hz": response.spindle_force_peak,
        "radiated_power_proxy_db": response.radiated_power_level,
        "warnings": list(simulation.notes),
    }
