"""``treadex sweep``: one design at many points (speeds, loads, roads, …), one labelled dataset, on Dask."""

import sys
import time

from ..errors import TreadexError
from ._common import DesignHelpFormatter, add_json_option, bounded_float, bounded_int, emit_json
from ._design_args import add_design_options, design_from_args

EPILOG = """examples:
  treadex sweep summer-4rib --load-n 4000 --vary operating.speed_kmh=40:120:9 --spectra --out speed.nc
  treadex sweep --project design.treadex.json --vary road.seed=1:16:16 --workers 2 --json
  treadex sweep --project design.treadex.json --vary operating.load_n=3000,4000,5000 --vary road.seed=1,2,3
  treadex sweep --project P.treadex.json --vary road.seed=1,2 --vary operating.speed_kmh=60,100 --zip
  treadex sweep --project P.treadex.json --vary road.seed=1:64:64 --scheduler tcp://host:8786 --out s.zarr
  treadex sweep --project P.treadex.json --vary road.seed=1:64:64 --out s.nc --resume   # after a stop

--vary PATH=VALUES takes a design field's dotted path (road.seed, operating.speed,
footprint.length) or the path with a unit suffix, typed in that unit: operating.speed_kmh,
operating.load_n, road.mpd_mm, footprint.length_mm, compound.modulus_mpa. VALUES is
A:B:K (K values from A to B inclusive) or a,b,c. Several --vary make every combination
(a product), or advance together with --zip.

Points that differ only in speed share one roll (the method is quasi-static): a pure
speed sweep rolls once. A point that fails is recorded in the dataset's `status`
and the sweep goes on. With --out the file is rewritten as points finish; --resume
runs only the points it does not hold as finished.
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "sweep",
        help="sweep design fields (speed, load, road seed, ...) on Dask: one NetCDF/Zarr dataset",
        description="Build the design as `treadex roll` does, simulate it at every point of the --vary axes "
        "(in this process, on a local Dask cluster or on a running scheduler) and gather the metrics, "
        "1/3-octave levels and optionally the spectra into one labelled xarray dataset.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_design_options(parser)
    sweep = parser.add_argument_group("sweep")
    sweep.add_argument("--vary", action="append", required=True, metavar="PATH=VALUES",
                       help="a design field and its values, A:B:K or a,b,c (repeatable)")
    sweep.add_argument("--zip", action="store_true", help="advance the axes together instead of every combination")
    sweep.add_argument("--spectra", action="store_true",
                       help="keep every zone's amplitude spectrum (a frequency dimension; for Campbell diagrams)")
    sweep.add_argument("--frequency-step", type=bounded_float(1e-6, 1e5, " Hz"),
                       help="bin width of the kept spectra [Hz] (default the upper frequency / 500)")
    sweep.add_argument("--zone", default="leading", help="zone of the scalar metrics (default leading)")
    sweep.add_argument("--metrics", metavar="NAME,NAME", default=None,
                       help="scalar metrics to keep, comma-separated (default: all but equilibrium_error and the belt "
                       "response's overall_velocity_level, radiated_power_proxy, spindle_force_peak_frequency)")
    engine = sweep.add_mutually_exclusive_group()
    engine.add_argument("--workers", type=_workers, default="auto",
                        help="auto (the default: the first point here, then one worker per core when that saves "
                        "more than their start), 1 (in this process) or N workers of the local engine")
    engine.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786")
    out = parser.add_argument_group("output")
    out.add_argument("--out", metavar="sweep.nc|sweep.zarr", help="write the dataset: .nc (NetCDF) or .zarr")
    out.add_argument("--resume", action="store_true",
                     help="continue the sweep in --out: run only its unfinished points")
    out.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    add_json_option(out)
    parser.set_defaults(run=run)


def _workers(text):
    """argparse type of --workers: auto or a whole number in 1..256."""
    if str(text).strip() == "auto":
        return "auto"
    return _WHOLE(text)


_WHOLE = bounded_int(1, 256)
_workers.__name__ = "auto_or_whole_number"


def _axes(args):
    """The --vary axes, checked on the default design (the paths do not depend on the base's values)."""
    from ..sweep import parse_axis

    return [parse_axis(text) for text in args.vary]


def _base(args, axes):
    """The command line's design; a swept load or speed need not be given as well."""
    swept = {axis.path for axis in axes}
    if args.project is None:
        from ..design import Design

        if "operating.load" in swept and args.load_n is None and args.load_lbf is None:
            args.load_n = Design().operating.load
        if "operating.speed" in swept and args.speed_kmh is None and args.speed_mph is None:
            from ..units import KMH

            args.speed_kmh = Design().operating.speed / KMH
    return design_from_args(args)


def run(args):
    from ..sweep import run_sweep
    from ..sweep.dataset import check_out_path, failures

    if args.out:
        check_out_path(args.out)
    if args.resume and not args.out:
        raise TreadexError("resume: needs --out, the file of the sweep to continue")
    axes = _axes(args)
    base = _base(args, axes)
    bar = None if args.no_progress else _progress_bar()
    started = time.perf_counter()
    try:
        metrics = None if args.metrics is None else [m.strip() for m in args.metrics.split(",") if m.strip()]
        dataset = run_sweep(base, axes, metrics, zipped=args.zip, zone=args.zone, spectra=args.spectra,
                            frequency_step=args.frequency_step, workers=args.workers, scheduler=args.scheduler,
                            out=args.out, resume=args.resume, progress=bar)
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - started
    status = dataset["status"].values.reshape(-1)
    failed = failures(status)
    report = {
        "points": int(status.size),
        "dims": {name: int(size) for name, size in dataset["status"].sizes.items()},
        "failed": len(failed),
        "workers": int(dataset.attrs["workers"]),
        "engine": dataset.attrs["engine"],
        "engine_reason": dataset.attrs["engine_reason"],
        "resumed": int(dataset.attrs["resumed"]),
        "wall_s": wall,
        "out": args.out,
        "design_key": base.key,
        "metrics": {name: _summary(dataset[name].values) for name in dataset.attrs["metrics"].split(",")},
        "failures": failed[:10],
    }
    if args.json:
        emit_json(report)
        return 0
    dims = " x ".join(f"{n} {s}" for n, s in report["dims"].items())
    kept = f", {report['resumed']} kept from {args.out}" if args.resume else ""
    print(f"swept {report['points']} points ({dims}{kept}) on {report['workers']} worker(s) in {wall:.3g} s; "
          f"{report['failed']} failed" + (f"; wrote {args.out}" if args.out else ""))
    print(f"engine {report['engine']}: {report['engine_reason']}")
    table = dataset[["dominant_frequency", "tonal_peak_level", "overall_level"]].to_dataframe() \
        if {"dominant_frequency", "tonal_peak_level", "overall_level"} <= set(dataset) else None
    if table is not None:
        table.columns = ["dominant [Hz]", "tonal peak [dB re 1 N]", "overall [dB re 1 N]"]
        print(table.head(40).to_string(float_format=lambda v: f"{v:.4g}"))
        if len(table) > 40:
            print(f"... {len(table) - 40} more points (--out keeps them all)")
    for message in failed[:5]:
        print(f"failed: {message.removeprefix('failed: ')}", file=sys.stderr)
    print(f"design key {base.key}")
    return 0


def _summary(values):
    import numpy as np

    finite = np.asarray(values, float)[np.isfinite(values)]
    if finite.size == 0:
        return {"min": None, "max": None}
    return {"min": float(finite.min()), "max": float(finite.max())}


def _progress_bar():
    """A tqdm bar on stderr as a ``progress(done, total)`` callback (silent when stderr is not a terminal)."""
    from tqdm import tqdm

    bar = tqdm(total=0, unit="point", file=sys.stderr, disable=None, leave=False, dynamic_ncols=True)

    def progress(done, total):
        if bar.total != total:
            bar.total = total
        bar.n = done
        bar.refresh()

    progress.close = bar.close
    return progress
