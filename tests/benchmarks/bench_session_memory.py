"""Benchmark (not a test): what a closed session leaves behind — gc counts, RSS, and malloc_trim's share of it.

Runs ``panel serve`` of the app inside this process (as ``treadex serve`` runs it,
:func:`core.cli.serve.serve_command`), opens pages in Debian's headless chromium one
after another, closes them, waits until their sessions have ended and then counts,
after ``gc.collect()``, the objects still alive: the app's states and views, Bokeh
documents, Panel's ``jscallback`` registry, every object. Printed per round:

* ``rss_mb``: the resident memory;
* ``alive``: AppState, TreadView, MechanicsView, Bokeh Documents, ServerSessions and
  Panel ``Callback.registry`` entries, and ``objects`` (all gc-tracked objects);
* ``grown``: the types that grew most since the first round.

A leak shows as counts that grow with every round. At the end glibc's
``malloc_trim(0)`` is called once, only to measure how much of the RSS is freed
memory the allocator still holds (fragmentation) rather than live objects; the app
does not call it. ``--chain TYPE`` prints a reference path from a module to an
instance of ``TYPE`` that is still alive (``bokeh.models.glyphs.Image``, ``AppState``):
how the two leaks in docs/performance.md were found. ``--tabs`` opens every tab
and sidebar card of each page (so that every view and form is built). ``--app``
and ``--pythonpath`` measure another checkout (a plain ``panel serve`` of its app).

    .venv/bin/python tests/benchmarks/bench_session_memory.py [--rounds 3] [--pages 4] [--tabs] [--chain AppState]
"""

import argparse
import asyncio
import collections
import ctypes
import gc
import os
import sys
import threading
import time
import types
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TRACKED = ("AppState", "TreadView", "MechanicsView", "Document", "ServerSession")


def _type_name(obj):
    module = type(obj).__dict__.get("__module__")
    return f"{module if isinstance(module, str) else ''}.{type(obj).__name__}"


def census():
    """Counts of every gc-tracked object by type (after a full collection)."""
    gc.collect()
    return collections.Counter(_type_name(obj) for obj in gc.get_objects())


def rss_mb():
    import psutil

    return psutil.Process().memory_info().rss / 2**20


def report(tag, first=None):
    from panel.links import Callback

    counts = census()
    by_name = collections.Counter()
    for name, n in counts.items():
        by_name[name.rsplit(".", 1)[-1]] += n
    alive = {name: by_name[name] for name in TRACKED} | {"Callback.registry": len(Callback.registry)}
    print(f"[{tag}] rss_mb {rss_mb():.0f} objects {sum(counts.values())} alive {alive}", flush=True)
    if first is not None:
        print("   grown:", (counts - first).most_common(12), flush=True)
    return counts


def chain(type_name):
    """A reference path from sys.modules (or a thread's frame) to a live instance of ``type_name``."""
    gc.collect()
    me = sys._getframe()
    parent, queue, found = {}, [], []
    for label, root in [("sys.modules", sys.modules)] + [
            (f"frame of thread {tid}", frame) for tid, frame in sys._current_frames().items() if frame is not me]:
        parent[id(root)] = (None, label)
        queue.append(root)
    head = 0
    while head < len(queue):
        obj = queue[head]
        head += 1
        for ref in gc.get_referents(obj):
            if id(ref) in parent or isinstance(ref, (int, float, str, bytes)):
                continue
            parent[id(ref)] = (obj, None)
            queue.append(ref)
            name = _type_name(ref)
            if name == type_name or name.rsplit(".", 1)[-1] == type_name:
                found.append(ref)
    print(f"{len(found)} instances of {type_name} reachable from modules and threads", flush=True)
    for target in found[-2:]:  # the last found are the furthest from the roots: the likely leaked ones
        path, obj, child = [], target, None
        while obj is not None:
            text = type(obj).__name__
            if isinstance(obj, dict):
                keys = [k for k, v in obj.items() if v is child][:1]
                text += f" [{keys[0]!r}]" if keys else ""
            elif isinstance(obj, (types.FunctionType, type)):
                text += f" {obj.__qualname__}"
            elif isinstance(obj, types.ModuleType):
                text += f" {obj.__name__}"
            path.append(text[:160])
            up, label = parent[id(obj)]
            if label:
                path.append(label)
            child, obj = obj, up
        print("  " + "\n  <- ".join(path), flush=True)


async def visit_everything(page):
    """Show every tab and open every sidebar card (each view and form is built)."""
    for name in ("Footprint", "Histories", "Spectra", "Tread dynamics", "Tread mechanics", "Report"):
        await page.locator(".bk-tab").filter(has_text=name).first.click()
        await page.wait_for_timeout(1500)
    for title in ("Footprint", "Road"):
        await page.locator(".card-header").filter(has_text=title).first.click()
        await page.wait_for_timeout(800)
    headers = page.locator(".card-header").filter(has_text="Advanced")
    for k in range(await headers.count()):
        await headers.nth(k).click()
        await page.wait_for_timeout(500)


def drive(port, args, done):
    sys.path.insert(0, str(ROOT / "tests" / "benchmarks"))
    from bench_sessions import ARGS, CHROMIUM, page_time

    url = f"http://127.0.0.1:{port}/app"
    while True:
        try:
            urllib.request.urlopen(f"http://127.0.0.1:{port}/liveness", timeout=5).close()
            break
        except OSError:
            time.sleep(0.5)

    async def run():
        from playwright.async_api import async_playwright

        async with async_playwright() as p:
            browser = await p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            _, context = await page_time(browser, url)  # the first page: caches and imports
            if args.tabs:
                await visit_everything(context.pages[0])
            await context.close()
            await asyncio.sleep(args.wait)
            first = report("after the first page")
            for round_ in range(args.rounds):
                for _ in range(args.pages):
                    _, context = await page_time(browser, url)
                    if args.tabs:
                        await visit_everything(context.pages[0])
                    await context.close()
                await asyncio.sleep(args.wait)  # the sessions end
                report(f"after {(round_ + 1) * args.pages} more pages", first)
            await browser.close()

    try:
        asyncio.run(run())
        if args.chain:
            chain(args.chain)
        before = rss_mb()
        ctypes.CDLL("libc.so.6").malloc_trim(0)  # measurement only: the app does not call it
        print(f"malloc_trim(0): rss_mb {before:.0f} -> {rss_mb():.0f}", flush=True)
    except BaseException:
        import traceback

        traceback.print_exc()
    finally:
        done.set()
        os._exit(0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--pages", type=int, default=4, help="pages opened and closed per round")
    parser.add_argument("--tabs", action="store_true", help="show every tab and open every card of each page")
    parser.add_argument("--wait", type=float, default=40.0,
                        help="seconds after a round for its sessions to end (Bokeh's default lifetime: 15-32 s)")
    parser.add_argument("--chain", help="print a reference path to a live instance of this type at the end")
    parser.add_argument("--app", help="serve this app with a plain `panel serve` (another checkout)")
    parser.add_argument("--pythonpath", help="import path of that checkout")
    args = parser.parse_args()
    if args.pythonpath:
        sys.path.insert(0, args.pythonpath)
    else:
        sys.path.insert(0, str(ROOT))
    from bench_sessions import free_port  # noqa: E402 - tests/benchmarks is this script's directory

    port = free_port()
    if args.app:
        command = ["panel", "serve", args.app, "--address", "127.0.0.1", "--port", str(port),
                   "--allow-websocket-origin", f"127.0.0.1:{port}"]
    else:
        from core.cli.serve import serve_command

        command = serve_command(port, show=False)
        command = ["panel", *command[command.index("serve"):]]
    print(" ".join(command), flush=True)
    threading.Thread(target=drive, args=(port, args, threading.Event()), daemon=True).start()
    from panel.command import main as panel_main

    sys.argv = [*command, "--liveness"]
    panel_main()


if __name__ == "__main__":  # a spawned FE solve imports this module again: it must do nothing then
    main()
