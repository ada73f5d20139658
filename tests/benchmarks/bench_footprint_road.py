"""Timings of G, road generation, texture statistics and R (not collected by pytest).

    .venv/bin/python tests/benchmarks/bench_footprint_road.py [--json] [--repeat N]
"""

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.contact.footprint import parametric_footprint  # noqa: E402
from core.road import aggregate_road, patch_heights, random_road  # noqa: E402
from core.road.pressure import road_pressure  # noqa: E402
from core.road.texture import texture_spectrum, texture_statistics  # noqa: E402


def best_of(repeat, call):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    return min(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    figures = {}
    figures["footprint_150x160_1mm_s"], _ = best_of(args.repeat, lambda: parametric_footprint(
        0.15, 0.16, 1e-3, shoulder_ratio=0.9, cop_shift=0.03))
    figures["footprint_150x160_0.5mm_s"], fp = best_of(args.repeat, lambda: parametric_footprint(
        0.15, 0.16, 0.5e-3, shoulder_ratio=0.9, cop_shift=0.03))
    figures["random_road_5m_x_200mm_0.5mm_s"], road = best_of(args.repeat, lambda: random_road(5.0, 0.2, 0.5e-3))
    figures["aggregate_road_5m_x_200mm_0.5mm_s"], _ = best_of(args.repeat, lambda: aggregate_road(5.0, 0.2, 0.5e-3))
    figures["texture_statistics_4M_elements_s"], _ = best_of(args.repeat,
                                                             lambda: texture_statistics(road.heights, road.dx))
    figures["texture_spectrum_4M_elements_s"], _ = best_of(args.repeat, lambda: texture_spectrum(road.heights, road.dx))
    heights = patch_heights(road, *fp.shape, start_row=1000)
    figures["road_pressure_one_patch_s"], _ = best_of(args.repeat, lambda: road_pressure(heights, fp.mask))
    if args.json:
        json.dump(figures, sys.stdout, indent=2)
        print()
    else:
        for name, seconds in figures.items():
            print(f"{name:40s} {seconds * 1e3:9.1f} ms")


if __name__ == "__main__":
    main()
