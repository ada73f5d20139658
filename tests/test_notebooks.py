"""The example notebooks (docs/notebooks/) run, cell by cell, in a kernel of this venv, and show what they say.

Each notebook is executed by nbclient in a kernel whose spec (installed into a temporary
Jupyter path) starts this interpreter with this worktree first on its path. Every code
cell's outputs are checked: no error, the MIME types a reader should see (a summary table
as HTML, a figure as HoloViews' output), and the numbers within tolerances.
"""

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "docs" / "notebooks"
KERNEL = "treadex-test"
#: What HoloViews (and Panel) give a figure in a notebook.
FIGURE = "application/vnd.holoviews_exec.v0+json"


@pytest.fixture(scope="module")
def kernel_path(tmp_path_factory):
    """A Jupyter path holding a kernel spec of this interpreter, with this worktree first on PYTHONPATH."""
    root = tmp_path_factory.mktemp("jupyter")
    spec = root / "kernels" / KERNEL
    spec.mkdir(parents=True)
    spec.joinpath("kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "treadex (test)", "language": "python", "env": {"PYTHONPATH": str(ROOT)}}))
    return root


@pytest.fixture(scope="module")
def execute(kernel_path, tmp_path_factory):
    """Execute a notebook (once a module) in a fresh directory; its cells with their outputs."""
    done = {}

    def run(name, source=None):
        if name not in done:
            notebook = source or nbformat.read(NOTEBOOKS / name, as_version=4)
            where = tmp_path_factory.mktemp(Path(name).stem)
            with pytest.MonkeyPatch.context() as patch:
                patch.setenv("JUPYTER_PATH", str(kernel_path))
                patch.setenv("JUPYTER_PLATFORM_DIRS", "1")
                client = nbclient.NotebookClient(notebook, timeout=600, kernel_name=KERNEL,
                                                 allow_errors=source is not None,
                                                 resources={"metadata": {"path": str(where)}})
                client.execute()
            done[name] = ([c for c in notebook.cells if c.cell_type == "code"], where)
        return done[name]

    return run


def outputs(cell):
    """The cell's outputs that show something (a figure's comm set-up is an empty display)."""
    return [o for o in cell.outputs if o.output_type not in ("display_data",) or o.get("data")]


def mime(cell):
    """Every MIME type the cell shows (a stream as ``stream:name``)."""
    found = set()
    for output in outputs(cell):
        found |= set(output.get("data", {})) or {f"{output.output_type}:{output.get('name', '')}"}
    return found


def text(cell):
    """The cell's last plain-text result."""
    results = [o for o in cell.outputs if o.output_type == "execute_result"]
    return results[-1]["data"]["text/plain"]


def rows(summary):
    """{name: value text} of a summary's text repr (core.rich)."""
    return {m.group(1): m.group(2) for m in re.finditer(r"^  (\S.*?)\s{2,}(\S.*)$", summary, re.M)}


def assert_clean(cells):
    """No cell raised, and nothing was written to stderr."""
    for cell in cells:
        for output in cell.outputs:
            assert output.output_type != "error", f"{cell.source!r}: {output.get('ename')}: {output.get('evalue')}"
            assert not (output.output_type == "stream" and output.name == "stderr"), (cell.source, output.text)


def test_the_notebooks_are_committed_with_their_outputs_cleared():
    names = sorted(p.name for p in NOTEBOOKS.glob("*.ipynb"))
    assert names == ["app.ipynb", "pitch.ipynb", "quickstart.ipynb", "study.ipynb"]
    for name in names:
        notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
        nbformat.validate(notebook)
        for cell in notebook.cells:
            assert cell.cell_type != "code" or (cell.outputs == [] and cell.execution_count is None), name


def test_quickstart(execute):
    cells, _ = execute("quickstart.ipynb")
    assert_clean(cells)
    assert "summer-4rib" in ast.literal_eval(text(cells[0]))
    for cell in cells[1:4]:  # the design, the simulation and the tread as tables
        assert {"text/html", "text/plain"} <= mime(cell)
        assert "treadex-summary" in next(o for o in cell.outputs if o.output_type == "execute_result")["data"][
            "text/html"]
    assert "data:image/png;base64," in cells[3].outputs[-1]["data"]["text/html"]  # a small image of T
    simulation = rows(text(cells[2]))
    assert simulation["steps"] == "496" and simulation["mean total force"] == "4000 N"
    for cell in cells[4:9] + cells[10:]:
        assert FIGURE in mime(cell), cell.source
    # the speed comparison: the pitch frequency scales with the speed (same tread), and the tone is on it
    table = [line.split() for line in text(cells[9]).splitlines()[1:]]
    (_, _, slow, pitch_slow, tone_slow), (_, _, fast, pitch_fast, tone_fast) = table
    assert float(slow) == pytest.approx(60.0, rel=1e-9) and float(fast) == pytest.approx(100.0, rel=1e-9)
    assert float(pitch_fast) / float(pitch_slow) == pytest.approx(100 / 60, rel=1e-6)
    assert float(pitch_slow) == pytest.approx(float(simulation["pitch frequency"].split()[0]), rel=1e-3)
    assert float(tone_slow) == pytest.approx(float(pitch_slow), rel=0.02)
    assert float(tone_fast) == pytest.approx(float(pitch_fast), rel=0.02)


def test_study(execute):
    cells, _ = execute("study.ipynb")
    assert_clean(cells)
    assert "<xarray.Dataset>" in text(cells[1])
    summary = rows(text(cells[2]))
    assert summary["axes"] == "operating.speed_kmh (3) × road.seed (2)"
    assert summary["points ok"] == "6 of 6" and summary["workers"] == "2"
    assert FIGURE in mime(cells[3])
    table = text(cells[4]).splitlines()
    assert table[0].split()[0] == "band" and [float(v) for v in table[0].split()[1:]] == [
        250.0, 315.0, 400.0, 500.0, 630.0, 800.0, 1000.0]
    levels = [[float(v) for v in line.split()[1:]] for line in table[2:]]
    assert [line.split()[0] for line in table[2:]] == ["60.0", "90.0", "120.0"]
    assert all(len(row) == 7 and all(-40 < v < 80 for v in row) for row in levels)  # dB re 1 N of a 4 kN load


def test_pitch(execute):
    cells, _ = execute("pitch.ipynb")
    assert_clean(cells)
    library, before = ast.literal_eval(text(cells[1]))
    optimised, after = ast.literal_eval(text(cells[2]))
    assert sorted(optimised) == sorted(library) and optimised != library  # the same pitch counts, reordered
    assert after < before
    summary = text(cells[3]).splitlines()
    tonal = [float(v) for v in next(line for line in summary if line.startswith("tonal_peak")).split()[1:]]
    assert tonal == pytest.approx([before, after], abs=1e-4)
    assert FIGURE in mime(cells[4])


def test_app(execute):
    cells, where = execute("app.ipynb")
    assert_clean(cells)
    assert FIGURE in mime(cells[0]) and "Designer(" in text(cells[0])  # the whole app, as a Panel object
    saved = json.loads((where / "edited.treadex.json").read_text())
    assert saved["format"] == "treadex-project"
    rolled = rows(text(cells[1]))
    from core.design import Design

    assert Design.from_dict(saved).key.startswith(rolled["design key"])
    assert FIGURE in mime(cells[2]) and FIGURE in mime(cells[3])


def test_bad_input_raises_the_clis_one_line_message(execute, tmp_path):
    from core.design import Design

    Design().save(tmp_path / "d.treadex.json")
    cli = subprocess.run([sys.executable, "-m", "core", "roll", "--project", str(tmp_path / "d.treadex.json"),
                          "--set", "footprint.width=0.17"], capture_output=True, text=True, cwd=tmp_path,
                         env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}, timeout=300)
    assert cli.returncode == 2 and "Traceback" not in cli.stderr
    message = cli.stderr.strip().splitlines()[-1].split(": error: ", 1)[1]
    notebook = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("import dashboard\nfrom core import Design, simulate\n"
                                  "bad = Design().replace('footprint.width', 0.17)"),
        nbformat.v4.new_code_cell("simulate(bad)"),
        nbformat.v4.new_code_cell("dashboard.designer(bad)"),
        nbformat.v4.new_code_cell("dashboard.designer().edit('footprint.width', 0.17)")])
    cells, _ = execute("bad input", notebook)
    assert [o.output_type for o in cells[0].outputs] == []
    for cell in cells[1:]:
        (error,) = [o for o in cell.outputs if o.output_type == "error"]
        assert (error.ename, error.evalue) == ("TreadexError", message), cell.source
    for cell in cells[1:3]:  # refused before any widget exists (the edit's cell shows Panel's notification area)
        assert FIGURE not in mime(cell)
