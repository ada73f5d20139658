"""Benchmark: the half-space texture pressure R (Tamaas) against the Winkler bedding.

1. One half-space solve of the road under a 150 x 160 mm patch (with its 50 mm margins) at 0.5 mm and at
   0.25 mm contact cells, against the Winkler R of the same patch (`treadex road`'s solve).
2. One revolution of summer-4rib at 1 mm elements, rolled with each model (`simulate`, a fresh cache):
   the half-space solves the road strip once, in segments, and windows it per step. What one solve per
   step would cost is estimated from a patch solve at 1 mm.

    python tests/benchmarks/bench_contact.py [--road random|aggregate] [--mpd-mm 0.8] [--json] [--skip-fine]
    python tests/benchmarks/bench_contact.py --compare     # the table of docs/contact-and-road.md

Prints the times, the iterations, the contact fractions and the share of the load R carries. Not a test:
timings on shared machines are noisy (no assertion on them). ``--compare`` rolls one revolution of
summer-4rib at 1 mm on random and aggregate roads of MPD 0.5, 0.8 and 1.2 mm with each model and prints
the contact fraction, the percentiles of R over the road strip and the leading zone's 1/3-octave levels.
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

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from core import Design, simulate  # noqa: E402
from core.cache import ResultCache  # noqa: E402
from core.contact.footprint import parametric_footprint  # noqa: E402
from core.road.halfspace import nominal_pressure, patch_halfspace_pressure  # noqa: E402
from core.road.pressure import patch_road_pressure  # noqa: E402
from core.rolling.run import TreadCompound  # noqa: E402
from core.simulation import build_road  # noqa: E402

LOAD = 4000.0  # N


def patch_solves(kind, mpd, cell):
    """The Winkler and the half-space R of one 150 x 160 mm patch on a road of 0.5 mm elements, cells of ``cell``."""
    from core.road.surface import coarsen_road

    design = Design().replace({"road.kind": kind, "road.mpd": mpd}).road
    s = int(round(0.5e-3 / cell))
    fine = build_road(design, 0.35, 0.2, cell, cell)  # the patch and its margins
    road = coarsen_road(fine, s, s)
    patch = parametric_footprint(0.15, 0.16, road.dx, road.dy)
    compound = TreadCompound()
    start = time.perf_counter()
    winkler = patch_road_pressure(patch, road, 100, tread_modulus=compound.modulus, tread_depth=compound.depth)
    winkler_s = time.perf_counter() - start
    p0 = nominal_pressure(LOAD, patch)
    texture = patch_halfspace_pressure(patch, fine, 100, p0, compound.modulus)
    return {
        "cell_mm": cell * 1e3, "cells": int(texture.R.size * s * s), "winkler_s": winkler_s,
        "halfspace_s": texture.solve_s, "iterations": texture.iterations,
        "contact_fraction": texture.contact_fraction, "winkler_r_positive": float(np.mean(winkler.R[patch.mask] > 0)),
        "r_share_halfspace": texture.texture_load(patch.element_area) / LOAD,
        "r_share_winkler": winkler.texture_load(patch.element_area) / LOAD,
        "pressure_max_kpa": texture.pressure_max / 1e3,
    }


def revolution(kind, mpd, contact):
    design = Design().replace({"road.kind": kind, "road.mpd": mpd, "road.contact": contact,
                               "tread.element_size": 1e-3, "analysis.upper_frequency": 1500.0})
    start = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = simulate(design, cache=ResultCache())
    elapsed = time.perf_counter() - start
    out = {"contact": contact, "total_s": elapsed, "steps": s.kinematics.steps,
           "road_rows": s.road.shape[0], "patch": list(s.footprint.shape),
           "equilibrium_error": s.result.equilibrium_error,
           "leading_std_n": float(s.result.zone_force["leading"].std())}
    if s.run.texture is not None:
        t = s.run.texture
        out |= {"solve_s": t.solve_s, "segments": t.segments, "iterations": t.iterations,
                "contact_fraction": t.contact_fraction, "roll_s": elapsed - t.solve_s}
    return out


def per_step_estimate(kind, mpd, steps):
    """One patch solve at 1 mm (140 x 140 mm and its margins), times the steps: the cost of a solve per step."""
    design = Design().replace({"road.kind": kind, "road.mpd": mpd}).road
    road = build_road(design, 0.3, 0.14, 1e-3, 1e-3)
    patch = parametric_footprint(0.14, 0.14, 1e-3)
    texture = patch_halfspace_pressure(patch, road, 50, nominal_pressure(LOAD, patch), TreadCompound().modulus)
    return {"patch_solve_s": texture.solve_s, "iterations": texture.iterations,
            "estimated_s": texture.solve_s * steps}


#: 1/3-octave bands of the comparison [Hz].
BANDS = (250.0, 500.0, 1000.0, 1600.0)


def compare():
    """Winkler beside the half-space on random and aggregate roads of MPD 0.5, 0.8 and 1.2 mm (one revolution, 1 mm)."""
    from core import spectra

    rows = []
    for kind in ("random", "aggregate"):
        for mpd in (0.5e-3, 0.8e-3, 1.2e-3):
            for contact in ("winkler", "halfspace"):
                design = Design().replace({"road.kind": kind, "road.mpd": mpd, "road.contact": contact,
                                           "tread.element_size": 1e-3, "analysis.upper_frequency": 1500.0})
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    s = simulate(design, cache=ResultCache())
                R = s.result.setup.R_road
                inside = R[R > 0]
                texture = s.run.texture
                fraction = texture.contact_fraction if texture is not None else float(np.mean(R > 0))
                leading = s.result.zone_force["leading"]
                levels = spectra.third_octave_levels(leading, s.kinematics.time_step, unit="N", centres=BANDS)
                bearing = s.result.tread_sums[0] * s.result.setup.area  # Σ G·T·A per step [m²]
                r_share = float(np.mean(1 - s.result.p_avg * bearing / LOAD))  # Σ R·IT·A / F_t
                rows.append({"road": kind, "mpd_mm": mpd * 1e3, "contact": contact, "contact_fraction": fraction,
                             "r_positive": float(np.mean(R > 0)),
                             "r_p50_kpa": float(np.percentile(inside, 50)) / 1e3,
                             "r_p90_kpa": float(np.percentile(inside, 90)) / 1e3,
                             "r_p99_kpa": float(np.percentile(inside, 99)) / 1e3,
                             "p_avg_kpa": float(s.result.p_avg.mean()) / 1e3, "r_share": r_share,
                             "leading_std_n": float(leading.std()),
                             "levels_db": [float(v) for v in levels.level_db], "bands_hz": list(BANDS)})
    return rows


def print_comparison(rows):
    print("road       MPD   model      contact  R>0    R P50   R P90   R P99 [kPa]  R share  leading std  "
          + "  ".join(f"{b:g} Hz" for b in BANDS) + " [dB re 1 N]")
    for r in rows:
        print(f"{r['road']:<10} {r['mpd_mm']:.1f}  {r['contact']:<10} {100 * r['contact_fraction']:5.1f} % "
              f"{100 * r['r_positive']:5.1f} % {r['r_p50_kpa']:7.0f} {r['r_p90_kpa']:7.0f} {r['r_p99_kpa']:7.0f}      "
              f"{100 * r['r_share']:5.1f} %  {r['leading_std_n']:8.2f} N  "
              + "  ".join(f"{v:6.1f}" for v in r["levels_db"]))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--road", choices=("random", "aggregate"), default="random")
    parser.add_argument("--mpd-mm", type=float, default=0.8)
    parser.add_argument("--skip-fine", action="store_true", help="skip the 0.25 mm patch solve")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--compare", action="store_true", help="the Winkler / half-space table of the docs")
    args = parser.parse_args(argv)
    if args.compare:
        rows = compare()
        print(json.dumps(rows, indent=1)) if args.json else print_comparison(rows)
        return
    mpd = args.mpd_mm * 1e-3
    report = {"road": args.road, "mpd_mm": args.mpd_mm, "cpus": os.cpu_count(),
              "load_average": list(os.getloadavg())}
    cells = (0.5e-3,) if args.skip_fine else (0.5e-3, 0.25e-3)
    report["patch"] = [patch_solves(args.road, mpd, cell) for cell in cells]
    report["revolution"] = [revolution(args.road, mpd, contact) for contact in ("winkler", "halfspace")]
    report["per_step"] = per_step_estimate(args.road, mpd, report["revolution"][1]["steps"])
    report["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    if args.json:
        print(json.dumps(report, indent=1))
        return
    print(f"{args.road} road, MPD {args.mpd_mm} mm, {LOAD:g} N; {report['cpus']} cpus, load average "
          f"{report['load_average'][0]:.2f}")
    for p in report["patch"]:
        print(f"patch 150 x 160 mm, cells of {p['cell_mm']:g} mm ({p['cells']} under the patch): half-space "
              f"{p['halfspace_s']:.2f} s ({p['iterations']} iterations), Winkler {p['winkler_s'] * 1e3:.2f} ms; "
              f"contact {100 * p['contact_fraction']:.1f} % (Winkler R > 0: {100 * p['winkler_r_positive']:.1f} %), "
              f"R carries {100 * p['r_share_halfspace']:.1f} % of the load "
              f"(Winkler {100 * p['r_share_winkler']:.1f} %)")
    w, h = report["revolution"]
    print(f"one revolution at 1 mm ({h['steps']} steps, patch {h['patch'][0]} x {h['patch'][1]}, road "
          f"{h['road_rows']} rows): Winkler {w['total_s']:.2f} s, half-space {h['total_s']:.2f} s (solve "
          f"{h['solve_s']:.2f} s in {h['segments']} segments, {h['iterations']} iterations; contact "
          f"{100 * h['contact_fraction']:.1f} %); "
          f"equilibrium {w['equilibrium_error']:.1e} / {h['equilibrium_error']:.1e}")
    print(f"leading-zone force std: Winkler {w['leading_std_n']:.2f} N, half-space {h['leading_std_n']:.2f} N")
    s = report["per_step"]
    print(f"a solve per step instead: {s['patch_solve_s']:.2f} s per patch solve ({s['iterations']} iterations) x "
          f"{h['steps']} steps = {s['estimated_s'] / 60:.0f} min (estimate)")
    print(f"peak RSS {report['peak_rss_mb']:.0f} MB")


if __name__ == "__main__":
    main()
