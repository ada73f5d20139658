"""The app inline in a real JupyterLab: app.ipynb run in headless chromium.

The test serves JupyterLab itself (127.0.0.1, a free port, no token, this worktree first
on the kernel's PYTHONPATH, a temporary Jupyter configuration) and stops it by its PID.
It runs docs/notebooks/app.ipynb cell by cell through JupyterLab's own commands and
checks three things: the app's plots are drawn inside the notebook; a widget change
redraws them; the next cell sees the changed design.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from .conftest import PLOT_FRAME_JS, _free_port

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab on 127.0.0.1 over a copy of app.ipynb: its URL (the server is stopped by its PID after)."""
    root = tmp_path_factory.mktemp("lab")
    home = tmp_path_factory.mktemp("lab-home")
    shutil.copy(ROOT / "docs" / "notebooks" / "app.ipynb", root / "app.ipynb")
    port = _free_port()
    log_path = home / "lab.log"
    log = open(log_path, "w")  # noqa: SIM115 - closed below
    environment = {**os.environ, "PYTHONPATH": str(ROOT), "JUPYTER_CONFIG_DIR": str(home / "config"),
                   "JUPYTER_RUNTIME_DIR": str(home / "runtime"), "JUPYTER_PLATFORM_DIRS": "1",
                   "HOME": str(home)}
    process = subprocess.Popen(
        [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip", "127.0.0.1", "--port", str(port),
         "--ServerApp.port_retries=0", "--IdentityProvider.token=", "--ServerApp.password=", "--allow-root",
         f"--ServerApp.root_dir={root}", "--LabApp.expose_app_in_browser=True",
         "--LabApp.news_url=None", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate"],
        cwd=root, stdout=log, stderr=subprocess.STDOUT, env=environment)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 120
    while True:
        try:
            with urllib.request.urlopen(f"{url}/api/status", timeout=5) as answer:
                if answer.status == 200:
                    break
        except OSError:
            pass
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            process.wait()
            log.close()
            raise RuntimeError(f"jupyter lab did not start: {log_path.read_text()}")
        time.sleep(0.5)
    yield url, root
    process.terminate()
    try:
        process.wait(timeout=20)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
    log.close()


#: True once the current notebook's kernel is idle and no cell waits to run ("[*]").
IDLE_JS = """() => {
    const panel = window.jupyterapp && window.jupyterapp.shell.currentWidget;
    const kernel = panel && panel.sessionContext && panel.sessionContext.session
        && panel.sessionContext.session.kernel;
    const running = [...document.querySelectorAll('.jp-InputArea-prompt')].some(p => p.textContent.includes('*'));
    return Boolean(kernel) && kernel.status === 'idle' && !running;
}"""


def run_cell(page, index):
    """Run the notebook's cell ``index``, as Shift+Enter on it does, and wait until the kernel is idle again."""
    page.evaluate("""async (index) => {
        const notebook = window.jupyterapp.shell.currentWidget.content;
        notebook.activeCellIndex = index;
        await window.jupyterapp.commands.execute('notebook:run-cell');
    }""", index)
    page.wait_for_function(IDLE_JS, timeout=300_000, polling=500)


def frame(page, title):
    return page.evaluate(PLOT_FRAME_JS, title)


def test_the_app_runs_inline_redraws_on_an_edit_and_hands_its_design_on(page, lab):
    url, root = lab
    page.goto(f"{url}/lab/tree/app.ipynb", timeout=120_000)
    page.wait_for_function(IDLE_JS, timeout=180_000, polling=500)
    run_cell(page, 1)  # the app
    output = page.locator(".jp-OutputArea-output")
    status = output.locator(".treadex-status[data-peak]")
    status.wait_for(timeout=180_000)
    # the Tread tab's plots are drawn inside the notebook's output
    output.locator("canvas").first.wait_for(timeout=120_000)
    assert output.locator("canvas").count() >= 3

    output.locator(".bk-tab").filter(has_text="Spectra").first.click()
    page.wait_for_function(f"() => ({PLOT_FRAME_JS})('Amplitude spectrum of zone leading') !== null",
                           timeout=120_000, polling=500)
    before = frame(page, "Amplitude spectrum of zone leading")["x"][1]
    revision, peak = int(status.get_attribute("data-revision")), float(status.get_attribute("data-peak"))
    box = output.locator(".w-operating-speed input.bk-input").first
    box.fill("120")
    box.press("Tab")  # the box commits its value when it loses the focus (Enter is JupyterLab's)
    _wait_revision(page, status, revision)
    # the spectrum was drawn again for 120 km/h: the peak and the frequency axis (to Nyquist, V / 2dx) scale
    assert float(status.get_attribute("data-peak")) == pytest.approx(peak * 120 / 80, rel=0.05)
    page.wait_for_function(f"() => ({PLOT_FRAME_JS})('Amplitude spectrum of zone leading').x[1] > {before * 1.2}",
                           timeout=60_000, polling=200)
    after = frame(page, "Amplitude spectrum of zone leading")["x"][1]
    assert after == pytest.approx(before * 120 / 80, rel=0.05)

    run_cell(page, 3)  # the design in force, saved and rolled
    rolled = output.filter(has_text="Simulation").last
    rolled.wait_for(timeout=120_000)
    assert re.search(r"\bspeed\s+120\s+km/h", rolled.inner_text())  # the summary table, cells tab-separated
    saved = json.loads((root / "edited.treadex.json").read_text())
    assert saved["operating"]["speed"] == pytest.approx(120 / 3.6, rel=1e-9)


def _wait_revision(page, status, revision, timeout=120):
    deadline = time.monotonic() + timeout
    while int(status.get_attribute("data-revision")) <= revision:
        assert time.monotonic() < deadline, f"no update past revision {revision}"
        page.wait_for_timeout(200)
