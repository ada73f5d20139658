"""The real ``treadex roll`` command."""

import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from core.units import POUND_FORCE

BASE = ["roll", "summer-4rib", "--element-mm", "2", "--load-n", "4000", "--speed-kmh", "80"]


def treadex(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "core", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def test_roll_json_has_the_documented_keys():
    done = treadex(*BASE, "--road-kind", "smooth", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    for key in ("dt_s", "steps", "nyquist_hz", "frequency_resolution_hz", "rotation_frequency_hz", "pitch_count",
                "pitch_frequency_hz", "dominant_frequency_hz", "max_equilibrium_error", "tread_natural_frequency_hz",
                "design_key", "dominant_amplitude", "dominant_reason", "pitch_tone_frequency_hz",
                "pitch_tone_amplitude", "pitch_tone_reason"):
        assert key in out
    # the design's 140 x 140 mm patch, on the tread's element grid (about 2 mm)
    rows, cols = out["patch_shape"]
    assert cols == 70 and abs(rows * out["element_mm"][0] - 140) <= out["element_mm"][0]
    assert len(out["design_key"]) == 64 and out["dominant_reason"] is None
    assert out["dt_s"] == pytest.approx(out["element_mm"][0] * 1e-3 / (80 / 3.6), rel=1e-12)
    assert out["nyquist_hz"] == pytest.approx(0.5 / out["dt_s"], rel=1e-12)
    assert out["rotation_frequency_hz"] == pytest.approx(out["frequency_resolution_hz"], rel=1e-9)  # one revolution
    assert out["pitch_frequency_hz"] == pytest.approx(out["pitch_count"] * out["rotation_frequency_hz"], rel=1e-12)
    assert out["dominant_frequency_hz"] == pytest.approx(out["pitch_frequency_hz"], rel=1e-9)  # smooth road
    assert out["max_equilibrium_error"] < 1e-9
    assert out["tread_natural_frequency_hz"] == pytest.approx(1833, abs=1.5)
    # the default band of interest (the paper's 2,500 Hz) is not set: not checked against the quasi-static limit
    assert out["warnings"] == [] and done.stderr == ""


def test_roll_us_units_and_exports(tmp_path):
    done = treadex("roll", "block-tiebar", "--element-mm", "2", "--load-lbf", "900", "--speed-mph", "50",
                   "--units", "us",
                   "--road-kind", "aggregate", "--road-mpd-mm", "1.0", "--probe", "30,40", "--out", tmp_path / "run.nc",
                   "--force-field", tmp_path / "field.csv", "--window-ms", "0,1", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["force_unit"] == "lbf" and out["load"] == pytest.approx(900.0, rel=1e-12)
    histories = xr.open_dataset(tmp_path / "run.nc", engine="h5netcdf")
    np.testing.assert_allclose(histories["total_force"], 900 * POUND_FORCE, rtol=1e-9)  # files are SI
    assert histories.sizes["probe"] == 1 and histories.sizes["time"] == out["steps"]
    field = pd.read_csv(tmp_path / "field.csv")
    per_step = field.groupby("time_s")["force_n"].sum()
    np.testing.assert_allclose(per_step, 900 * POUND_FORCE, rtol=1e-9)
    assert len(per_step) == round(1e-3 / out["dt_s"])


def test_roll_from_saved_tread_and_csv_histories(tmp_path):
    assert treadex("tread", "slick", "--element-mm", "2", "--out", tmp_path / "slick.npz").returncode == 0
    done = treadex("roll", "--tread", tmp_path / "slick.npz", "--load-n", "3000", "--speed-kmh", "50",
                   "--road-kind", "smooth", "--revolutions", "0.5", "--out", tmp_path / "h.csv")
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(tmp_path / "h.csv")
    assert np.ptp(table["p_avg_pa"]) <= 1e-9 * table["p_avg_pa"].max()  # slick on a smooth road
    assert "at every step (max equilibrium error < 1e-12); the excitation is in its distribution" in done.stdout
    assert "no dominant line: the leading zone's force is constant over the run: its spectrum is flat" in done.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["--speed-kmh", "0"], "--speed-kmh: must lie in [0.1, 500] km/h, got 0 km/h"),
        (["--speed-kmh", "80", "--distance-m", "0.05"], "shorter than one patch passage"),
        (["--speed-kmh", "80", "--patch-width-mm", "400"], "footprint.width: 400 mm is wider than the tread (160 mm)"),
        (["--speed-kmh", "80", "--road-kind", "file", "--road-file", "short.npy", "--road-file-dx-mm", "2"],
         "road: 0.2 m long, shorter than the"),
        (["--speed-kmh", "80", "--road-kind", "random", "--road-mpd-mm", "3", "--stiffness", "5"], "P_avg: is"),
        (["--speed-kmh", "80", "--window-ms", "5,1", "--force-field", "f.nc"],
         "window-ms: 5,1 must lie inside the run"),
        (["--speed-kmh", "80", "--probe", "999,0"], "probe (999, 0): outside the patch"),
        (["--speed-kmh", "80", "--probe", "a,b"], "argument --probe: expected ROW,COL"),
        (["--speed-kmh", "80", "--window-ms", "nan,1", "--force-field", "f.npz"],
         "window-ms: START and STOP must be finite"),
        (["--speed-kmh", "80", "--out", "r.xyz"], "out: unknown format of 'r.xyz' (use .nc or .csv)"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, args, message):
    np.save(tmp_path / "short.npy", np.zeros((100, 100)))
    done = treadex("roll", "summer-4rib", "--element-mm", "2", "--load-n", "4000", *args, cwd=tmp_path)
    assert done.returncode == 2, done.stdout
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


def test_roll_restores_a_saved_design(tmp_path):
    from core.design import Design
    from core.simulation import simulate

    design = Design().replace({"tread.element_size": 2e-3, "road.kind": "sine", "operating.revolutions": 0.5,
                               "analysis.probes": ((5, 6),), "analysis.upper_frequency": 1500.0})
    design.save(tmp_path / "design.treadex.json")
    done = treadex("roll", "--project", tmp_path / "design.treadex.json", "--out", tmp_path / "run.nc", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    here = simulate(design)  # in this process: the same design gives the same numbers
    assert out["design_key"] == design.key and out["pattern"] == here.run.tread.name
    assert out["steps"] == here.kinematics.steps
    assert out["pitch_frequency_hz"] == here.run.pitch_frequency
    with xr.open_dataset(tmp_path / "run.nc", engine="h5netcdf") as data:
        expected = here.result.to_xarray()
        for name in expected.data_vars:
            assert np.array_equal(data[name].values, expected[name].values), name


def test_roll_without_load_or_project_is_refused():
    done = treadex("roll", "summer-4rib", "--speed-kmh", "80")
    assert done.returncode == 2
    assert done.stderr.strip() == "treadex roll: error: load: give --load-n or --load-lbf (or --project)"
