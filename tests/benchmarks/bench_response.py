"""Benchmark: one revolution at 1 mm → the belt's response, all outputs (issue 18: ≤ 2 s on 2 cores).

The design is the app's default (summer-4rib at 80 km/h, 4000 N, a random road, 1 mm
elements, the default plate belt). The roll is made first (it is the roll's own
cost, see bench_rolling.py) and not counted, nor is the first import of scipy.signal
(a one-off cost of the process, about 1 s); the response is timed cold (a new
cache), with every output the command line prints: the modal forces, the point
velocities and their 1/3-octave levels, the spindle force and its peak, and the
radiated-power proxy. It also times the direct projection on the force frames
(the tests' oracle) for the ratio, and prints the mode count and the convergence
of the outputs with the mode cutoff.

    python tests/benchmarks/bench_response.py [--element-mm 1] [--model plate|ring] [--rotation] [--json]

Not a test: timings on shared machines are noisy.
"""

import argparse
import json
import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT)]

from core import Design, simulate  # noqa: E402
from core.cache import ResultCache  # noqa: E402
from core.grid import patch_coordinates  # noqa: E402
from core.response.response import belt_response  # noqa: E402
from core.simulation import respond  # noqa: E402


def all_outputs(response):
    """Every figure of `treadex response`, so that the lazy ones are timed too."""
    levels = {p: response.velocity_levels(p).level_db for p in response.points}
    return {"overall": response.overall_velocity_level, "power": response.radiated_power_level,
            "spindle_peak": response.spindle_force_peak, "levels": levels,
            "spindle": response.spindle_force_spectrum().values.max()}


def direct_projection_seconds(result, modes, chunk=128):
    """The oracle's cost: project every force frame on the modes (frames built by slicing)."""
    s = result.setup
    x, y = patch_coordinates(s.G.shape, s.dx, s.dy)
    shapes = modes.shapes(np.repeat(x, y.size), np.tile(y, x.size)).reshape(x.size * y.size, -1)
    started = time.perf_counter()
    for start in range(0, result.kinematics.steps, chunk):
        stop = min(start + chunk, result.kinematics.steps)
        frames = result.frames(start, stop).reshape(stop - start, -1) * s.area
        frames @ shapes
    return time.perf_counter() - started


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--element-mm", type=float, default=1.0)
    parser.add_argument("--model", default="plate", choices=("plate", "ring"))
    parser.add_argument("--rotation", action="store_true", help="the belt's material moves through the patch")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)

    design = Design().replace({"tread.element_size": args.element_mm * 1e-3, "road.kind": "random",
                               "belt.model": args.model, "belt.rotation": args.rotation})
    started = time.perf_counter()
    simulation = simulate(design, warn=False)
    roll_s = time.perf_counter() - started

    started = time.perf_counter()
    import scipy.signal  # noqa: F401  (core.spectra imports it on first use: a one-off cost of the process)
    import_s = time.perf_counter() - started

    cache = ResultCache()
    started = time.perf_counter()
    _, response = respond(design, cache=cache, warn=False)
    outputs = all_outputs(response)
    response_s = time.perf_counter() - started

    direct_s = direct_projection_seconds(simulation.result, response.modes)
    belt = response.belt
    convergence = {}
    for cutoff in (2000.0, 4000.0, 8000.0):
        r = belt_response(simulation.result, belt, cutoff, design.belt.upper_frequency)
        convergence[cutoff] = (r.modes.count, r.overall_velocity_level, r.radiated_power_level)
    figures = {
        "date": time.strftime("%Y-%m-%d"),
        "cpus": os.cpu_count(),
        "element_mm": args.element_mm,
        "model": args.model,
        "steps": simulation.kinematics.steps,
        "patch": list(simulation.footprint.shape),
        "modes": response.modes.count,
        "lines": int(response.frequency.size),
        "roll_s": roll_s,
        "scipy_signal_import_s": import_s,
        "response_s": response_s,
        "direct_projection_s": direct_s,
        "direct_over_fast_projection": None,
        "overall_velocity_level_db": outputs["overall"],
        "radiated_power_proxy_db": outputs["power"],
        "spindle_force_peak_hz": outputs["spindle_peak"],
        "power_balance_error": float(abs(response.input_power.sum() - response.dissipated_power.sum())
                                     / response.dissipated_power.sum()),
        "convergence": {f"{c:g} Hz": {"modes": m, "overall_db": o, "proxy_db": p}
                        for c, (m, o, p) in convergence.items()},
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }
    from core.response.forcing import rolled_modal_forces

    started = time.perf_counter()
    rolled_modal_forces(simulation.result, response.modes)
    figures["fast_projection_s"] = time.perf_counter() - started
    figures["direct_over_fast_projection"] = direct_s / figures["fast_projection_s"]
    if args.json:
        print(json.dumps(figures, indent=1))
        return
    rotating = " (rotating)" if args.rotation else ""
    print(f"{figures['date']}, {figures['cpus']} CPUs: {args.model} belt{rotating}, {figures['steps']} steps at "
          f"{args.element_mm:g} mm, patch {figures['patch'][0]} x {figures['patch'][1]}, {figures['modes']} modes, "
          f"{figures['lines']} lines")
    print(f"roll {roll_s:.3f} s and the import of scipy.signal {import_s:.3f} s (not counted); response with all "
          f"outputs {response_s:.3f} s (target <= 2 s)")
    print(f"modal projection: fast {figures['fast_projection_s']:.3f} s, direct on the frames {direct_s:.3f} s, "
          f"ratio {figures['direct_over_fast_projection']:.1f}")
    print(f"overall velocity level {outputs['overall']:.2f} dB re 1e-9 m/s, radiated-power proxy "
          f"{outputs['power']:.2f} dB re 1 pW, spindle force peak {outputs['spindle_peak']:.1f} Hz, power balance "
          f"error {figures['power_balance_error']:.1e}")
    for cutoff, (m, o, p) in convergence.items():
        print(f"  cutoff {cutoff:6g} Hz: {m:5d} modes, overall {o:.3f} dB, proxy {p:.3f} dB")
    print(f"peak RSS {figures['peak_rss_mb']:.0f} MB")


if __name__ == "__main__":
    main()
