"""Benchmark (not a test): sweeps on a local Dask cluster against direct simulate calls.

Printed (the design: the library's summer-4rib on a random road at 1 mm, 4000 N, 80 km/h, one revolution):

* ``seed_sweep``: 16-point road-seed sweeps on a LocalCluster of 1 worker and of 2
  workers (clusters started before the clock runs; their start is printed apart): the
  first sweep on fresh workers (cold: each worker analyses the tread image once) and
  the median of three more (warm, other seeds), and the speed-ups of 2 over 1 (aim: at
  least 1.7);
* ``overhead``: 16 other designs simulated one after another in this process with
  ``simulate`` (the tread analysed already, as on a warm worker), alone and with the
  figures a sweep keeps of each point (:func:`~core.sweep.metrics.point_metrics`),
  against the warm 1-worker sweep: the sweep's extra time per point (aim: at most 10 %);
* ``speed_sweep``: a 9-point speed sweep (40..120 km/h) in this process, against one
  ``simulate`` of the base (cache emptied before each): one roll, re-timed eight times.

    .venv/bin/python tests/benchmarks/bench_sweep.py [--points 16] [--element-mm 1] [--json]

``--user-clock`` measures instead what a user waits for: ``treadex sweep`` run as a command, from its
start to its exit (the interpreter, the imports and the engine's start included), for the issue's
two workloads (16 road seeds at 0.5 mm and 8 at 1 mm, 4000 N, 80 km/h, 3 revolutions): with
``--workers 1``, with ``--workers 2`` on each local engine (:data:`core.sweep.engine.LOCAL_ENGINES`),
and with ``--workers auto``; the speed-up of each over ``--workers 1``, the engine that ran and why,
its CPU time (the command's and its children's; a load-robust view of each engine's overhead),
and a check that every run gave the same figures:

    .venv/bin/python tests/benchmarks/bench_sweep.py --user-clock [--repeat 1] [--json]
"""

import argparse
import json
import os
import resource
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.cache import RESULTS  # noqa: E402
from core.cluster import local_cluster  # noqa: E402
from core.design import Design  # noqa: E402
from core.simulation import simulate  # noqa: E402
from core.sweep import run_sweep  # noqa: E402
from core.sweep.metrics import point_metrics  # noqa: E402
from core.sweep.run import sweep_options  # noqa: E402


def timed(function):
    started = time.perf_counter()
    value = function()
    return time.perf_counter() - started, value


def _warm_up():
    import scipy.signal  # noqa: F401 - the windows of the spectra

    import core.simulation  # noqa: F401
    import core.sweep.metrics  # noqa: F401


def on_cluster(base, points, workers, repeats=4):
    """Cluster start [s], and the wall times [s] of ``repeats`` sweeps of ``points`` road seeds (other seeds each time).

    The first sweep is cold (each worker analyses the tread image once), the others warm.
    """
    from distributed import Client

    started = time.perf_counter()
    with local_cluster(workers) as cluster, Client(cluster) as client:
        client.run(_warm_up)  # the workers import what a point needs before the clock runs, as this process has
        start_s = time.perf_counter() - started
        walls, datasets = [], []
        for r in range(repeats):
            axes = [f"road.seed={r * points + 1}:{(r + 1) * points}:{points}"]
            wall, ds = timed(lambda: run_sweep(base, axes, client=client, bands=True))
            walls.append(wall)
            datasets.append(ds)
    return start_s, walls, datasets


#: The issue's workloads: (name, command line arguments).
WORKLOADS = (
    ("16 seeds at 0.5 mm", ["--element-mm", "0.5", "--vary", "road.seed=1:16:16"]),
    ("8 seeds at 1 mm", ["--element-mm", "1", "--vary", "road.seed=1:8:8"]),
)
#: Run as a command: the engine named first, then treadex's arguments.
COMMAND = ("import sys; import core.sweep.engine as engine; engine.LOCAL_ENGINE = sys.argv[1]; "
           "from core.cli import main; sys.exit(main(sys.argv[2:]))")


def user_clock(repeat):
    """Each workload as a command with each engine, timed from its start to its exit (best of ``repeat``)."""
    import subprocess

    from core.sweep.engine import LOCAL_ENGINE, LOCAL_ENGINES

    common = ["sweep", "summer-4rib", "--load-n", "4000", "--speed-kmh", "80", "--revolutions", "3",
              "--no-progress", "--json"]
    runs = [("workers 1", LOCAL_ENGINE, "1")] + [(f"workers 2, {e}", e, "2") for e in LOCAL_ENGINES] \
        + [("workers auto", LOCAL_ENGINE, "auto")]
    environment = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    out = {}
    for name, arguments in WORKLOADS:
        rows, figures = {}, set()
        for label, engine, workers in runs:
            best = None
            for _ in range(repeat):
                load = os.getloadavg()[0]
                before = resource.getrusage(resource.RUSAGE_CHILDREN)
                started = time.perf_counter()
                command = [sys.executable, "-c", COMMAND, engine, *common, *arguments, "--workers", workers]
                done = subprocess.run(command, capture_output=True, text=True, env=environment, check=True)
                wall = time.perf_counter() - started
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
                report = json.loads(done.stdout)
                figures.add(json.dumps(report["metrics"], sort_keys=True))
                if best is None or wall < best["user_s"]:
                    best = {"user_s": round(wall, 2), "sweep_s": round(report["wall_s"], 2), "cpu_s": round(cpu, 2),
                            "load_1min": load,
                            "engine": report["engine"], "workers": report["workers"],
                            "reason": report["engine_reason"], "failed": report["failed"]}
            rows[label] = best
        one = rows["workers 1"]["user_s"]
        for row in rows.values():
            row["speed_up"] = round(one / row["user_s"], 2)
        out[name] = {"runs": rows, "same_figures": len(figures) == 1}
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=16)
    parser.add_argument("--element-mm", type=float, default=1.0)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--user-clock", action="store_true", help="time treadex sweep as a user waits for it")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each (--user-clock; the best is kept)")
    args = parser.parse_args()
    if args.user_clock:
        out = {"date": time.strftime("%Y-%m-%d %H:%M"), "machine": f"{os.cpu_count()} cores",
               "workloads": user_clock(args.repeat)}
        if args.json:
            print(json.dumps(out, indent=1))
            return
        print(f"{out['date']}, {out['machine']}: treadex sweep from its start to its exit")
        for name, workload in out["workloads"].items():
            print(f"{name} (same figures on every run: {workload['same_figures']})")
            for label, row in workload["runs"].items():
                print(f"  {label:22s} {row['user_s']:7.2f} s  x{row['speed_up']:<5} CPU {row['cpu_s']:6.2f} s  "
                      f"load {row['load_1min']:.1f}  "
                      f"ran {row['engine']} on {row['workers']}: {row['reason']}")
        return
    warnings.simplefilter("ignore")
    base = Design().replace({"tread.element_size": args.element_mm * 1e-3})
    out = {"date": time.strftime("%Y-%m-%d %H:%M"), "machine": f"{os.cpu_count()} cores",
           "element_mm": args.element_mm, "points": args.points}

    start1, walls1, one = on_cluster(base, args.points, 1)
    start2, walls2, two = on_cluster(base, args.points, 2)
    for a, b in zip(one, two):
        assert a.attrs["failed"] == b.attrs["failed"] == 0
        assert (a.overall_level.values == b.overall_level.values).all()  # the same numbers on 1 and 2 workers
    warm1, warm2 = float(np.median(walls1[1:])), float(np.median(walls2[1:]))
    out["seed_sweep"] = {"workers_1_cold_s": round(walls1[0], 2), "workers_2_cold_s": round(walls2[0], 2),
                         "cold_speed_up": round(walls1[0] / walls2[0], 2),
                         "workers_1_warm_s": round(warm1, 2), "workers_2_warm_s": round(warm2, 2),
                         "warm_speed_up": round(warm1 / warm2, 2),
                         "cluster_start_s": [round(start1, 2), round(start2, 2)]}

    designs = [base.replace("road.seed", seed) for seed in range(1001, 1001 + args.points)]
    options = sweep_options(base)
    point_metrics(simulate(base), options["metrics"], options["zone"], options["centres"])  # warm, as a worker is
    direct, _ = timed(lambda: [simulate(d) for d in designs])
    designs = [base.replace("road.seed", seed) for seed in range(2001, 2001 + args.points)]
    figures, _ = timed(lambda: [point_metrics(simulate(d), options["metrics"], options["zone"], options["centres"])
                                for d in designs])
    out["overhead"] = {"direct_per_point_s": round(direct / args.points, 3),
                       "direct_with_figures_per_point_s": round(figures / args.points, 3),
                       "sweep_per_point_s": round(warm1 / args.points, 3),
                       "overhead": round(warm1 / direct - 1, 3), "engine_overhead": round(warm1 / figures - 1, 3)}

    speeds = ["operating.speed_kmh=40:120:9"]
    RESULTS.clear()
    roll_s, _ = timed(lambda: simulate(base))
    RESULTS.clear()
    sweep_s, speed = timed(lambda: run_sweep(base, speeds, workers=1, spectra=True))
    out["speed_sweep"] = {"one_roll_s": round(roll_s, 2), "nine_speeds_s": round(sweep_s, 2),
                          "ratio": round(sweep_s / roll_s, 2), "failed": int(speed.attrs["failed"])}
    if args.json:
        print(json.dumps(out, indent=1))
        return
    s, o, v = out["seed_sweep"], out["overhead"], out["speed_sweep"]
    print(f"{out['date']}, {out['machine']}, {args.points} points at {args.element_mm:g} mm")
    print(f"seed sweep, cold (the workers' first): 1 worker {s['workers_1_cold_s']} s, 2 workers "
          f"{s['workers_2_cold_s']} s, speed-up {s['cold_speed_up']}")
    print(f"seed sweep, warm (median of 3): 1 worker {s['workers_1_warm_s']} s, 2 workers {s['workers_2_warm_s']} s, "
          f"speed-up {s['warm_speed_up']} (aim >= 1.7); cluster start {s['cluster_start_s']} s")
    print(f"overhead: simulate {o['direct_per_point_s']} s/point, simulate and the sweep's figures "
          f"{o['direct_with_figures_per_point_s']} s/point, sweep on 1 worker {o['sweep_per_point_s']} s/point: "
          f"{o['overhead'] * 100:.1f} % over simulate (aim <= 10 %), {o['engine_overhead'] * 100:.1f} % over "
          f"simulate with the figures (the engine's own)")
    print(f"speed sweep: 9 speeds {v['nine_speeds_s']} s against one roll {v['one_roll_s']} s ({v['ratio']}x)")


if __name__ == "__main__":
    main()
