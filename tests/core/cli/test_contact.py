"""The contact-model options (`--contact`, `--poisson`, `--contact-element-mm`) of `treadex road` and `treadex roll`."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from core import paper
from core.cli import build_parser
from core.cli._design_args import road_from_args
from core.errors import TreadexError

ROOT = Path(__file__).resolve().parents[3]
E_STAR = paper.MODULUS / (1 - 0.49**2)  # the paper's 520 psi compound, ν = 0.49 [Pa]
#: A short road and a small patch: one solve of about 150 x 140 cells with the 50 mm margins.
SMALL = ["--length-m", "0.3", "--width-mm", "100", "--element-mm", "1", "--patch-length-mm", "50",
         "--patch-width-mm", "40"]
ROLL = ["summer-4rib", "--element-mm", "2", "--distance-m", "0.2", "--load-n", "4000", "--speed-kmh", "80",
        "--fmax", "1500"]


def treadex(*args):
    return subprocess.run([sys.executable, "-m", "core", *map(str, args)], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)


def as_json(*args):
    done = treadex(*args, "--json")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_road_halfspace_json_beside_winkler():
    report = as_json("road", "--kind", "random", *SMALL, "--contact", "halfspace", "--pressure-kpa", 190)
    assert report["contact"] == "halfspace" and report["nominal_pressure_kpa"] == 190
    assert report["poisson"] == 0.49 and report["effective_modulus_mpa"] == pytest.approx(E_STAR / 1e6)
    assert report["contact_element_mm"] == [1.0, 1.0]
    assert 0 < report["contact_fraction"] < 1 and report["pressure_max_kpa"] > 190
    assert report["mean_gap_um"] > 0 and report["solver_iterations"] > 0 and report["solve_s"] > 0
    assert report["r_max_kpa"] == pytest.approx(report["pressure_max_kpa"] - 190, rel=0.2)  # element means ≤ cell max
    winkler = report["winkler"]
    for key in ("contact_fraction", "pressure_max_kpa", "mean_gap_um", "solver_iterations", "solve_s", "r_max_kpa",
                "r_mean_kpa", "texture_load_n"):
        assert key in winkler, key
    assert winkler["contact_fraction"] == pytest.approx(0.25, abs=0.01)  # R > 0 above the 75th percentile
    assert winkler["mean_gap_um"] == 0 and winkler["solver_iterations"] == 0


def test_road_winkler_json_has_the_same_figures():
    report = as_json("road", "--kind", "random", *SMALL)
    assert report["contact"] == "winkler" and "winkler" not in report
    assert report["contact_fraction"] == pytest.approx(0.25, abs=0.01) and report["mean_gap_um"] == 0
    assert report["nominal_pressure_kpa"] == pytest.approx(4000 / (0.05 * 0.04) / 1e3)  # the design's load


def test_road_halfspace_on_a_sine_reaches_westergaard_full_contact():
    # ridges across the road, 10 mm wavelength: p* = π·E*·Δ/λ on the cell averages of the sine
    amplitude = 0.01e-3 * math.sin(math.pi * 0.1) / (math.pi * 0.1)  # the 1 mm cells' average of a 0.01 mm wave
    p_star = math.pi * E_STAR * amplitude / 10e-3
    for factor, full in ((1.1, True), (0.6, False)):
        report = as_json("road", "--kind", "sine", "--wavelength-mm", 10, "--amplitude-mm", 0.01, *SMALL,
                         "--contact", "halfspace", "--pressure-kpa", factor * p_star / 1e3)
        assert (report["contact_fraction"] == 1.0) is full
        if full:
            crest = math.cos(math.pi / 10)  # the cell centres nearest a crest lie half a cell off it
            assert report["pressure_max_kpa"] == pytest.approx((factor + crest) * p_star / 1e3, rel=1e-6)
            assert report["mean_gap_um"] == pytest.approx(0, abs=1e-6)


def test_road_load_shares_it_between_g_and_the_halfspace_r():
    report = as_json("road", "--kind", "aggregate", *SMALL, "--contact", "halfspace", "--load", 400)
    assert report["nominal_pressure_kpa"] == pytest.approx(400 / (0.05 * 0.04) / 1e3)
    assert 0 < report["texture_share"] < 1 and report["p_avg_kpa"] > 0
    assert report["texture_share"] == pytest.approx(report["texture_load_n"] / 400)
    assert 0 < report["winkler"]["texture_share"] < 1


def test_road_halfspace_text_output():
    done = treadex("road", "--kind", "random", *SMALL, "--contact", "halfspace", "--pressure-kpa", 190)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[2].startswith("R = k*max(h - h_ref, 0): k = 0.4705 N/mm³")
    assert lines[3].startswith("half-space: E* = 4.718 MPa (ν 0.49), p0 = 190 kPa on 1 x 1 mm cells: contact ")
    assert lines[4].startswith("R = max(p - p0, 0): R max") and "Tamaas PolonskyKeerRey" in lines[4]


def test_a_finer_contact_grid_builds_the_road_on_it():
    report = as_json("road", "--kind", "random", *SMALL, "--contact", "halfspace", "--contact-element-mm", 0.5)
    assert report["contact_element_mm"] == [0.5, 0.5] and report["element_mm"] == 1
    assert report["rows"] == 300 and report["cols"] == 100  # the elements hold the 0.5 mm road's averages


def test_roll_with_the_halfspace():
    report = as_json("roll", *ROLL, "--contact", "halfspace", "--poisson", 0.45)
    assert report["contact"] == "halfspace" and report["max_equilibrium_error"] < 1e-12
    assert report["stiffness_n_per_mm3"] is None and report["reference_height_mm"] is None
    h = report["halfspace"]
    assert h["poisson"] == 0.45 and h["effective_modulus_mpa"] == pytest.approx(paper.MODULUS / 1e6 / (1 - 0.45**2))
    assert h["nominal_pressure"] == pytest.approx(4000 / (0.14 * 0.14), rel=0.01)
    assert 0 < h["contact_fraction"] < 1 and h["solver_iterations"] > 0 and h["segments"] >= 1
    winkler = as_json("roll", *ROLL)
    assert winkler["contact"] == "winkler" and "halfspace" not in winkler
    assert winkler["design_key"] != report["design_key"]


def test_design_saves_the_contact_model(tmp_path):
    out = tmp_path / "h.treadex.json"
    done = treadex("design", *ROLL, "--contact", "halfspace", "--contact-element-mm", 1, "--out", out)
    assert done.returncode == 0, done.stderr
    road = json.loads(out.read_text())["road"]
    assert road["contact"] == "halfspace" and road["contact_element_size"] == pytest.approx(1e-3)


def test_help_lists_the_options_with_the_designs_defaults():
    text = treadex("road", "--help").stdout
    for option in ("--contact winkler|halfspace", "--poisson", "--contact-element-mm", "--pressure-kpa"):
        assert option in text, option
    text = " ".join(text.split())  # the help wraps where the terminal ends
    assert "default: the design's winkler" in text and "default: the design's 0.49" in text
    assert "--contact winkler|halfspace" in treadex("roll", "--help").stdout


def _road_design(*argv):
    args = build_parser().parse_args(["road", *map(str, argv)])
    return road_from_args(args)


def test_options_set_the_design_fields_in_si():
    road = _road_design("--contact", "halfspace", "--poisson", 0.45, "--contact-element-mm", 0.25)
    assert (road.contact, road.poisson, road.contact_element_size) == ("halfspace", 0.45, 0.25e-3)
    assert _road_design().contact == "winkler"


@pytest.mark.parametrize("argv, message", [
    (["--contact", "winkler", "--poisson", 0.4], "--poisson: is used only by --contact halfspace"),
    (["--contact-element-mm", 0.5], "--contact-element-mm: is used only by --contact halfspace"),
])
def test_halfspace_options_without_the_halfspace_are_refused(argv, message):
    with pytest.raises(TreadexError, match=message):
        _road_design(*argv)


BAD = [
    ("road", ["--contact", "halfspace", "--pressure-kpa", 0], "argument --pressure-kpa: must be > 0, got 0"),
    ("road", ["--contact", "halfspace", "--pressure-kpa", -5], "argument --pressure-kpa: must be > 0, got -5"),
    ("road", ["--contact", "halfspace", "--poisson", 0.5], "--poisson: must lie in (0, 0.5), got 0.5"),
    ("road", ["--contact", "halfspace", "--poisson", 0], "--poisson: must lie in (0, 0.5), got 0"),
    ("road", ["--contact", "halfspace", "--poisson", 0.7], "--poisson: must lie in (0, 0.5), got 0.7"),
    ("road", ["--contact", "elastic"], "--contact: 'elastic' is not one of winkler, halfspace"),
    ("road", ["--contact", "halfspace", "--contact-element-mm", 2],
     "--contact-element-mm: 2 mm is larger than the element (--element-mm 1)"),
    ("road", ["--poisson", 0.4], "--poisson: is used only by --contact halfspace"),
    ("roll", [*ROLL, "--contact", "halfspace", "--contact-element-mm", 3],
     "road.contact_element_size: 3 mm is larger than the road element"),
    ("roll", [*ROLL, "--contact", "halfspace", "--poisson", -0.1], "--poisson: must lie in (0, 0.5), got -0.1"),
]


@pytest.mark.parametrize("command, args, message", BAD, ids=[f"{c}-{m[:40]}" for c, _, m in BAD])
def test_bad_input_exits_2_with_one_line(command, args, message):
    extra = SMALL if command == "road" else []
    done = treadex(command, *args, *extra)
    assert done.returncode == 2, done.stdout
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"treadex {command}: error: "), done.stderr
    assert message in lines[0]
