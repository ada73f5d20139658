"""Benchmark: the rolling fast path against the per-step reference (the oracle).

One revolution of a 2,000 mm circumference, a 150 x 200 mm patch, a random road
(MPD 0.8 mm), and the standard outputs: P_avg, total force, CoP, moments,
8 zones (leading, trailing, 6 lateral bands) and 16 probes.

    python tests/benchmarks/bench_rolling.py [--element-mm 0.5] [--json] [--no-reference]

Prints the reference time, the fast time, their ratio, the largest relative
difference over all outputs and the peak resident memory. Not a test: timings on
shared machines are noisy.
"""

import argparse
import json
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from rolling_reference import roll_reference  # noqa: E402

from core.contact.footprint import parametric_footprint  # noqa: E402
from core.road import random_road  # noqa: E402
from core.rolling import roll  # noqa: E402
from core.rolling.run import RollingOptions, simulate_rolling  # noqa: E402
from core.tread.pattern import TreadPattern  # noqa: E402


def block_tread(dx, circumference=2.0, width=0.2, pitch=0.03):
    """A block pattern with lateral grooves, two circumferential grooves and tie-bars (T = 0.95)."""
    rows, cols = int(round(circumference / dx)), int(round(width / dx))
    x = (np.arange(rows) + 0.5) * dx
    y = (np.arange(cols) + 0.5) * dx
    T = np.ones((rows, cols))
    lateral = (x % pitch) < 0.006
    T[lateral] = 0.0
    for centre in (0.07, 0.13):
        groove = np.abs(y - centre) < 0.005
        T[:, groove] = 0.0
        T[np.ix_((x % pitch) > 0.012, groove)] = 0.0
        T[np.ix_(((x % pitch) > 0.012) & ((x % pitch) < 0.016), groove)] = 0.95  # tie-bars
    pitches = int(round(circumference / pitch))
    return TreadPattern(T=T, IT=(T == 1.0).astype(np.int8), dx=dx, dy=dx, name="bench-blocks",
                        pitch_lengths=(circumference / pitches,) * pitches)


def max_relative_difference(fast, ref):
    pairs = [
        (fast.p_avg, ref["p_avg"]), (fast.total_force, ref["total_force"]),
        (fast.pitching_moment, ref["pitching_moment"]), (fast.rolling_moment, ref["rolling_moment"]),
        (np.array(list(fast.zone_force.values())), ref["zones"]), (fast.probe_force, ref["probes"]),
    ]
    return max(float(np.max(np.abs(a - b)) / np.max(np.abs(b))) for a, b in pairs)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--element-mm", type=float, default=0.5)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--no-reference", action="store_true", help="time only the fast path (for memory runs)")
    args = parser.parse_args(argv)
    dx = args.element_mm * 1e-3
    tread = block_tread(dx)
    footprint = parametric_footprint(0.15, 0.2, dx, shoulder_ratio=0.9, cop_shift=0.02)
    road = random_road(2.0 + 0.16, 0.2, dx, mpd=0.8e-3, seed=1)
    rng = np.random.default_rng(0)
    n, m = footprint.shape
    probes = tuple((int(i), int(j)) for i, j in zip(rng.integers(0, n, 16), rng.integers(0, m, 16)))
    options = RollingOptions(probes=probes, ribs=False, lateral_bands=6)
    simulate_rolling(tread, footprint, road, 4000.0, 80 / 3.6, distance=0.2, options=options)  # warm-up
    start = time.perf_counter()
    run = simulate_rolling(tread, footprint, road, 4000.0, 80 / 3.6, revolutions=1, options=options)
    fast_s = time.perf_counter() - start
    peak_rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    setup, kinematics = run.result.setup, run.result.kinematics
    engine_start = time.perf_counter()
    roll(setup, kinematics)
    engine_s = time.perf_counter() - engine_start
    reference_s = max_rel = speedup = None
    if not args.no_reference:
        start = time.perf_counter()
        ref = roll_reference(setup, kinematics)
        reference_s = time.perf_counter() - start
        speedup = reference_s / engine_s
        max_rel = max_relative_difference(run.result, ref)
    report = {
        "element_mm": args.element_mm,
        "steps": kinematics.steps,
        "patch": [n, m],
        "zones": len(setup.zones),
        "probes": len(setup.probes),
        "reference_s": reference_s,
        "fast_s": engine_s,
        "fast_with_setup_s": fast_s,
        "speedup": speedup,
        "max_rel_diff": max_rel,
        "peak_rss_mb": peak_rss_mb,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"{kinematics.steps} steps, patch {n} x {m}, {len(setup.zones)} zones, {len(setup.probes)} probes")
    print(f"fast path {engine_s:.3f} s (with road pressure and zones {fast_s:.3f} s), peak RSS {peak_rss_mb:.0f} MB")
    if reference_s is not None:
        print(f"reference {reference_s:.3f} s, speedup {speedup:.1f}x, max relative difference {max_rel:.2e}")


if __name__ == "__main__":
    main()
