"""``treadex response fit`` and ``fit-frf``: the fitted design, its use by ``treadex response``, and bad input's
one-line refusals (exit 2)."""

import json

import numpy as np
import pytest

from core import Design
from core.response.belt import Belt
from core.response.calibration import fit_design, read_modes, synthetic_mobility, synthetic_modes
from core.response.calibration.synthetic import mobility_csv, modes_csv

from .in_process import run

# the default design's tread band: R = circumference / 2π, b = the tread width
TRUTH = Belt(radius=1.985172397803390 / (2 * np.pi), width=0.16, mass_per_area=10.0, bending_x=7.0, bending_y=1.5,
             bending_xy=0.8, tension_x=3.5e4, tension_y=6.0e3, foundation=1.3e6, loss_factor=0.08)
MASS_KG = 10.0 * TRUTH.circumference * TRUTH.width


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fit")
    (folder / "modes.csv").write_text(modes_csv(synthetic_modes(TRUTH, noise=1e-3, seed=1)))
    (folder / "ring.csv").write_text(modes_csv(synthetic_modes(
        Belt(model="ring", radius=TRUTH.radius, width=0.16, mass_per_area=10.0, foundation=4e6), noise=1e-3)))
    (folder / "frf.csv").write_text(mobility_csv(synthetic_mobility(TRUTH, np.geomspace(50, 1250, 120), noise=0.01)))
    return folder


def fit_json(*argv):
    status, out, err = run("response", *argv, "--json")
    assert status == 0, err
    return json.loads(out)


def test_fit_writes_the_design_that_treadex_response_uses(files, tmp_path):
    out = fit_json("fit", files / "modes.csv", "--belt-mass-kg", MASS_KG, "--out", tmp_path / "fitted.treadex.json")
    assert out["written"] == str(tmp_path / "fitted.treadex.json")
    for name, p in out["parameters"].items():
        assert p["value"] == pytest.approx(getattr(TRUTH, name), rel=0.05), name
    script = fit_design(Design(), modes=read_modes(files / "modes.csv"), belt_mass=MASS_KG)
    assert out["parameters"]["bending_x"]["value"] == pytest.approx(script.belt.bending_x, rel=1e-12)
    assert out["fixed"]["mass_per_area"] == pytest.approx(10.0, rel=1e-12)
    design = Design.load(tmp_path / "fitted.treadex.json")
    assert design.belt.bending_y == pytest.approx(out["parameters"]["bending_y"]["value"], rel=1e-15)
    status, text, err = run("response", "--project", tmp_path / "fitted.treadex.json", "--element-mm", "4",
                            "--load-n", "4000", "--speed-kmh", "80", "--fmax", "1500", "--json")
    assert status == 0, err
    used = json.loads(text)["parameters"]
    assert used["tension_y_n_m"] == pytest.approx(out["parameters"]["tension_y"]["value"], rel=1e-15)
    assert used["mass_per_area_kg_m2"] == pytest.approx(10.0, rel=1e-12)
    assert design.belt.calibration == out["description"] and out["description"].startswith("modes.csv (RMS error ")
    status, text, err = run("response", "--project", tmp_path / "fitted.treadex.json", "--element-mm", "4",
                            "--load-n", "4000", "--speed-kmh", "80", "--fmax", "1500")
    assert status == 0 and f"belt fitted to {out['description']}\n" in text


def test_fit_prints_the_parameters_and_the_errors(files):
    status, out, err = run("response", "fit", files / "modes.csv", "--mass-per-area-kg-m2", "10")
    assert status == 0, err
    assert out.startswith("plate belt fitted to modes.csv: 164 modes, RMS relative error")
    assert "  T_y " in out and "held: m'' 10 kg/m²" in out and "largest errors:" in out


def test_the_ring_and_fixed_and_free_parameters(files):
    out = fit_json("fit", files / "ring.csv", "--belt", "ring", "--mass-per-area-kg-m2", "10",
                   "--fix", "bending_x=5", "--free", "tension_x", "foundation")
    assert out["model"] == "ring" and list(out["parameters"]) == ["tension_x", "foundation"]
    assert out["fixed"] == {"bending_x": 5.0, "mass_per_area": 10.0}
    assert out["parameters"]["foundation"]["value"] == pytest.approx(4e6, rel=0.05)


def test_fit_frf_fits_the_mass_and_jointly_with_modes(files):
    out = fit_json("fit-frf", files / "frf.csv", "--at-mm", "0")
    assert out["parameters"]["mass_per_area"]["value"] == pytest.approx(10.0, rel=0.05)
    assert all(abs(b["measured_db"] - b["fitted_db"]) < 1 for b in out["mobility"]["bands"])
    joint = fit_json("fit-frf", files / "frf.csv", "--modes", files / "modes.csv")
    assert joint["sources"] == ["modes.csv", "frf.csv"] and len(joint["modes"]) == 164
    for name, p in joint["parameters"].items():
        assert p["value"] == pytest.approx(getattr(TRUTH, name), rel=0.05), name


def test_response_without_an_action_is_the_response_as_before():
    status, out, err = run("response", "summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80",
                           "--fmax", "1500", "--json")
    assert status == 0, err
    assert json.loads(out)["pattern"] == "summer-4rib"


BAD_FILES = {
    "unit": ("n,m,frequency\n0,1,91\n", "column 'frequency' has no unit"),
    "duplicate": ("n,m,frequency_hz\n0,1,91\n0,1,92\n1,1,95\n", "mode (n, m) = (0, 1) is given twice"),
    "negative": ("n,m,frequency_hz\n0,1,-91\n", "frequency of row 1 must be a positive number"),
    "nan": ("n,m,frequency_hz\n0,1,NaN\n", "got nan Hz"),
    "mixed": ("n,m,frequency_hz,frequency_khz\n0,1,91,0.091\n", "(mixed units?)"),
    "few": ("n,m,frequency_hz\n0,1,91\n1,1,95\n0,2,150\n", "3 modes for 6 free parameters"),
    "single-order": ("".join(["n,m,frequency_hz\n"] + [f"{n},1,{90 + n * n}\n" for n in range(12)]),
                     "bending_y, tension_y and foundation cannot be told apart: the modes all have m = 1"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_modal_input_exits_2_with_one_line(tmp_path, case):
    text, message = BAD_FILES[case]
    (tmp_path / "modes.csv").write_text(text)
    status, out, err = run("response", "fit", tmp_path / "modes.csv", "--belt-mass-kg", "5")
    assert status == 2 and out == ""
    assert err.startswith("treadex response: error: ") and message in err and err.count("\n") == 1


def test_bad_mobility_and_options_exit_2_with_one_line(tmp_path, files):
    (tmp_path / "frf.csv").write_text("frequency_hz,mobility_real_m_s_n,mobility_imag_m_s_n\n100,1e-3,0\n100,1e-3,0\n")
    cases = [
        (("fit-frf", tmp_path / "frf.csv"), "the frequency column must increase; row 2 gives 100.0 Hz after 100.0"),
        (("fit", files / "modes.csv"), "mass_per_area is free"),
        (("fit-frf", files / "frf.csv", "--at-mm", "nan"), "must lie inside the belt (|y| < 80 mm), got nan mm"),
        (("fit-frf", files / "frf.csv", "--at-mm", "90"), "must lie inside the belt (|y| < 80 mm), got 90 mm"),
        (("fit-frf", files / "frf.csv", "--mobility-cutoff-hz", "1e300"), "at most 100000 Hz, got 1e+300 Hz"),
        (("fit", files / "modes.csv", "--belt-mass-kg", "5", "--fix", "foundation"), "--fix: expected NAME=VALUE"),
        (("fit", files / "modes.csv", "--belt-mass-kg", "5", "--free", "rigidity"), "'rigidity' is not a fittable"),
        (("fit", files / "modes.csv", "--belt", "ring", "--belt-mass-kg", "5"),
         "has m = 1; the ring's modes have m = 0"),
    ]
    for argv, message in cases:
        status, out, err = run("response", *argv)
        assert status == 2 and message in err and err.count("\n") == 1, (argv, err)


def test_a_diverging_fit_exits_2_saying_what_was_tried(tmp_path):
    data = synthetic_modes(TRUTH, max_n=20, max_m=3)
    shuffled = np.random.default_rng(0).permutation(data.frequency)
    rows = "".join(f"{int(n)},{int(m)},{f:.4f}\n" for n, m, f in zip(data.n, data.m, shuffled))
    (tmp_path / "modes.csv").write_text("n,m,frequency_hz\n" + rows)
    status, out, err = run("response", "fit", tmp_path / "modes.csv", "--belt-mass-kg", "5")
    assert status == 2 and "diverged: least_squares (trust-region reflective" in err and err.count("\n") == 1
