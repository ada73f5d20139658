"""A sweep's results as one labelled xarray Dataset, and its NetCDF/Zarr files.

Dimensions: the axes (or ``point`` for a zipped sweep), ``zone``, ``band`` (1/3-octave
centres [Hz]) and ``frequency`` [Hz]. Variables: the scalar metrics of
:data:`core.sweep.metrics.SCALARS`, ``band_level`` (axes, zone, band), optionally
``amplitude`` (axes, zone, frequency), and ``status`` ("ok", or why the point
failed, or "not run") with ``notes`` (the point's warnings). Every variable has
``units`` and ``description`` attributes; the dataset's attributes hold the base
design's project JSON (``base_design``, files embedded) and its key.

A file is written whole to a temporary name and then renamed, so a sweep stopped
at any moment leaves the previous complete file (what ``--resume`` reads).
"""

import json
import os
import shutil
from pathlib import Path

import numpy as np
import xarray as xr

from .. import __version__
from ..design import Design
from ..errors import TreadexError
from .metrics import SCALARS

FORMAT = "treadex-sweep"
VERSION = 1
OK, NOT_RUN = "ok", "not run"
SUFFIXES = (".nc", ".zarr")


def build_dataset(plan, results, options):
    """The Dataset of a plan's ``results`` (flat index → point figures with ``status``).

    ``options`` holds ``metrics``, ``zone``, ``centres`` and ``frequencies`` (None when
    not kept), as :func:`core.sweep.run.run_sweep` computed the points with them.
    """
    shape, dims = plan.shape, plan.dims
    zones = []
    for flat in sorted(results):
        for zone in results[flat].get("zones") or ():
            if zone not in zones:
                zones.append(zone)
    status = np.full(plan.size, NOT_RUN, dtype=object)
    notes = np.full(plan.size, "", dtype=object)
    scalars = {name: np.full(plan.size, np.nan) for name in options["metrics"]}
    centres, frequencies = options["centres"], options["frequencies"]
    bands = None if centres is None else np.full((plan.size, len(zones), centres.size), np.nan)
    spectra = None if frequencies is None else np.full((plan.size, len(zones), frequencies.size), np.nan)
    for flat, point in results.items():
        status[flat] = point["status"]
        notes[flat] = point.get("notes", "")
        if point["status"] != OK:
            continue
        for name in scalars:
            scalars[name][flat] = point["scalars"][name]
        rows = [zones.index(z) for z in point["zones"]]
        if bands is not None:
            bands[flat, rows] = point["bands"]
        if spectra is not None:
            spectra[flat, rows] = point["spectra"]

    coords = {}
    if plan.zipped:
        coords["point"] = ("point", np.arange(plan.size), {"description": "point of the zipped sweep"})
        for axis in plan.axes:
            coords[axis.name] = ("point", np.asarray(axis.values), _axis_attrs(axis))
    else:
        for axis in plan.axes:
            coords[axis.name] = (axis.name, np.asarray(axis.values), _axis_attrs(axis))
    data = {}
    for name, values in scalars.items():
        unit, description = SCALARS[name]
        data[name] = (dims, values.reshape(shape),
                      {"units": unit, "description": f"{options['zone']} zone: {description}"})
    data["status"] = (dims, status.astype(str).reshape(shape),
                      {"units": "1", "description": "'ok', why the point failed, or 'not run'"})
    data["notes"] = (dims, notes.astype(str).reshape(shape),
                     {"units": "1", "description": "the point's warnings (Nyquist, quasi-static limit), one per line"})
    if zones:
        coords["zone"] = ("zone", np.array(zones, dtype=str), {"description": "zone of the contact patch"})
    if bands is not None and zones:
        coords["band"] = ("band", centres, {"units": "Hz", "description": "1/3-octave nominal centre (IEC 61260-1)"})
        data["band_level"] = ((*dims, "zone", "band"), bands.reshape(*shape, len(zones), centres.size),
                              {"units": "dB re 1 N", "description": "1/3-octave level of the zone force "
                               "(NaN: no spectral line in the band, or above Nyquist)"})
    if spectra is not None and zones:
        coords["frequency"] = ("frequency", frequencies, {"units": "Hz", "description": "common frequency axis"})
        data["amplitude"] = ((*dims, "zone", "frequency"), spectra.reshape(*shape, len(zones), frequencies.size),
                             {"units": "N", "description": "amplitude spectrum of the zone force (Hann), peak-held "
                              "on the common frequency axis (NaN above the point's Nyquist)"})
    attrs = {
        "format": FORMAT,
        "version": VERSION,
        "created_by": f"treadex {__version__}",
        "base_design": plan.base.to_json(indent=None),
        "base_design_key": plan.base.key,
        "zipped": int(plan.zipped),
        "axes": json.dumps([{"name": a.name, "path": a.path, "unit": a.unit, "scale": a.scale} for a in plan.axes]),
        "zone": options["zone"],
        "metrics": ",".join(options["metrics"]),
        "points": plan.size,
        "failed": len(failures(status)),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def failures(status):
    """The messages of the failed points among ``status`` values (neither "ok" nor "not run"), in point order."""
    return [str(s) for s in np.asarray(status).reshape(-1) if s not in (OK, NOT_RUN)]


def _axis_attrs(axis):
    return {"units": axis.unit or "1", "path": axis.path, "si_scale": axis.scale,
            "description": f"swept design field {axis.path}" + (f" in {axis.unit}" if axis.scale != 1.0 else "")}


def check_out_path(path):
    """The output path, checked for a known format: TreadexError naming it otherwise."""
    path = Path(path)
    if path.suffix.lower() not in SUFFIXES:
        raise TreadexError(f"out: unknown format of {str(path)!r} (use .nc for NetCDF or .zarr for Zarr)")
    return path


def write_dataset(dataset, path):
    """Write a sweep dataset as NetCDF (``.nc``) or Zarr (``.zarr``), replacing the file whole."""
    path = check_out_path(path)
    temporary = path.with_name(f".{path.name}.partial")
    _remove(temporary)
    if path.suffix.lower() == ".nc":
        dataset.to_netcdf(temporary, engine="h5netcdf")
        os.replace(temporary, path)
    else:  # text as variable-length strings: Zarr v3 specifies those, not fixed-width unicode
        text = {name: dataset[name].astype(object) for name in dataset.variables if dataset[name].dtype.kind == "U"}
        dataset.assign(text).to_zarr(temporary, mode="w", consolidated=False)
        old = path.with_name(f".{path.name}.old")
        _remove(old)
        if path.exists():
            path.rename(old)
        temporary.rename(path)
        _remove(old)
    return path


def _remove(path):
    if path.is_dir():
        shutil.rmtree(path)
    elif path.exists():
        path.unlink()


def read_dataset(path):
    """Read a sweep file written by :func:`write_dataset` (into memory; the file is closed)."""
    path = check_out_path(path)
    if not path.exists():
        raise TreadexError(f"sweep file not found: {path}")
    try:
        if path.suffix.lower() == ".nc":
            with xr.open_dataset(path, engine="h5netcdf") as opened:
                dataset = opened.load()
        else:
            with xr.open_zarr(path, consolidated=False) as opened:
                dataset = opened.load()
    except (OSError, ValueError, KeyError) as exc:
        raise TreadexError(f"{path}: not a readable sweep file ({str(exc).splitlines()[0]})") from None
    if dataset.attrs.get("format") != FORMAT:
        raise TreadexError(f"{path}: not a treadex sweep (format {dataset.attrs.get('format')!r})")
    for name in list(dataset.variables):  # Zarr gives text as numpy StringDType or objects: plain str, as written
        variable = dataset[name]
        if variable.dtype.kind in "OT":
            dataset[name] = (variable.dims, np.array(variable.values.tolist(), dtype=str), variable.attrs)
    return dataset


def base_design(dataset):
    """The base design a sweep dataset was made from."""
    return Design.from_json(dataset.attrs["base_design"], source="sweep base_design")


def finished_points(dataset, plan, options, path="out"):
    """The points of an earlier run of the same sweep that finished ("ok"), as point figures (for ``--resume``).

    Raises
    ------
    TreadexError
        When the file is of another sweep: another base design, other axes or
        values, or other figures kept.
    """
    def refuse(what):
        raise TreadexError(f"resume: {path} holds a sweep with {what}; start it again without --resume, "
                           f"or write to another file")

    if dataset.attrs.get("base_design_key") != plan.base.key:
        refuse("another base design")
    if tuple(dataset["status"].dims) != plan.dims or dataset["status"].shape != plan.shape:
        refuse(f"other axes ({', '.join(dataset['status'].dims)})")
    for axis in plan.axes:
        if axis.name not in dataset.coords or not np.array_equal(dataset[axis.name].values, np.asarray(axis.values)):
            refuse(f"other values of {axis.name}")
    if dataset.attrs.get("metrics") != ",".join(options["metrics"]) or dataset.attrs.get("zone") != options["zone"]:
        refuse("other metrics")
    for name, coord in (("band_level", "band"), ("amplitude", "frequency")):
        kept = options["centres" if coord == "band" else "frequencies"]
        if ((name in dataset) != (kept is not None)
                or (kept is not None and not np.allclose(dataset[coord].values, kept))):
            refuse(f"another choice of {name}")
    status = dataset["status"].values.reshape(-1)
    notes = dataset["notes"].values.reshape(-1)
    zones = [str(z) for z in dataset["zone"].values] if "zone" in dataset.coords else []
    flat_of = {name: dataset[name].values.reshape(plan.size) for name in options["metrics"]}
    bands = dataset["band_level"].values.reshape(plan.size, len(zones), -1) if "band_level" in dataset else None
    spectra = dataset["amplitude"].values.reshape(plan.size, len(zones), -1) if "amplitude" in dataset else None
    points = {}
    for flat in np.flatnonzero(status == OK):
        flat = int(flat)
        present = [i for i in range(len(zones))
                   if bands is None or not np.all(np.isnan(bands[flat, i]))] if zones else []
        points[flat] = {
            "status": OK, "notes": str(notes[flat]),
            "scalars": {name: float(values[flat]) for name, values in flat_of.items()},
            "zones": [zones[i] for i in present],
            "bands": None if bands is None else bands[flat, present],
            "spectra": None if spectra is None else spectra[flat, present],
        }
    return points
