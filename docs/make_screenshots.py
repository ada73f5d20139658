"""Take the app's screenshots for the manual (docs/app.md): one PNG per tab, 1600 × 900.

    .venv/bin/python docs/make_screenshots.py            # writes docs/images/dashboard-*.png
    .venv/bin/python docs/make_screenshots.py --out /tmp/shots

It starts ``panel serve dashboard/app.py`` on a free port of 127.0.0.1, opens the page in
Debian's headless chromium (through Playwright; never ``playwright install``), waits for the
first run and for the FE section the page solves on load, then shows each tab with the
sidebar section that belongs to it, waits until the tab's plots are drawn and saves the
page. The server is stopped by its PID at the end, also on failure. The app opens on
``Design()`` (summer-4rib, 1 mm elements, 4 kN, 80 km/h, a seeded random road), so every run
shows the same numbers; only font rendering may differ between machines.

Every request the page makes to a host other than 127.0.0.1, and every console error, is
printed: the screenshots should show the app working offline.
"""

import argparse
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1600, "height": 900}
LOCAL = ("http://127.0.0.1", "ws://127.0.0.1", "data:", "blob:", "about:")

#: (tab, file name, sidebar card shown at the top of the sidebar, what must be drawn first:
#: plot titles (prefixes) and texts).
SHOTS = [
    ("Tread", "dashboard-tread.png", "Tread", ["Tread image", "T (Eq. 4-7)", "IT (contact)"], ["Land/sea ratio"]),
    ("Footprint", "dashboard-footprint.png", "Footprint", ["P at step", "G (global", "R (road"],
     ["Equilibrium at step"]),
    ("Histories", "dashboard-histories.png", "Road", ["Zone and probe", "Average pressure"], []),
    ("Spectra", "dashboard-spectra.png", "Operating point", ["Amplitude spectrum"], ["Pitch frequency"]),
    ("Tread dynamics", "dashboard-dynamics.png", "Operating point", [], ["Wave speed C (Eq. 1)"]),
    ("Tread mechanics", "dashboard-mechanics.png", "Operating point", ["Rib cell", "Carcass-line stress"],
     ["Rib factor"]),
    ("Tire response", "dashboard-response.png", "Operating point", ["Belt dispersion", "Belt radial velocity",
                                                                     "Spindle force"], ["modes"]),
]

#: Titles of the Bokeh plots drawn on the page.
PLOT_TITLES_JS = """() => {
  const seen = new Set(), titles = [];
  function walk(v) {
    if (!v || seen.has(v)) return; seen.add(v);
    if (v.model && v.model.title && v.model.title.text) titles.push(String(v.model.title.text));
    for (const k of (v.child_views || [])) walk(k);
  }
  for (const root of Object.values(Bokeh.index)) walk(root);
  return titles;
}"""


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(port):
    """``panel serve dashboard/app.py`` on 127.0.0.1:``port``, answering /liveness (a Popen)."""
    panel = Path(sys.executable).parent / "panel"
    process = subprocess.Popen(
        [str(panel), "serve", "dashboard/app.py", "--address", "127.0.0.1", "--port", str(port),
         "--allow-websocket-origin", f"127.0.0.1:{port}", "--liveness"],
        cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 90
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/liveness", timeout=5) as answer:
                if answer.status == 200:
                    return process
        except OSError:
            pass
        if process.poll() is not None or time.monotonic() > deadline:
            stop_server(process)
            raise RuntimeError(f"panel serve did not start on port {port}")
        time.sleep(0.3)


def stop_server(process):
    """End the server started here (by its PID)."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def wait_drawn(page, titles, texts, timeout=120):
    """Wait until a plot titled with each prefix of ``titles`` and each text of ``texts`` are on the page."""
    deadline = time.monotonic() + timeout
    while True:
        drawn = page.evaluate(PLOT_TITLES_JS)
        missing = [t for t in titles if not any(d.startswith(t) for d in drawn)]
        missing += [t for t in texts if not page.get_by_text(t).first.is_visible()]
        if not missing:
            return
        if time.monotonic() > deadline:
            raise RuntimeError(f"not drawn within {timeout} s: {missing}")
        page.wait_for_timeout(250)


def show_card(page, title):
    """Open the sidebar card ``title`` (Footprint and Road start collapsed) and scroll it to the top."""
    header = page.locator(".card-header").filter(has_text=title).first
    if header.locator("svg.icon-tabler-chevron-right").count():  # a collapsed card's chevron points right
        header.click()
        page.wait_for_timeout(1000)
    header.evaluate("e => e.scrollIntoView({block: 'start'})")
    page.wait_for_timeout(300)


def no_notifications(page, timeout=15):
    """Wait until no notification is on screen (each lasts 6 s)."""
    deadline = time.monotonic() + timeout
    while page.locator(".notyf__toast").count() and time.monotonic() < deadline:
        page.wait_for_timeout(250)


def take(out):
    from playwright.sync_api import sync_playwright

    out.mkdir(parents=True, exist_ok=True)
    port = free_port()
    server = start_server(port)
    outside, errors = [], []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport=VIEWPORT)
            page.on("request", lambda r: None if r.url.startswith(LOCAL) else outside.append(r.url))
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"http://127.0.0.1:{port}/app", timeout=120_000)
            page.locator(".treadex-status[data-peak]").wait_for(timeout=120_000)
            for tab, name, card, titles, texts in SHOTS:
                page.locator(".bk-tab").filter(has_text=tab).first.click()
                wait_drawn(page, titles, texts)
                show_card(page, card)
                page.mouse.move(VIEWPORT["width"] - 5, 30)  # over the header: no hover tooltip on a plot
                page.wait_for_timeout(1500)  # the last redraws paint
                no_notifications(page)
                page.screenshot(path=str(out / name))
                print(f"wrote {out / name} ({tab} tab; sidebar: {card})")
            browser.close()
    finally:
        stop_server(server)
    for url in sorted(set(outside)):
        print(f"request outside localhost: {url}")
    for message in errors:
        print(f"console error: {message}")
    return 1 if outside or errors else 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images", help="folder of the PNGs")
    args = parser.parse_args(argv)
    return take(args.out)


if __name__ == "__main__":
    sys.exit(main())
