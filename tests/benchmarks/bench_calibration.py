"""Benchmark: fitting the belt to 30 measured modes (issue 26: under 10 s), and to a mobility.

The data are synthetic (core.response.calibration.synthetic, a known truth, 0.5 % noise on the
frequencies, 2 % on the mobility), so each fit's recovery of the truth is printed too. Cases:

* 30 labelled modes, the mass held (the plate's six stiffnesses free);
* the same 30 modes unlabelled (matched by assignment at every round) from a start 5 % off;
* the lowest 30 modes of the ring (three stiffnesses);
* a drive-point mobility of 160 lines, 50-1250 Hz (the mass, six stiffnesses and η free);
* those 30 modes and the mobility jointly.

Each is timed cold, best of ``--repeat``.

    python tests/benchmarks/bench_calibration.py [--repeat 3] [--json]

Not a test: timings on shared machines are noisy.
"""

import argparse
import dataclasses
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT)]

from core.response.belt import Belt  # noqa: E402
from core.response.calibration import ModalData, fit_belt, synthetic_mobility, synthetic_modes  # noqa: E402

#: Goal of the 30-mode fit [s].
GOAL = 10.0
TRUTH = Belt(radius=0.316, width=0.16, mass_per_area=10.0, bending_x=7.0, bending_y=1.5, bending_xy=0.8,
             tension_x=3.5e4, tension_y=6.0e3, foundation=1.3e6, loss_factor=0.08)
START = Belt(radius=0.316, width=0.16)
MASS = {"mass_per_area": 10.0}


def lowest(data, count):
    return ModalData(n=data.n[:count], m=data.m[:count], frequency=data.frequency[:count], source=data.source)


def cases():
    modes = lowest(synthetic_modes(TRUTH, max_n=40, max_m=4, noise=5e-3, seed=1), 30)
    unlabelled = dataclasses.replace(modes, n=np.full(30, np.nan), m=np.full(30, np.nan))
    near = dataclasses.replace(TRUTH, bending_x=7.35, bending_y=1.42, tension_x=3.64e4, foundation=1.25e6)
    ring_truth = dataclasses.replace(TRUTH, model="ring", foundation=4e6)
    ring = lowest(synthetic_modes(ring_truth, max_n=40, noise=5e-3, seed=2), 30)
    mobility = synthetic_mobility(TRUTH, np.geomspace(50.0, 1250.0, 160), noise=0.02, seed=3)
    return {
        "30 labelled modes (plate, mass held)": (TRUTH, lambda: fit_belt(START, modes=modes, fixed=MASS)),
        "30 unlabelled modes (plate, mass held)": (TRUTH, lambda: fit_belt(near, modes=unlabelled, fixed=MASS)),
        "30 modes (ring, mass held)": (ring_truth, lambda: fit_belt(dataclasses.replace(START, model="ring"),
                                                                    modes=ring, fixed=MASS)),
        "mobility, 160 lines (mass free)": (TRUTH, lambda: fit_belt(START, mobility=mobility)),
        "30 modes and the mobility jointly": (TRUTH, lambda: fit_belt(START, modes=modes, mobility=mobility)),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rows = []
    for name, (truth, run) in cases().items():
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            fit = run()
            times.append(time.perf_counter() - start)
        errors = {k: getattr(fit.belt, k) / getattr(truth, k) - 1 for k in fit.free}
        worst = max(errors, key=lambda k: abs(errors[k]))
        sigmas = max(abs(getattr(fit.belt, k) - getattr(truth, k)) / fit.standard_errors[k] for k in fit.free)
        rows.append({"case": name, "best_s": min(times), "evaluations": fit.evaluations, "free": len(fit.free),
                     "largest_parameter_error": abs(errors[worst]), "worst_parameter": worst,
                     "largest_error_in_standard_errors": sigmas, "rms_relative_error": fit.rms_relative_error,
                     "mobility_rms_error_db": fit.mobility_rms_error_db})
    load = os.getloadavg()[0]
    if args.json:
        print(json.dumps({"rows": rows, "goal_s": GOAL, "load_average": load}, indent=1))
        return
    print(f"load average {load:.1f} on {os.cpu_count()} CPUs; best of {args.repeat}")
    for row in rows:
        extra = "" if row["mobility_rms_error_db"] is None else f", mobility RMS {row['mobility_rms_error_db']:.2f} dB"
        print(f"{row['case']:<40} {row['best_s']:7.3f} s ({row['evaluations']} evaluations, {row['free']} free; "
              f"largest error {100 * row['largest_parameter_error']:.2f} % ({row['worst_parameter']}), at most "
              f"{row['largest_error_in_standard_errors']:.1f}σ{extra})")
    first = rows[0]["best_s"]
    print(f"30-mode fit: {first:.3f} s, {GOAL / first:.0f} times under the {GOAL:g} s goal")


if __name__ == "__main__":
    main()
