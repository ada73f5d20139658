"""The ``treadex response`` command: its JSON keys, the belt options, projects that carry a belt, and bad input."""

import json
import math

import pytest

from core.design import Design
from core.response.belt import natural_frequency
from core.simulation import respond

from .in_process import run

BASE = ["response", "summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--road-kind",
        "smooth", "--fmax", "1500"]
PARAMETERS = ["radius_m", "width_m", "mass_per_area_kg_m2", "bending_x_nm", "bending_y_nm", "bending_xy_nm",
              "tension_x_n_m", "tension_y_n_m", "foundation_n_m3", "loss_factor"]


def response_json(*extra):
    status, out, err = run(*BASE, *extra, "--json")
    assert status == 0, err
    return json.loads(out)


def test_the_json_has_the_issues_keys_and_the_scripts_numbers():
    out = response_json()
    for key in ("model", "parameters", "natural_frequencies_hz", "velocity_levels_db", "overall_velocity_level_db",
                "spindle_force_peak_hz", "radiated_power_proxy_db"):
        assert key in out
    assert out["model"] == "plate" and list(out["parameters"]) == PARAMETERS
    design = Design().replace({"tread.element_size": 4e-3, "operating.load": 4000.0, "operating.speed": 80 / 3.6,
                               "road.kind": "smooth", "analysis.upper_frequency": 1500.0})
    assert out["design_key"] == design.key
    simulation, response = respond(design, warn=False)
    assert out["overall_velocity_level_db"] == pytest.approx(response.overall_velocity_level, rel=1e-12)
    assert out["radiated_power_proxy_db"] == pytest.approx(response.radiated_power_level, rel=1e-12)
    assert out["spindle_force_peak_hz"] == response.spindle_force_peak
    assert out["parameters"]["radius_m"] == pytest.approx(simulation.pattern.circumferential_length / (2 * math.pi))
    table = out["natural_frequencies_hz"]
    assert all(row["f"] < 2000 for row in table) and [r["f"] for r in table] == sorted(r["f"] for r in table)
    assert table[0]["f"] == pytest.approx(float(natural_frequency(response.belt, table[0]["n"], table[0]["m"])))
    levels = out["velocity_levels_db"]
    assert levels["bands_hz"][-1] == 2000.0 and set(levels["points"]) == {"leading", "centre", "trailing"}
    assert len(levels["points"]["leading"]["levels"]) == len(levels["bands_hz"])


def test_belt_options_set_the_belt():
    out = response_json("--belt", "ring", "--belt-loss-factor", "0.15", "--belt-width-mm", "170",
                        "--belt-tension-x", "4e4")
    assert out["model"] == "ring"
    assert out["parameters"]["loss_factor"] == 0.15 and out["parameters"]["width_m"] == pytest.approx(0.17)
    assert out["parameters"]["tension_x_n_m"] == 4e4
    assert {row["m"] for row in out["natural_frequencies_hz"]} == {0}  # the ring's one lateral shape


def test_rotation_is_a_belt_option_and_a_json_key():
    still, rolling = response_json(), response_json("--belt-rotation")
    assert still["rotation"] is False and rolling["rotation"] is True
    design = Design().replace({"tread.element_size": 4e-3, "operating.load": 4000.0, "operating.speed": 80 / 3.6,
                               "road.kind": "smooth", "analysis.upper_frequency": 1500.0, "belt.rotation": True})
    assert rolling["design_key"] == design.key
    assert rolling["overall_velocity_level_db"] == pytest.approx(respond(design, warn=False)[1].overall_velocity_level)


def test_a_project_carries_its_belt(tmp_path):
    design = Design().replace({"tread.element_size": 4e-3, "road.kind": "smooth", "analysis.upper_frequency": 1500.0,
                               "belt.loss_factor": 0.2, "belt.model": "ring"})
    path = design.save(tmp_path / "belt.treadex.json")
    status, out, err = run("response", "--project", path, "--json")
    assert status == 0, err
    values = json.loads(out)
    assert values["model"] == "ring" and values["parameters"]["loss_factor"] == 0.2
    # options given override the project's belt
    status, out, err = run("response", "--project", path, "--belt", "plate", "--json")
    assert json.loads(out)["model"] == "plate"


def test_treadex_design_writes_the_belt_options_into_the_project(tmp_path):
    path = tmp_path / "ring.treadex.json"
    status, out, err = run("design", "summer-4rib", "--load-n", "4000", "--speed-kmh", "80", "--belt", "ring",
                           "--belt-foundation", "3.96e6", "--belt-rotation", "--out", path)
    assert status == 0, err
    belt = Design.load(path).belt
    assert (belt.model, belt.foundation, belt.rotation) == ("ring", 3.96e6, True)


def test_the_text_output_names_the_modes_and_the_levels():
    status, out, err = run(*BASE)
    assert status == 0, err
    assert "modes up to 4000 Hz; lowest: (0,1)" in out and "dB re 1e-9 m/s" in out and "design key" in out


@pytest.mark.parametrize("extra, message", [
    (["--belt-loss-factor", "0"], "treadex response: error: --belt-loss-factor: must lie in (0, 2], got 0"),
    (["--belt-width-mm", "100"], "treadex response: error: belt.width: 100 mm is narrower than the loaded patch "
                                 "(136 mm of element centres)"),
    (["--belt-mode-cutoff", "1000"], "treadex response: error: belt.mode_cutoff: must be at least the upper "
                                     "frequency (2000 Hz), got 1000.0 Hz"),
    (["--belt-point-lateral-mm", "90"], "treadex response: error: belt.point_lateral: 90 mm lies outside the belt "
                                        "(half width 80 mm)"),
])
def test_bad_belt_input_exits_2_with_one_line(extra, message):
    status, out, err = run(*BASE, *extra)
    assert status == 2 and out == ""
    assert err.strip().splitlines() == [message]
