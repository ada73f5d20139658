"""Benchmark: ten seconds of sound at 48 kHz from a simulated revolution (issue 28: under 1 s), and a pass-by.

The design is the app's default (summer-4rib at 80 km/h, a random road, 1 mm elements).
Its records (one revolution per road seed) are simulated first and not counted: the
synthesis is timed from the simulated revolution on, warm (the records cached), for a
zone force, with A-weighting, and with four roads taking turns; then the pass-by of
those ten seconds (the fractional-delay interpolation and the fast L_A).

    python tests/benchmarks/bench_sound.py [--seconds 10] [--rate 48000] [--json]

Not a test: timings on shared machines are noisy.
"""

import argparse
import json
import sys
import time
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path[:0] = [str(ROOT)]

from core import Design  # noqa: E402
from core.sound import ListeningRequest, listen, pass_by, shared_gain  # noqa: E402


def best_of(repeat, function):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        value = function()
        times.append(time.perf_counter() - start)
    return min(times), value


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--rate", type=int, default=48000)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    design = Design()
    warnings.simplefilter("ignore")
    figures = {}
    for name, request in (("leading, 1 road", ListeningRequest(seconds=args.seconds, rate=args.rate, roads=1)),
                          ("leading, 4 roads", ListeningRequest(seconds=args.seconds, rate=args.rate, roads=4)),
                          ("leading, 4 roads, A", ListeningRequest(seconds=args.seconds, rate=args.rate, roads=4,
                                                                   a_weighting=True))):
        start = time.perf_counter()
        listen(design, request)  # the records are simulated (and cached) here: not counted
        simulated = time.perf_counter() - start
        seconds, sound = best_of(3, lambda: listen(design, request))
        shared_gain([sound], request)
        figures[name] = {"synthesis_s": seconds, "records_first_s": simulated, "samples": sound.samples.size,
                         "goal_s": 1.0, "ratio_to_goal": seconds / 1.0}
    sound = listen(design, ListeningRequest(seconds=args.seconds, rate=args.rate, roads=1))
    seconds, passing = best_of(1, lambda: pass_by(sound.samples, sound.rate, design.operating.speed))
    figures["pass-by"] = {"seconds_s": seconds, "samples": passing.pressure.size}
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    for name, values in figures.items():
        text = (f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in values.items())
        print(f"{name}: " + ", ".join(text))


if __name__ == "__main__":
    main()
