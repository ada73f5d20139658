"""``treadex sweep``: the JSON figures the issue names, the dataset written, resume, the refusals."""

import json
import warnings

import numpy as np
import pytest

from core.design import Design
from core.sweep import read_dataset, run_sweep
from core.units import KMH

from .in_process import run

COARSE = ("summer-4rib", "--element-mm", "2", "--load-n", "4000")


def test_a_speed_sweep_without_a_speed_option_prints_the_named_figures(tmp_path):
    out = tmp_path / "speed.nc"
    status, text, err = run("sweep", *COARSE, "--vary", "operating.speed_kmh=40:120:3", "--spectra",
                            "--out", out, "--json")
    assert status == 0, err
    report = json.loads(text)
    assert {"points", "dims", "failed", "workers", "wall_s"} <= set(report)
    assert report["points"] == 3 and report["dims"] == {"operating.speed_kmh": 3} and report["failed"] == 0
    assert report["workers"] == 1 and report["wall_s"] > 0  # one roll group: in this process
    ds = read_dataset(out)
    assert ds["operating.speed_kmh"].values.tolist() == [40.0, 80.0, 120.0] and "amplitude" in ds
    design = Design().replace({"tread.element_size": 2e-3, "operating.load": 4000.0})
    assert ds.attrs["base_design_key"] == design.key  # the swept speed needed no --speed-kmh
    direct = run_sweep(design, ["operating.speed_kmh=40:120:3"], workers=1, spectra=True)
    np.testing.assert_array_equal(ds.dominant_frequency.values, direct.dominant_frequency.values)


def test_the_text_output_tables_the_points():
    status, text, _ = run("sweep", *COARSE, "--speed-kmh", "80", "--vary", "road.seed=1,2", "--vary",
                          "operating.load_n=3000,5000", "--no-progress")
    assert status == 0
    assert text.startswith("swept 4 points (road.seed 2 x operating.load_n 2) on 1 worker(s)") or \
        text.startswith("swept 4 points (road.seed 2 x operating.load_n 2) on 2 worker(s)")
    assert "dominant [Hz]" in text and text.count("\n") >= 7


def test_zipped_axes_and_failures_are_reported(tmp_path):
    status, text, err = run("sweep", *COARSE, "--speed-kmh", "80", "--vary", "road.seed=1,2", "--vary",
                            "operating.load_n=0.5,4000", "--zip", "--workers", "1", "--json")
    assert status == 0
    report = json.loads(text)
    assert report["dims"] == {"point": 2} and report["failed"] == 1
    assert report["failures"] == ["failed: road.seed=1, operating.load_n=0.5: operating.load: must lie in "
                                  "[1, 1e+06] N, got 0.5 N"]


def test_resume_runs_only_the_unfinished_points(tmp_path):
    out = tmp_path / "seeds.zarr"
    argv = ("sweep", *COARSE, "--speed-kmh", "80", "--vary", "road.seed=1:3:3", "--workers", "1", "--out", out)
    assert run(*argv)[0] == 0
    status, text, _ = run(*argv, "--resume", "--json")
    assert status == 0 and json.loads(text)["points"] == 3 and json.loads(text)["resumed"] == 3
    assert read_dataset(out).status.values.tolist() == ["ok"] * 3


@pytest.mark.parametrize("extra, message", [
    (("--vary", "road.colour=1"), "road.colour: unknown setting of road"),
    (("--vary", "road.seed=1:2"), "road.seed: expected A:B:K"),
    (("--vary", "road.seed=1", "--resume"), "resume: needs --out"),
    (("--vary", "road.seed=1", "--out", "s.csv"), "out: unknown format of 's.csv'"),
    (("--vary", "road.seed=1", "--metrics-typo"), "unrecognized arguments"),
    (("--vary", "road.seed=1", "--workers", "0"), "must lie in 1..256"),
])
def test_bad_input_exits_2_with_one_line(extra, message):
    status, text, err = run("sweep", *COARSE, "--speed-kmh", "80", *extra)
    assert status == 2 and message in err and err.count("\n") == 1 and "Traceback" not in err


def test_vary_is_required():
    status, _, err = run("sweep", *COARSE, "--speed-kmh", "80")
    assert status == 2 and "--vary" in err


def test_the_swept_speed_is_si_in_the_designs():
    ds = run_sweep(Design().replace({"tread.element_size": 2e-3}), ["operating.speed_kmh=72"], workers=1,
                   bands=False, metrics=["rotation_frequency"])
    s_design = Design().replace({"tread.element_size": 2e-3, "operating.speed": 72 * KMH})
    from core.simulation import simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        expected = simulate(s_design).kinematics.rotation_frequency
    assert float(ds.rotation_frequency[0]) == expected
