"""Benchmark of the tread FE (issue 7): one static rib analysis, one 128-step dynamic analysis.

Default meshes (static 0.01 in, dynamic C/(16 f) = 0.055 in); imports and a
warm-up run are excluded; the best of ``--repeat`` runs is reported. Goal: < 5 s each.
Issue 25: one finite-strain Fig. 8 solve (default section and mesh, 10 % compression, μ = 0: the case that
gives the paper's 1.25, and μ = 0.6, where the slip front crosses the block edge), goal < 60 s each, timed once
after its warm-up.

    .venv/bin/python tests/benchmarks/bench_tread_fe.py [--json] [--repeat 2]
"""

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.mechanics import finite_strain  # noqa: E402
from core.mechanics.fe_dynamic import tread_frf  # noqa: E402
from core.mechanics.fe_static import rib_analysis  # noqa: E402
from core.mechanics.section import TreadSection  # noqa: E402


def _best(function, repeat):
    function()  # warm-up: imports, caches
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args(argv)
    static_s, rib = _best(lambda: rib_analysis(TreadSection(rib_ratio=0.5)), args.repeat)
    dynamic_s, frf = _best(tread_frf, args.repeat)
    finite_s, block = _best(lambda: finite_strain.single_block(friction=0.0), 1)
    friction_s, rough = _best(lambda: finite_strain.single_block(friction=0.6), 1)
    report = {
        "static_rib_analysis_s": round(static_s, 3),
        "static_rib_factor": round(rib.rib_factor, 4),
        "dynamic_128_steps_s": round(dynamic_s, 3),
        "dynamic_degrees_of_freedom": frf.degrees_of_freedom,
        "dynamic_peak_frequency_hz": frf.peak_frequency,
        "goal_s": 5.0,
        "finite_strain_fig8_s": round(finite_s, 3),
        "finite_strain_edge_ratio": round(block.result.edge_to_centre_ratio, 4),
        "finite_strain_load_steps": len(block.steps),
        "finite_strain_newton_iterations": sum(step.iterations for step in block.steps),
        "finite_strain_mu06_s": round(friction_s, 3),
        "finite_strain_mu06_edge_ratio": round(rough.result.edge_to_centre_ratio, 4),
        "finite_strain_mu06_load_steps": len(rough.steps),
        "finite_strain_mu06_newton_iterations": sum(step.iterations for step in rough.steps),
        "finite_strain_goal_s": 60.0,
    }
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(f"static rib analysis (r = 0.5, default mesh)   {static_s:6.2f} s   T = {rib.rib_factor:.4f}")
        print(f"dynamic analysis, 128 Newmark steps           {dynamic_s:6.2f} s   "
              f"{frf.degrees_of_freedom} DOF, FRF peak {frf.peak_frequency:g} Hz")
        print("goal: < 5 s each")
        print(f"finite-strain Fig. 8 block (10 %, μ = 0)       {finite_s:6.2f} s   "
              f"edge ratio {block.result.edge_to_centre_ratio:.4f}, {len(block.steps)} load steps, "
              f"{report['finite_strain_newton_iterations']} Newton iterations   goal: < 60 s")
        print(f"finite-strain Fig. 8 block (10 %, μ = 0.6)     {friction_s:6.2f} s   "
              f"edge ratio {rough.result.edge_to_centre_ratio:.4f}, {len(rough.steps)} load steps, "
              f"{report['finite_strain_mu06_newton_iterations']} Newton iterations   goal: < 60 s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
