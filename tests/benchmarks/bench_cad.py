"""Benchmark (not a test): a 2,000-entity DXF drawing to T on a 1 mm grid (the issue's goal: under 2 s).

The drawing: one 160 mm × 400 mm band of 1,000 blocks (closed LWPOLYLINEs, on and off the
grid, a fifth of them with a bulged corner) on TREAD, 600 circular holes on GROOVE, 300
sipes (LWPOLYLINEs with a width) on SIPE and 100 tie-bars on TIEBAR: 2,000 entities. Printed:
the wall time of each stage (read, outlines, T on the grid), the total and its CPU time (the
wall time on a free core), the best of ``--repeats`` runs, and the element count.

    .venv/bin/python tests/benchmarks/bench_cad.py [--repeats 3] [--json]
"""

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.tread.cad.band import drawing_layout, drawing_on_grid  # noqa: E402
from core.tread.cad.drawing import read_drawing  # noqa: E402
from core.tread.cad.outlines import pitch_outlines  # noqa: E402
from core.tread.rib_factor import rib_factor_law  # noqa: E402

LENGTH, WIDTH = 400.0, 160.0  # mm


def write_drawing(path, seed=0):
    """The benchmark's 2,000-entity DXF (mm)."""
    import ezdxf

    rng = np.random.default_rng(seed)
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    space = doc.modelspace()
    space.add_lwpolyline([(0, 0), (WIDTH, 0), (WIDTH, -LENGTH), (0, -LENGTH)], close=True,
                         dxfattribs={"layer": "PITCH"})
    count = 0
    # 1,000 blocks on a 25 × 40 lattice of 6.4 × 10 mm cells, each block inset by a random margin
    for i in range(40):
        for j in range(25):
            x0, y0 = j * 6.4 + rng.uniform(0.3, 0.9), -(i * 10.0 + rng.uniform(0.3, 0.9))
            x1, y1 = (j + 1) * 6.4 - rng.uniform(0.3, 0.9), -((i + 1) * 10.0 - rng.uniform(0.3, 0.9))
            bulge = 0.3 if (i + j) % 5 == 0 else 0.0
            space.add_lwpolyline([(x0, y0, 0, 0, 0), (x1, y0, 0, 0, bulge), (x1, y1, 0, 0, 0), (x0, y1, 0, 0, 0)],
                                 format="xyseb", close=True, dxfattribs={"layer": "TREAD"})
            count += 1
    for _ in range(600):  # holes inside the blocks
        i, j = rng.integers(0, 40), rng.integers(0, 25)
        space.add_circle((j * 6.4 + 3.2, -(i * 10.0 + 5.0)), rng.uniform(0.4, 1.0), dxfattribs={"layer": "GROOVE"})
        count += 1
    for _ in range(300):  # sipes across the blocks
        i, j = rng.integers(0, 40), rng.integers(0, 25)
        y = -(i * 10.0 + rng.uniform(2.0, 8.0))
        space.add_lwpolyline([(j * 6.4 + 1.0, y), (j * 6.4 + 5.4, y + rng.uniform(-1, 1))],
                             dxfattribs={"layer": "SIPE", "const_width": 0.3})
        count += 1
    for _ in range(100):  # tie-bars in the lateral grooves
        i, j = rng.integers(1, 40), rng.integers(0, 25)
        space.add_lwpolyline([(j * 6.4 + 1.5, -i * 10.0 + 0.9), (j * 6.4 + 4.5, -i * 10.0 + 0.9),
                              (j * 6.4 + 4.5, -i * 10.0 - 0.9), (j * 6.4 + 1.5, -i * 10.0 - 0.9)],
                             close=True, dxfattribs={"layer": "TIEBAR"})
        count += 1
    doc.saveas(path)
    return count


def run_once(path):
    times = {}
    cpu = time.process_time()
    started = time.perf_counter()
    drawn = read_drawing(path)
    times["read_s"] = time.perf_counter() - started
    mark = time.perf_counter()
    outlines = pitch_outlines(drawn)
    times["outlines_s"] = time.perf_counter() - mark
    mark = time.perf_counter()
    band = drawing_on_grid(outlines, drawing_layout(outlines), 1e-3, rib_factor_law("paper"), 0.5)
    times["grid_s"] = time.perf_counter() - mark
    times["total_s"] = time.perf_counter() - started
    times["cpu_s"] = time.process_time() - cpu  # this process's CPU time: what the wall time is on a free core
    return times, band


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench.dxf"
        entities = write_drawing(path)
        best, band = None, None
        for _ in range(args.repeats):
            times, band = run_once(path)
            best = times if best is None or times["total_s"] < best["total_s"] else best
    report = {"entities": entities, "elements": int(band.T.size), "grid": list(band.T.shape), **best,
              "goal_s": 2.0, "ratio_to_goal": best["total_s"] / 2.0, "t_mean": float(band.T.mean())}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for key, value in report.items():
            print(f"{key:>14}  {value:.4g}" if isinstance(value, float) else f"{key:>14}  {value}")


if __name__ == "__main__":
    main()
