"""What a sweep keeps of each point's simulation: scalar metrics, 1/3-octave levels and spectra.

Every figure comes from the point's :class:`~core.simulation.Simulation`, as the
``roll`` command and the app read it. The scalar metrics are those of one zone
(the leading edge by default); the band levels and the spectra are of every zone.

Levels are of the zone force, in dB re 1 N rms: a line of amplitude ``a`` has the
level ``20·log10(a / √2)``. The overall level is the energy sum of the 1/3-octave
bands whose centre lies at or below the design's upper frequency of interest
(``analysis.upper_frequency``, the paper's 2.5 kHz), Z- or A-weighted (IEC 61672-1).

Spectra are kept on a frequency axis common to every point (the points of a speed
sweep have different lines): each bin holds the largest line of the point's
amplitude spectrum that falls in it (a peak-hold, so a tone keeps its amplitude
wherever it falls), and a bin narrower than the line spacing, with no line in it,
the spectrum interpolated at its centre.
"""

import math

import numpy as np

from ..errors import TreadexError
from ..spectra import NOMINAL_THIRD_OCTAVE_CENTRES, third_octave_levels

#: Scalar metrics: name → (unit, description). Names are the dataset's variables.
SCALARS = {
    "dominant_frequency": ("Hz", "frequency of the largest non-DC line of the zone's amplitude spectrum "
                                 "(NaN when the force is constant)"),
    "dominant_amplitude": ("N", "amplitude of that line"),
    "tonal_peak_level": ("dB re 1 N", "level of that line, 20·log10(a/√2 / 1 N)"),
    "pitch_tone_frequency": ("Hz", "the spectral line at the pitch-passing frequency (NaN outside the run's band)"),
    "pitch_tone_level": ("dB re 1 N", "level of the pitch-passing line, 20·log10(a/√2 / 1 N)"),
    "overall_level": ("dB re 1 N", "energy sum of the zone force's 1/3-octave bands up to the upper frequency"),
    "overall_level_a": ("dB(A) re 1 N", "the same, A-weighted (IEC 61672-1)"),
    "p_avg_range": ("Pa", "max − min of P_avg over the run (Eq. 8)"),
    "cop_x_range": ("m", "max − min of the centre of pressure along the rolling direction"),
    "cop_y_range": ("m", "max − min of the lateral centre of pressure"),
    "equilibrium_error": ("1", "max |ΣP·A − F_t| / F_t over 65 frames (Eq. 5)"),
    "pitch_frequency": ("Hz", "pitch-passing frequency of the mean pitch, pitch count × rotation frequency"),
    "rotation_frequency": ("Hz", "wheel rotation frequency V / C"),
    "frequency_resolution": ("Hz", "line spacing of the run's spectra, 1 / duration"),
    "overall_velocity_level": ("dB re 1e-9 m/s", "belt response (core.simulation.respond): energy sum of the radial "
                                                 "velocity's 1/3-octave bands, averaged over the patch points"),
    "radiated_power_proxy": ("dB re 1 pW", "belt response: ρ0·c0·σ·∫⟨v²⟩dA near the patch, summed over the lines"),
    "spindle_force_peak_frequency": ("Hz", "belt response: the largest line of the vertical spindle force"),
}
#: Metrics of the belt's response: computed only when asked for (each point then drives the belt too).
RESPONSE_METRICS = ("overall_velocity_level", "radiated_power_proxy", "spindle_force_peak_frequency")
#: Metrics computed when none are asked for: all but the equilibrium check, which rebuilds 65 frames
#: (two thirds of the metrics' time; the rolling engine's tests hold Eq. 5 already), and the belt's response.
DEFAULT_METRICS = tuple(name for name in SCALARS if name != "equilibrium_error" and name not in RESPONSE_METRICS)


def checked_metrics(metrics):
    """The metric names asked for (default :data:`DEFAULT_METRICS`), as a tuple; TreadexError for an unknown one."""
    metrics = DEFAULT_METRICS if metrics is None else tuple(metrics)
    unknown = [m for m in metrics if m not in SCALARS]
    if unknown:
        raise TreadexError(f"metrics: unknown metric {unknown[0]!r}; valid: {', '.join(SCALARS)}")
    return metrics


def level_db(amplitude):
    """Level of a line of amplitude ``a`` [N]: 20·log10(a/√2 / 1 N) [dB re 1 N]; NaN for no line."""
    if amplitude is None or not amplitude > 0:
        return math.nan
    return 20 * math.log10(amplitude / math.sqrt(2))


def band_centres(upper_frequency):
    """The IEC 61260-1 nominal 1/3-octave centres up to ``upper_frequency`` [Hz]."""
    return np.array([c for c in NOMINAL_THIRD_OCTAVE_CENTRES if c <= upper_frequency * (1 + 1e-9)], float)


def frequency_axis(upper_frequency, step):
    """The common frequency axis 0, step, … up to ``upper_frequency`` [Hz]."""
    return np.arange(int(math.floor(upper_frequency / step + 1e-9)) + 1) * step


def peak_hold(frequency, values, axis):
    """A spectrum's ``values`` at ``frequency`` [Hz] on the bins centred on ``axis`` (module docstring)."""
    step = axis[1] - axis[0] if axis.size > 1 else np.inf
    out = np.full(axis.size, -np.inf)
    index = np.floor((frequency - axis[0]) / step + 0.5).astype(int)
    inside = (index >= 0) & (index < axis.size)
    np.maximum.at(out, index[inside], values[inside])
    empty = ~np.isfinite(out)
    out[empty] = np.interp(axis[empty], frequency, values, right=np.nan)
    return out


def point_metrics(simulation, metrics=DEFAULT_METRICS, zone="leading", centres=None, frequencies=None):
    """The figures of one simulated point: ``{"scalars", "zones", "bands", "spectra"}``.

    Parameters
    ----------
    simulation : core.simulation.Simulation
        The point's result.
    metrics : sequence of str
        Names of :data:`SCALARS` to compute.
    zone : str
        Zone of the scalar metrics.
    centres : numpy.ndarray, optional
        1/3-octave centres [Hz] of the band levels (None: no band levels).
    frequencies : numpy.ndarray, optional
        Common frequency axis [Hz] of the spectra (None: no spectra).

    Returns
    -------
    dict
        ``scalars``: name → float; ``zones``: zone names; ``bands``: (zones, centres)
        levels [dB re 1 N], NaN where a band is empty or above Nyquist; ``spectra``:
        (zones, frequencies) amplitudes [N], or None.
    """
    run, result = simulation.run, simulation.result
    kinematics = run.kinematics
    scalars = {}
    wanted = set(metrics)
    if wanted & {"dominant_frequency", "dominant_amplitude", "tonal_peak_level"}:
        peak = run.dominant_peak(zone)
        scalars["dominant_frequency"] = math.nan if peak.frequency is None else peak.frequency
        scalars["dominant_amplitude"] = peak.amplitude
        scalars["tonal_peak_level"] = level_db(peak.amplitude if peak.frequency is not None else None)
    if wanted & {"pitch_tone_frequency", "pitch_tone_level"}:
        tone = run.pitch_tone(zone)
        scalars["pitch_tone_frequency"] = math.nan if tone.frequency is None else tone.frequency
        scalars["pitch_tone_level"] = level_db(tone.amplitude if tone.frequency is not None else None)
    if wanted & {"overall_level", "overall_level_a"}:
        force = result.zone_force[zone]
        top = run.upper_frequency
        for name, weighted in (("overall_level", False), ("overall_level_a", True)):
            bands = third_octave_levels(force, kinematics.time_step, a_weighted=weighted)
            total = float(bands.mean_square[bands.centre <= top * (1 + 1e-9)].sum())
            scalars[name] = 10 * math.log10(total) if total > 0 else math.nan
    ranges = {"p_avg_range": result.p_avg, "cop_x_range": result.cop_x, "cop_y_range": result.cop_y}
    for name, history in ranges.items():
        if name in wanted:
            scalars[name] = float(np.ptp(history))
    if "equilibrium_error" in wanted:
        scalars["equilibrium_error"] = result.equilibrium_error
    plain = {"pitch_frequency": run.pitch_frequency, "rotation_frequency": kinematics.rotation_frequency,
             "frequency_resolution": kinematics.frequency_resolution}
    scalars.update({name: float(value) for name, value in plain.items() if name in wanted})
    if wanted & set(RESPONSE_METRICS):
        from ..simulation import respond

        _, response = respond(simulation.design, warn=False)
        peak = response.spindle_force_peak
        scalars.update({"overall_velocity_level": response.overall_velocity_level,
                        "radiated_power_proxy": response.radiated_power_level,
                        "spindle_force_peak_frequency": math.nan if peak is None else peak})
    scalars = {name: scalars[name] for name in metrics}

    zones = list(result.zone_force)
    bands = spectra = None
    if centres is not None:
        bands = np.full((len(zones), centres.size), np.nan)
        for i, name in enumerate(zones):
            levels = third_octave_levels(result.zone_force[name], kinematics.time_step)
            where = np.searchsorted(centres, levels.centre)
            keep = (where < centres.size) & np.isin(levels.centre, centres)
            level = np.where(np.isfinite(levels.level_db), levels.level_db, np.nan)
            bands[i, where[keep]] = level[keep]
    if frequencies is not None:
        spectra = np.empty((len(zones), frequencies.size))
        for i, name in enumerate(zones):
            s = run.spectrum(name)
            spectra[i] = peak_hold(s.frequency, s.values, frequencies)
    return {"scalars": scalars, "zones": zones, "bands": bands, "spectra": spectra}
