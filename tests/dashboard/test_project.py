"""Project files: the app saves its design as ``.treadex.json`` and loads one whole or not at all; the CLI reads
them."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from core.design import FORMAT, Design
from core.errors import TreadexError
from dashboard.offline import remaining_cdn_links
from dashboard.state import AppState

V1_PROJECTS = Path(__file__).resolve().parents[1] / "core" / "data"


@pytest.fixture(scope="module")
def designed():
    state = AppState()
    with state.hold():
        state.operating.speed = 100.0
        state.road.param.update(kind="aggregate", seed=5)
        state.footprint.cop_shift = 0.02
    state.set_region_ratio(1, 0.5)
    return state


def test_project_is_pure_json_of_the_design_in_si(designed):
    data = json.loads(designed.project_json())
    assert data["format"] == FORMAT and data["version"] == 2
    assert data["operating"]["speed"] == pytest.approx(100 / 3.6)
    assert data["road"]["kind"] == "aggregate" and data["road"]["seed"] == 5
    assert "pattern" not in data["tread"] and "width" not in data["tread"]  # defaults: the library's, its own size
    assert data["tread"]["annotations"][-1]["rib_height_ratio"] == 0.5
    assert Design.from_json(designed.project_json()) == designed.design


def test_loading_a_project_restores_the_design_exactly(designed):
    fresh = AppState()
    assert fresh.open_project("d.treadex.json", designed.project_json().encode("utf-8"))
    assert fresh.design == designed.design
    assert fresh.operating.speed == pytest.approx(100.0) and fresh.road.kind == "aggregate"  # the widgets follow
    assert fresh.tread_result.pattern.t_mean == designed.tread_result.pattern.t_mean
    assert fresh.run.dominant_frequency() == designed.run.dominant_frequency()


def test_an_uploaded_image_travels_inside_the_project(tmp_path):
    import io

    import imageio.v3 as iio
    import numpy as np

    image = np.full((120, 640), 255, np.uint8)
    image[:, 100:140] = 0
    buffer = io.BytesIO()
    iio.imwrite(buffer, image, extension=".png")
    state = AppState()
    assert state.upload_tread_image("own.png", buffer.getvalue())
    fresh = AppState()
    assert fresh.open_project("own.treadex.json", state.project_json().encode())
    assert fresh.design.tread.image.data == buffer.getvalue() and fresh.tread.source == "image"
    assert fresh.tread_result.pattern.t_mean == state.tread_result.pattern.t_mean


def test_a_version_1_project_of_the_earlier_app_loads():
    state = AppState()
    path = V1_PROJECTS / "v1-sine.treadex.json"
    assert state.open_project(path.name, path.read_bytes()), state.last_error
    assert state.design.road.kind == "sine" and state.road.kind == "sine"
    assert state.design.operating.load == 4500.0 and state.operating.load == 4500.0
    assert state.design.analysis.probes == ((10, 20),)


@pytest.mark.parametrize(
    "text, message",
    [
        (b"{not json", "p.json: not a valid JSON project file"),
        (b'{"format": "other"}', "p.json: not a treadex project"),
        (b'{"format": "treadex-project", "version": 99}', "p.json: unsupported project version 99"),
        (b'{"format": "treadex-project", "version": 2, "road": {"seed": -1}}',
         "p.json: road.seed: must lie in [0, 9.0072e+15], got -1"),
        (b'{"format": "treadex-project", "version": 2, "road": {"warp": 9}}', "p.json: road: unknown setting 'warp'"),
        (b'{"format": "treadex-project", "version": 1, "annotations": [{"at_mm": [1, 2], "rib_height_ratio": 3}]}',
         "rib_height_ratio: must lie in [0, 1]"),
        (b'{"format": "treadex-project", "version": 2, "road": {"kind": "file", "file": '
         b'{"filename": "r.npy", "base64": "@@@"}}}', "p.json: road.file: base64 content is corrupt"),
        (b"\xff\xfe not text", "p.json: not UTF-8 text"),
    ],
)
def test_a_bad_project_file_is_refused_in_one_line_and_nothing_is_applied(text, message):
    messages = []
    state = AppState(notify=messages.append)
    design, revision = state.design, state.revision
    assert state.open_project("p.json", text) is False
    assert len(messages) == 1 and message in messages[0] and "\n" not in messages[0]
    assert state.design is design and state.revision == revision
    with pytest.raises(TreadexError):  # the core's own verdict on the same text
        Design.from_json(text, source="p.json")


def test_a_project_with_an_impossible_design_keeps_the_previous_design():
    state = AppState()
    design = state.design
    project = design.replace("footprint.width", 0.5).to_json()  # a valid design the tread cannot carry
    assert not state.open_project("wide.treadex.json", project.encode())
    assert state.last_error == "wide.treadex.json: footprint.width: 500 mm is wider than the tread (160 mm)"
    assert state.design is design and state.footprint.width == 140.0


def _treadex(*args, cwd):
    return subprocess.run([sys.executable, "-m", "core", *args], capture_output=True, text=True, cwd=cwd, timeout=600)


def test_report_command_from_a_project_saved_by_the_app_writes_a_self_contained_file(designed, tmp_path):
    project = tmp_path / "d.treadex.json"
    project.write_text(designed.project_json(), encoding="utf-8")
    out = tmp_path / "report.html"
    done = _treadex("report", "--project", str(project), "--out", str(out), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    text = out.read_text(encoding="utf-8")
    assert remaining_cdn_links(text) == [] and "Validation notes" in text
    assert f"design key {designed.design.key}" in done.stdout  # the app's design, so the app's numbers
    assert f"{designed.run.dominant_frequency('leading'):.6g} Hz" in done.stdout


def test_report_command_bad_input_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.treadex.json"
    bad.write_text('{"format": "nope"}')
    done = _treadex("report", "--project", str(bad), "--out", str(tmp_path / "r.html"), cwd=tmp_path)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
    assert "not a treadex project" in done.stderr
    done = _treadex("report", "summer-4rib", "--load-n", "4000", "--out", str(tmp_path / "r.html"), cwd=tmp_path)
    assert done.returncode == 2 and "speed" in done.stderr


def test_serve_command_listens_on_localhost_only():
    from core.cli.serve import serve_command

    command = serve_command(5010, show=False)
    assert command[command.index("--address") + 1] == "127.0.0.1"
    assert command[command.index("--port") + 1] == "5010" and "--show" not in command
    with pytest.raises(TreadexError, match="port"):
        serve_command(0)
