"""Benchmark (not a test): time from a changed input to updated plots in the served app.

Starts ``panel serve dashboard/app.py`` on a free localhost port, opens it in
Debian's headless chromium, then changes the speed and the road seed N times
each (default 20) at the default 1 mm elements. The speed is changed with the
Spectra tab open, the seed with the Footprint tab open, so the timed update
includes redrawing those plots.

Each sample is timed in the page, by the page's own clock: from the Enter
keydown that commits the value in the slider's box to the start of the second
animation frame after the page shows the new result revision. The status line
comes in the same message as the plot updates, and Bokeh repaints its plots in
the next animation frame, so by then they are painted. The page is not polled
while the server computes (a MutationObserver notices the revision), so the
benchmark takes no CPU from the server. The driver's wall time, from pressing
Enter to Playwright hearing of the painted revision, is printed too. Prints the median and p95 per input;
``--json`` prints one object.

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


#: Records, by the page clock, every Enter keydown and, for each result revision, the animation
#: frame after the one that first shows it. A MutationObserver on the status line's shadow root
#: notices the revision, and ``paintedAfter(revision)`` is a promise of the next one: nothing
#: polls the page while the server computes.
PAGE_CLOCK_JS = """() => new Promise((ready) => {
  const clock = window.__treadex = {enters: [], frames: {}, revision: null, waiters: [], root: null};
  window.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') clock.enters.push(performance.now());
  }, true);
  const rootOf = (root) => {
    if (root.querySelector('.treadex-status')) return root;
    for (const host of root.querySelectorAll('*')) {
      if (host.shadowRoot) { const inner = rootOf(host.shadowRoot); if (inner) return inner; }
    }
    return null;
  };
  const painted = (revision, now) => {
    clock.frames[revision] = now;
    const due = clock.waiters.filter((w) => +revision > w.before);
    clock.waiters = clock.waiters.filter((w) => +revision <= w.before);
    for (const w of due) w.resolve([clock.enters.at(-1), now, +revision]);
  };
  const read = () => {
    const element = clock.root.querySelector('.treadex-status');
    const revision = element && element.getAttribute('data-revision');
    if (revision === null || revision === clock.revision) return;
    clock.revision = revision;
    requestAnimationFrame(() => requestAnimationFrame((now) => painted(revision, now)));
  };
  const watch = (done) => {
    const root = rootOf(document);
    if (!root) { setTimeout(() => watch(done), 100); return; }
    if (clock.observer) clock.observer.disconnect();
    clock.root = root;
    clock.observer = new MutationObserver(read);
    clock.observer.observe(root, {subtree: true, childList: true, attributes: true, characterData: true});
    read();
    done();
  };
  clock.paintedAfter = (before) => new Promise((resolve, reject) => {
    if (clock.root.host && !clock.root.host.isConnected) watch(() => {});  // Panel re-rendered the status pane
    clock.waiters.push({before, resolve});
    setTimeout(() => reject(new Error(`no revision after ${before} painted within 60 s`)), 60000);
  });
  watch(ready);
})"""


def _revision(page):
    return int(page.evaluate("() => window.__treadex.revision"))


def _timed_change(page, css, value):
    """(page-clock latency, driver wall time) of one committed change [s]."""
    before = _revision(page)
    box = page.locator(f".{css} input.bk-input").first
    box.fill(str(value))
    painted = page.evaluate_handle(f"() => ({{result: window.__treadex.paintedAfter({before})}})")
    start = time.perf_counter()
    box.press("Enter")
    enter, frame, revision = painted.evaluate("(handle) => handle.result")
    wall = time.perf_counter() - start
    assert revision > before
    return (frame - enter) / 1e3, wall


def _summary(samples):
    ordered = sorted(samples)
    return {"median_s": statistics.median(ordered), "p95_s": ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))],
            "n": len(ordered)}


def _summaries(samples):
    page, wall = zip(*samples)
    return {**_summary(page), "driver": _summary(wall)}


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
            page.evaluate(PAGE_CLOCK_JS)
            page.wait_for_timeout(8000)  # let the start-up FE solve finish
            page.locator(".bk-tab").filter(has_text="Spectra").first.click()  # the plot a speed change redraws
            page.wait_for_timeout(2000)
            speed = [_timed_change(page, "w-operating-speed", 60 + 2 * (i % 10) + (i // 10))
                     for i in range(args.repeats)]
            page.locator(".bk-tab").filter(has_text="Footprint").first.click()  # P and R redraw on a new road
            page.wait_for_timeout(2000)
            page.locator(".card-header").filter(has_text="Road").first.click()
            page.locator(".w-road-seed input.bk-input").first.wait_for()
            seed = [_timed_change(page, "w-road-seed", 2 + i) for i in range(args.repeats)]
            browser.close()
    finally:
        process.terminate()
        process.wait(timeout=10)
    result = {"speed": _summaries(speed), "road_seed": _summaries(seed), "element_mm": 1.0, "target_median_s": 0.3}
    if args.json:
        print(json.dumps(result))
    else:
        print("Enter keydown to painted plots, page clock (target median 0.3 s); driver wall time in brackets")
        for name in ("speed", "road_seed"):
            r, d = result[name], result[name]["driver"]
            print(f"{name:10s} median {r['median_s']:.3f} s   p95 {r['p95_s']:.3f} s   (n = {r['n']})   "
                  f"[driver median {d['median_s']:.3f} s, p95 {d['p95_s']:.3f} s]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
