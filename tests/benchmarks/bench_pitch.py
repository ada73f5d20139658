"""Benchmark (not a test): the pitch-sequence search on the issue's instance, and the analysis throughput.

The instance: N = 64 pitches, S = 16, M = 32, L = 16 at ratios 0.8/1.0/1.2, runs of
at most 4, no S next to L; the tonal peak over orders 32..256. Printed:

* ``analysis_per_s``: sequences of 64 pitches analysed a second (order spectrum, 32..256);
* ``random_best``: the lowest tonal peak among 10,000 random feasible sequences
  (:func:`core.tread.pitch_constraints.random_feasible`), and their median;
* ``search``: for each time limit (10, 30, 60 s), the tonal peak reached by
  ``optimise`` with one restart per worker on a local Dask cluster of ``--workers``
  processes (the wall time includes starting the cluster).

    .venv/bin/python tests/benchmarks/bench_pitch.py [--workers 2] [--limits 10,30,60] [--json]
"""

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.tread.pitch_constraints import PitchRules, random_feasible  # noqa: E402
from core.tread.pitch_design import order_spectrum, tonal_orders  # noqa: E402
from core.tread.pitch_search import optimise  # noqa: E402

RULES = PitchRules({"S": 16, "M": 32, "L": 16}, max_run=4, forbid=("SL",))


def analysis_rate(count=10_000, repeats=3):
    rng = np.random.default_rng(0)
    codes = rng.integers(0, 3, size=(count, 64))
    best = np.inf
    for _ in range(repeats):
        started = time.perf_counter()
        order_spectrum(codes, RULES.ratio_values, tonal_orders(64))
        best = min(best, time.perf_counter() - started)
    return count / best, best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--limits", default="10,30,60", help="time limits per restart [s], comma-separated")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rate, seconds = analysis_rate()
    out = {"date": time.strftime("%Y-%m-%d %H:%M"), "machine": f"{os.cpu_count()} cores",
           "analysis_per_s": round(rate), "analysis_10000_s": round(seconds, 3)}
    started = time.perf_counter()
    sample = random_feasible(RULES, 10_000, seed=1)
    peaks = order_spectrum(sample, RULES.ratio_values, tonal_orders(64)).max(axis=1)
    out["random_best"] = round(float(peaks.min()), 4)
    out["random_median"] = round(float(np.median(peaks)), 4)
    out["random_s"] = round(time.perf_counter() - started, 1)
    out["search"] = []
    for limit in (float(v) for v in args.limits.split(",")):
        result = optimise(RULES, seed=1, restarts=args.workers, iterations=10**9, time_limit=limit,
                          workers=args.workers)
        out["search"].append({"time_limit_s": limit, "workers": args.workers, "tonal_peak": round(result.tonal_peak, 4),
                              "evaluations": result.evaluations, "wall_s": round(result.wall_s, 1),
                              "sequence": result.sequence})
        if not args.json:
            print(f"time limit {limit:g} s x {args.workers} workers: tonal peak {result.tonal_peak:.4f} "
                  f"({result.evaluations:,} evaluations, {result.wall_s:.1f} s) {result.sequence}", flush=True)
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"analysis: {rate:,.0f} sequences/s (10,000 in {seconds:.3f} s); random feasible: best "
              f"{out['random_best']}, median {out['random_median']} of 10,000 ({out['random_s']} s)")


if __name__ == "__main__":
    main()
