"""The Campbell diagram of a speed sweep: the excitation against speed and frequency, with the pitch orders.

Tread-pattern noise is read this way: a tonal component fixed to the tread (a
pitch harmonic) runs along a straight line through the origin, f = h·N·V/C
(h-th harmonic of N pitches on a circumference C), while a structural or
road-fixed resonance would stay at one frequency.
"""

from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError


@dataclass(frozen=True)
class Campbell:
    """A Campbell diagram's arrays.

    Attributes
    ----------
    axis : str
        The speed axis's name as swept (``operating.speed_kmh``).
    unit : str
        Its unit ("km/h", or "m/s").
    speed : numpy.ndarray
        Speeds [``unit``], ascending.
    frequency : numpy.ndarray
        Frequencies [Hz].
    level : numpy.ndarray
        (speed, frequency) level of the zone force, 20·log10(a/√2 / 1 N) [dB re 1 N]; NaN above a point's Nyquist.
    orders : dict
        Pitch harmonic h → its frequency at each speed [Hz].
    """

    axis: str
    unit: str
    speed: np.ndarray
    frequency: np.ndarray
    level: np.ndarray
    orders: dict


def speed_axis(dataset):
    """The name of a sweep dataset's speed axis (a coordinate whose ``path`` is ``operating.speed``), or None."""
    for name, coord in dataset.coords.items():
        if coord.attrs.get("path") == "operating.speed":
            return name
    return None


def campbell(dataset, zone="leading", harmonics=4):
    """The Campbell diagram of a speed sweep kept with its spectra (``run_sweep(..., spectra=True)``).

    Parameters
    ----------
    dataset : xarray.Dataset
        A sweep over ``operating.speed`` (any unit); other swept dimensions must be
        selected first (``dataset.sel({"road.seed": 1})``).
    zone : str
        The zone whose force is shown.
    harmonics : int
        Pitch harmonics whose order lines are given.

    Returns
    -------
    Campbell
    """
    name = speed_axis(dataset)
    if name is None:
        raise TreadexError("campbell: the sweep has no speed axis (sweep operating.speed_kmh)")
    if "amplitude" not in dataset:
        raise TreadexError("campbell: the sweep kept no spectra (run it with spectra)")
    if zone not in dataset["zone"].values:
        raise TreadexError(f"campbell: zone {zone!r} is not one of {', '.join(map(str, dataset['zone'].values))}")
    amplitude = dataset["amplitude"].sel(zone=zone)
    other = [d for d in amplitude.dims if d not in ("frequency", name, "point")]
    extra = [d for d in other if amplitude.sizes[d] > 1]
    if extra:
        raise TreadexError(f"campbell: select one value of {', '.join(extra)} first (the diagram has one speed axis)")
    amplitude = amplitude.squeeze(other, drop=True) if other else amplitude
    pitch = dataset["pitch_frequency"].squeeze([d for d in other if d in dataset["pitch_frequency"].dims], drop=True)
    speed = np.asarray(dataset[name].values, float)
    order = np.argsort(speed)
    values = np.asarray(amplitude.transpose(..., "frequency").values)[order]
    with np.errstate(divide="ignore", invalid="ignore"):
        level = 20 * np.log10(values / np.sqrt(2))
    level[~np.isfinite(level)] = np.nan
    fundamental = np.asarray(pitch.values, float)[order]
    orders = {h: h * fundamental for h in range(1, int(harmonics) + 1)}
    return Campbell(name, dataset[name].attrs.get("units", ""), speed[order],
                    np.asarray(dataset["frequency"].values), level, orders)
