"""Benchmark (not a test): time from a changed input to updated plots in the served app.

Starts ``panel serve dashboard/app.py`` on a free localhost port, opens it in
Debian's headless chromium, then changes the speed and the road seed N times
each (default 20) at the default 1 mm elements. Each sample is the wall time from
committing the value (Enter in the slider's box) until the page shows the new
result revision (the status line is sent with the plot updates of that
revision). The speed is changed with the Spectra tab open, the seed with the
Footprint tab open, so the timed update includes redrawing those plots. Prints
the median and p95 per input; ``--json`` prints one object.

    .venv/bin/python tests/benchmarks/bench_dashboard.py [--repeats 20] [--json]
"""

import argparse
import json
import socket
import statistics
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]


def _serve():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    panel = Path(sys.executable).parent / "panel"
    process = subprocess.Popen(
        [str(panel), "serve", "dashboard/app.py", "--address", "127.0.0.1", "--port", str(port),
         "--allow-websocket-origin", f"127.0.0.1:{port}", "--liveness"],
        cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/liveness", timeout=5):
                return process, f"http://127.0.0.1:{port}/app"
        except OSError:
            time.sleep(0.3)
    process.kill()
    raise RuntimeError("panel serve did not start")


def _revision(page):
    return int(page.locator(".treadex-status").get_attribute("data-revision"))


def _timed_change(page, css, value):
    before = _revision(page)
    box = page.locator(f".{css} input.bk-input").first
    box.fill(str(value))
    start = time.perf_counter()
    box.press("Enter")
    while _revision(page) <= before:
        page.wait_for_timeout(5)
    return time.perf_counter() - start


def _summary(samples):
    ordered = sorted(samples)
    return {"median_s": statistics.median(ordered), "p95_s": ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))],
            "n": len(ordered)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    from playwright.sync_api import sync_playwright

    process, url = _serve()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(url, timeout=120_000)
            page.locator(".treadex-status[data-peak]").wait_for(timeout=120_000)
            page.wait_for_timeout(8000)  # let the start-up FE solve finish
            page.locator(".bk-tab").filter(has_text="Spectra").first.click()  # the plot a speed change redraws
            page.wait_for_timeout(2000)
            speed = [_timed_change(page, "w-operating-speed", 60 + 2 * (i % 10) + (i // 10)) for i in range(args.repeats)]
            page.locator(".bk-tab").filter(has_text="Footprint").first.click()  # P and R redraw on a new road
            page.wait_for_timeout(2000)
            page.locator(".card-header").filter(has_text="Road").first.click()
            page.locator(".w-road-seed input.bk-input").first.wait_for()
            seed = [_timed_change(page, "w-road-seed", 2 + i) for i in range(args.repeats)]
            browser.close()
    finally:
        process.terminate()
        process.wait(timeout=10)
    result = {"speed": _summary(speed), "road_seed": _summary(seed), "element_mm": 1.0, "target_median_s": 0.3}
    if args.json:
        print(json.dumps(result))
    else:
        for name in ("speed", "road_seed"):
            r = result[name]
            print(f"{name:10s} median {r['median_s']:.3f} s   p95 {r['p95_s']:.3f} s   (n = {r['n']}, target median 0.3 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
