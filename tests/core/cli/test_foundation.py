"""The real ``treadex pressures`` and ``treadex wave-speed`` commands."""

import json
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from core import units
from patterns import data_path

TABLE1 = str(data_path("paper_table1.csv"))


def treadex(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "core", *map(str, args)],
        capture_output=True, text=True, cwd=cwd, timeout=120,
    )


def test_console_script_is_installed():
    exe = shutil.which("treadex") or str(__import__("pathlib").Path(sys.executable).with_name("treadex"))
    done = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0
    assert "pressures" in done.stdout and "wave-speed" in done.stdout


def test_pressures_json_us_reproduces_eq8():
    done = treadex("pressures", TABLE1, "--load", 75, "--area", 0.125, "--units", "us", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["units"] == "us"
    assert out["p_avg"] == pytest.approx(528 / 12.56, rel=1e-12)
    assert len(out["pressure"]) == len(out["force"]) == 12
    np.testing.assert_allclose(np.array(out["force"]), np.array(out["pressure"]) * 0.125, rtol=1e-12)
    assert sum(out["force"]) == pytest.approx(75.0, rel=1e-12)
    assert out["equilibrium_error"] < 1e-12


def test_pressures_si_matches_us(tmp_path):
    table = pd.read_csv(TABLE1)
    table["R"] = units.psi_to_pa(table["R"].astype(float))
    table.columns = [c.lower() for c in table.columns]  # any case
    path = tmp_path / "table_si.csv"
    table.to_csv(path, index=False)
    load, area = units.lbf_to_n(75.0), units.in2_to_m2(0.125)
    done = treadex("pressures", path, "--load", repr(load), "--area", repr(area), "--units", "si", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert units.pa_to_psi(out["p_avg"]) == pytest.approx(528 / 12.56, rel=1e-9)
    assert sum(out["force"]) == pytest.approx(load, rel=1e-12)


def test_pressures_table_and_out_file(tmp_path):
    out_path = tmp_path / "P.csv"
    done = treadex("pressures", TABLE1, "--load", 75, "--area", 0.125, "--units", "us", "--out", out_path)
    assert done.returncode == 0, done.stderr
    assert "P_avg = 42.0382 psi" in done.stdout
    assert "sum(P*A) = 75 lbf (load 75 lbf, relative error < 1e-12)" in done.stdout  # round-off shown as its bound
    written = pd.read_csv(out_path)
    assert list(written.columns) == ["element", "R", "G", "T", "IT", "P [psi]", "force [lbf]"]
    assert written["P [psi]"].iloc[2] == pytest.approx(1.4 * 528 / 12.56 + 30, rel=1e-12)


def test_pressures_without_r_is_eq6(tmp_path):
    path = tmp_path / "g_t.csv"
    path.write_text("G,T\n1.0,1\n1.0,0.95\n")
    done = treadex("pressures", path, "--load", 100, "--area", 1e-4, "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["p_avg"] == pytest.approx(100 / 1e-4 / 1.95, rel=1e-12)


def test_wave_speed_paper_example_json():
    done = treadex(
        "wave-speed", "--modulus", 520, "--weight-density", 0.0415, "--units", "us",
        "--tread-height", 0.3, "--fmax", 2500, "--steps", 128, "--json",
    )
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["wave_speed"] == pytest.approx(2200, rel=0.001)  # in/s
    assert out["time_step"] == pytest.approx(1.25e-5, rel=1e-9)  # s in both systems
    assert out["nyquist"] == pytest.approx(40_000, rel=1e-9)
    assert out["frequency_resolution"] == pytest.approx(625, rel=1e-9)
    assert out["spectral_lines"] == 64
    assert out["natural_frequencies"][0] == pytest.approx(1833, abs=1)
    assert out["wavelength"] == pytest.approx(out["wave_speed"] / 2500, rel=1e-12)
    assert out["element_size"] == pytest.approx(out["wavelength"] / 16, rel=1e-12)


def test_wave_speed_si_with_mass_density():
    done = treadex("wave-speed", "--modulus", 3.6e6, "--density", 1150, "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["wave_speed"] == pytest.approx((3.6e6 / 1150) ** 0.5, rel=1e-12)
    assert out["natural_frequencies"] == []


def test_wave_speed_readable_output():
    done = treadex("wave-speed", "--modulus", 520, "--weight-density", 0.0415, "--units", "us", "--tread-height", 0.3)
    assert done.returncode == 0, done.stderr
    assert "2199.49 in/s" in done.stdout
    assert "0.0125 ms" in done.stdout
    assert "1832.9" in done.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["pressures", "missing.csv", "--load", 75, "--area", 0.125], "TABLE: file not found: missing.csv"),
        (["pressures", TABLE1, "--load", 0, "--area", 0.125], "argument --load: must be > 0, got 0"),
        (["pressures", TABLE1, "--load", 75, "--area", -1], "argument --area: must be > 0, got -1"),
        (["pressures", TABLE1, "--load", "heavy", "--area", 1], "argument --load: expected a number, got 'heavy'"),
        (["pressures", TABLE1, "--load", 75, "--area", 1, "--units", "cgs"], "argument --units: invalid choice"),
        (["wave-speed", "--modulus", -520, "--density", 1150], "argument --modulus: must be > 0, got -520"),
        (["wave-speed", "--modulus", 520], "one of the arguments --weight-density --density is required"),
        (["wave-speed", "--modulus", 520, "--density", 1, "--steps", 1], "steps: must be an integer >= 2, got 1"),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(args, message):
    done = treadex(*args)
    assert done.returncode == 2
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize(
    "csv, message",
    [
        ("G,T\n1,0.5\n1,1.5\n", "T: must lie in [0, 1], got 1.5 at element (1,)"),
        ("G,T,R,IT\n1,1,0,1\n1,1,0,0.5\n", "IT: must be 0 or 1, got 0.5"),
        ("G,T,R,IT\n1,1,-2,1\n", "R: must be >= 0, got -2.0"),
        ("G,T\n-1,1\n", "G: must be >= 0, got -1.0"),
        ("G,T\n1,\n", "line 2 has no value in column 'T' (an empty or missing cell)"),
        ("G,T\n1,0\n1,0\n", "sum(G*T): is 0, no load-bearing tread"),
        ("G,T,R,IT\n1,1,1e9,1\n", "P_avg: is"),
        ("G\n1\n", "TABLE: missing column 'T'"),
        ("G,T,R\n1,1,0\n", "column 'R' needs column 'IT'"),
        ("G,T\nx,1\n", "TABLE: column 'G' holds non-numbers"),
        ("", "TABLE: cannot read CSV"),
        ("G,T\n", "TABLE: no rows"),
    ],
)
def test_bad_tables_exit_2_with_one_line(tmp_path, csv, message):
    path = tmp_path / "bad.csv"
    path.write_text(csv)
    done = treadex("pressures", path, "--load", 75, "--area", 0.125, "--units", "us")
    assert done.returncode == 2, done.stdout
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize(
    "args, message",
    [
        (["wave-speed", "--modulus", "520", "--density", "1e-320", "--units", "us"],
         "gives an infinite wave speed"),
        (["wave-speed", "--modulus", "520", "--density", "1", "--tread-height", "1e-320"],
         "infinite natural frequencies"),
        (["wave-speed", "--modulus", "1e308", "--weight-density", "1e-308", "--units", "us"],
         "modulus: must be finite"),
        (["footprint", "--length-mm", "150", "--width-mm", "160", "--element-mm", "1e-4"],
         "elements need ≈ 384 TB (budget"),
        (["road", "--kind", "random", "--length-m", "1e9"], "road: "),
    ],
)
def test_extreme_values_exit_2_with_one_line(args, message):
    done = treadex(*args)
    assert done.returncode == 2, done.stdout
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


def test_a_relative_error_is_shown_as_its_bound_when_it_is_round_off():
    from core.roundoff import ROUND_OFF, relative_error_text

    assert relative_error_text(0.0) == relative_error_text(ROUND_OFF * 0.999) == "< 1e-12"
    assert relative_error_text(ROUND_OFF) == "1.00e-12"  # not below the bound: the digits mean something
    assert relative_error_text(3e-6, bound=1e-5) == "< 1e-05"
