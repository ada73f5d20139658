"""A/B comparison of two designs: both spectra, the change per 1/3-octave band and in each metric.

Both designs go through :func:`core.simulation.simulate` and :func:`~core.sweep.metrics.point_metrics`
as a sweep's points do, so a comparison shows the numbers a sweep, the CLI and the
app show for the same designs.
"""


import numpy as np
import xarray as xr

from ..design import Design
from ..errors import TreadexError
from ..simulation import simulate
from .metrics import SCALARS, band_centres, checked_metrics, frequency_axis, point_metrics

#: Names of the two designs along the ``design`` dimension.
LABELS = ("A", "B")


def compare(design_a, design_b, zone="leading", metrics=None):
    """Two designs side by side: their figures along a ``design`` dimension, and B − A.

    Parameters
    ----------
    design_a, design_b : Design
        The baseline (A) and the candidate (B).
    zone : str
        Zone of the scalar metrics (default the leading edge).
    metrics : sequence of str, optional
        Scalar metrics (default :data:`~core.sweep.metrics.DEFAULT_METRICS`, all but the equilibrium check).

    Returns
    -------
    xarray.Dataset
        ``design`` ("A", "B") × the scalar metrics; ``band_level`` (design, zone,
        band) [dB re 1 N]; ``amplitude`` (design, zone, frequency) [N] on a common
        axis whose step is the finer of the two runs' line spacings (two runs of
        the same kinematics keep every line as it is); ``band_difference``
        (zone, band) = B − A [dB]; and ``<metric>_change`` = B − A for each
        metric. Zones that only one design has are NaN for the other. The
        attributes hold both designs' JSON and keys.

    Examples
    --------
    >>> a = Design().replace({"road.kind": "smooth", "tread.element_size": 2e-3})
    >>> ds = compare(a, a.replace("operating.load", 5000.0), metrics=["p_avg_range"])
    >>> ds.design.values.tolist(), bool(ds.p_avg_range_change > 0)
    (['A', 'B'], True)
    """
    for label, design in zip(LABELS, (design_a, design_b)):
        if not isinstance(design, Design):
            raise TreadexError(f"compare: design {label} must be a Design, got {type(design).__name__}")
    metrics = checked_metrics(metrics)
    simulations = [simulate(d, warn=False) for d in (design_a, design_b)]  # their notes hold the warnings
    upper = max(d.analysis.top_frequency for d in (design_a, design_b))
    step = min(s.kinematics.frequency_resolution for s in simulations)
    step = min(step, upper / 2)
    centres, frequencies = band_centres(upper), frequency_axis(upper, step)
    points = [point_metrics(s, metrics, zone, centres, frequencies) for s in simulations]
    zones = list(dict.fromkeys(z for p in points for z in p["zones"]))
    bands = np.full((2, len(zones), centres.size), np.nan)
    spectra = np.full((2, len(zones), frequencies.size), np.nan)
    for i, point in enumerate(points):
        rows = [zones.index(z) for z in point["zones"]]
        bands[i, rows], spectra[i, rows] = point["bands"], point["spectra"]
    data = {}
    for name in metrics:
        unit, description = SCALARS[name]
        values = np.array([p["scalars"][name] for p in points])
        data[name] = ("design", values, {"units": unit, "description": f"{zone} zone: {description}"})
        change_unit = "dB" if unit.startswith("dB") else unit
        data[f"{name}_change"] = ((), values[1] - values[0], {"units": change_unit, "description": f"B − A of {name}"})
    data["band_level"] = (("design", "zone", "band"), bands,
                          {"units": "dB re 1 N", "description": "1/3-octave level of the zone force"})
    data["band_difference"] = (("zone", "band"), bands[1] - bands[0],
                               {"units": "dB", "description": "B − A of the 1/3-octave level"})
    data["amplitude"] = (("design", "zone", "frequency"), spectra,
                         {"units": "N", "description": "amplitude spectrum of the zone force (Hann), peak-held"})
    data["notes"] = ("design", np.array(["\n".join(s.notes) for s in simulations], dtype=str),
                     {"units": "1", "description": "each run's warnings"})
    coords = {"design": ("design", np.array(LABELS)),
              "zone": ("zone", np.array(zones, dtype=str)),
              "band": ("band", centres, {"units": "Hz", "description": "1/3-octave nominal centre (IEC 61260-1)"}),
              "frequency": ("frequency", frequencies, {"units": "Hz", "description": "common frequency axis"})}
    attrs = {"format": "treadex-comparison", "zone": zone,
             "design_a": design_a.to_json(indent=None), "design_b": design_b.to_json(indent=None),
             "design_a_key": design_a.key, "design_b_key": design_b.key}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def changed_fields(design_a, design_b):
    """``[(path, value in A, value in B)]`` of the design fields that differ (SI JSON values; files by name)."""
    from .._settings import encode
    from ..design import design_fields

    out = []
    for a, b in zip(design_fields(design_a), design_fields(design_b)):
        x, y = encode(a.value, False), encode(b.value, False)
        if x != y:
            out.append((a.path, _plain(x), _plain(y)))
    return out


def _plain(value):
    return value["filename"] if isinstance(value, dict) and "filename" in value else value
