"""``treadex rib-factor``, ``tread-static`` and ``tread-frf`` run as real commands."""

import json
import subprocess
import sys

import pytest

from core.mechanics.fe_static import rib_analysis
from core.mechanics.section import TreadSection
from core.units import INCH


def _run(*args):
    return subprocess.run(
        [sys.executable, "-m", "core", *args], capture_output=True, text=True, timeout=300
    )


def _json(*args):
    done = _run(*args, "--json")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_rib_factor_json_matches_the_api():
    report = _json("rib-factor", "--ratio", "0.25", "--spacing-in", "0.2", "--units", "us")
    expected = rib_analysis(TreadSection(rib_ratio=0.25, groove_spacing=0.2 * INCH))
    assert report["rib_factor"] == pytest.approx(expected.rib_factor, rel=1e-9)
    assert report["normalised_stress"] == pytest.approx(expected.normalised_stress.tolist(), rel=1e-9)
    assert len(report["normalised_stress"]) == 5
    assert report["pressure_unit"] == "psi"


def test_rib_factor_table_output():
    done = _run("rib-factor", "--ratio", "0.5", "--spacing-mm", "5.08")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("rib factor T = 0.5")


def test_tread_static_json():
    report = _json("tread-static", "--block-width-in", "0.6")
    assert 0.7 < report["edge_to_centre_ratio"] < 0.95
    assert "edge_to_center_ratio" not in report  # British spelling, as every other key
    assert len(report["carcass_stress"]) == len(report["carcass_x_mm"])
    root = _json("tread-static", "--block-width-in", "0.6", "--undertread-in", "0")
    assert 1.0 < root["edge_to_centre_ratio"] < 1.25


def test_tread_frf_json_at_the_paper_compound():
    report = _json(
        "tread-frf", "--tread-height-in", "0.3", "--modulus", "520", "--weight-density", "0.0415",
        "--units", "us",
    )
    assert report["rod_frequency_hz"] == pytest.approx(1833, abs=1)
    assert report["peak_frequency_hz"] == 1875.0
    assert report["frequencies_hz"] == [0.0, 625.0, 1250.0, 1875.0, 2500.0]
    assert set(report["magnitude"]) == set(report["phase_deg"]) == {"A", "B", "C", "D"}
    assert report["reflection_time_ms"] > report["window_ms"]
    assert len(report["time_ms"]) == len(report["drive_stress"]) == len(report["carcass_stress"]["A"]) == 128


@pytest.mark.parametrize(
    "args, text",
    [
        (("rib-factor", "--ratio", "1.0"), "rib_ratio: must lie in [0, 1)"),
        (("rib-factor", "--ratio", "-0.5"), "rib_ratio"),
        (("rib-factor", "--ratio", "0.5", "--poisson", "0.5"), "poisson_ratio: must lie in (0, 0.5)"),
        (("rib-factor", "--ratio", "0.5", "--spacing-in", "-0.2"), "must be > 0"),
        (("rib-factor", "--spacing-in", "0.2"), "--ratio"),
        (("tread-static", "--block-width-in", "0"), "must be > 0"),
        (("tread-static", "--undertread-in", "-1"), "must be >= 0"),
        (("tread-frf", "--steps", "4"), "steps: must be an integer >= 8"),
        (("tread-frf", "--steps", "16"), "no spectral line"),
        (("tread-frf", "--fmax", "50000", "--time-step-ms", "0.0125"), "Nyquist"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, text):
    done = _run(*args)
    assert done.returncode == 2
    assert text in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


def test_coarse_mesh_warning_reaches_stderr():
    done = _run("tread-frf", "--steps", "32", "--element-size-mm", "3", "--json")
    assert done.returncode == 0, done.stderr
    assert done.stderr.startswith("treadex tread-frf: warning: element_size:")
    assert "coarser than 16 elements per wavelength" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


def test_tread_static_finite_strain_json_matches_the_api():
    from core.mechanics import finite_strain

    report = _json("tread-static", "--model", "finite-strain", "--friction", "0.3", "--compression", "5",
                   "--element-size-mm", "1.016")
    expected = finite_strain.single_block(TreadSection(), 0.04 * INCH, compression=0.05, friction=0.3)
    assert report["model"] == "finite-strain" and report["friction"] == 0.3
    assert report["edge_to_centre_ratio"] == pytest.approx(expected.result.edge_to_centre_ratio, rel=1e-9)
    assert report["compression_percent"] == pytest.approx(5.0)
    assert report["reaction_balance"] < 1e-6


def test_rib_factor_finite_strain_prints_the_model():
    done = _run("rib-factor", "--ratio", "0.5", "--model", "finite-strain", "--friction", "inf", "--compression", "2",
                "--element-size-mm", "1.016")
    assert done.returncode == 0, done.stderr
    assert "finite strain (neo-hookean), μ = inf, compression 2 %" in done.stdout


@pytest.mark.parametrize("args, text", [
    (["--friction", "-1"], "friction: must be >= 0"),
    (["--compression", "60"], "--compression: must lie in (0, 50)"),
    (["--slip"], "--slip: the finite-strain road has Coulomb friction"),
])
def test_finite_strain_bad_input_exits_2(args, text):
    done = _run("tread-static", "--model", "finite-strain", *args)
    assert done.returncode == 2
    assert text in done.stderr and "Traceback" not in done.stderr


@pytest.mark.parametrize("command", ["tread-static", "rib-factor"])
@pytest.mark.parametrize("option", [["--friction", "0.6"], ["--compression", "5"], ["--material", "mooney-rivlin"],
                                    ["--mooney-rivlin-share", "0.2"]])
def test_finite_strain_options_are_refused_with_the_linear_model(command, option):
    ratio = ["--ratio", "0.5"] if command == "rib-factor" else []
    done = _run(command, *ratio, "--model", "linear", *option)
    assert done.returncode == 2
    assert f"{option[0]}: applies to --model finite-strain only" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and "Traceback" not in done.stderr


def test_the_cli_and_the_designs_mechanics_stage_give_the_same_finite_strain_block():
    from core.design.sections import MechanicsDesign
    from core.simulation import solve_mechanics

    report = _json("tread-static", "--model", "finite-strain", "--friction", "0.3", "--compression", "5",
                   "--material", "mooney-rivlin", "--mooney-rivlin-share", "0.3", "--element-size-mm", "1.016")
    mechanics = MechanicsDesign(element_size=1.016e-3, steps=32, model="finite-strain", friction=0.3, compression=0.05,
                                material="mooney-rivlin", mooney_rivlin_share=0.3)
    solution = solve_mechanics(mechanics)
    assert report["material"] == "mooney-rivlin"
    assert report["edge_to_centre_ratio"] == pytest.approx(solution.single.edge_to_centre_ratio, rel=1e-9)
    assert solution.static_model == "finite strain, μ = 0.3, 5 % compression, Mooney-Rivlin share 0.3"
    neo_hookean = solve_mechanics(MechanicsDesign(element_size=1.016e-3, steps=32, model="finite-strain",
                                                  friction=0.3, compression=0.05))
    assert neo_hookean.single.edge_to_centre_ratio != pytest.approx(report["edge_to_centre_ratio"], rel=1e-4)


def test_the_finite_strain_option_defaults_are_the_designs():
    from core.cli import build_parser
    from core.cli._fe_args import mechanics_of
    from core.design.sections import MechanicsDesign

    args = build_parser().parse_args(["tread-static", "--model", "finite-strain"])
    assert mechanics_of(args) == MechanicsDesign(model="finite-strain")
    args = build_parser().parse_args(["tread-static", "--model", "finite-strain", "--friction", "inf",
                                      "--compression", "20", "--mooney-rivlin-share", "0.25"])
    assert mechanics_of(args) == MechanicsDesign(model="finite-strain", friction=None, compression=0.2,
                                                 mooney_rivlin_share=0.25)
