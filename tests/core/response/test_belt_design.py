"""The design's belt section: checked fields, the project file round trip, older projects, keys, and the one path."""

import json

import pytest

from core.cache import ResultCache
from core.design import BeltDesign, Design
from core.errors import TreadexError
from core.simulation import respond


def test_the_belt_round_trips_through_the_project_file(tmp_path):
    design = Design().replace({"belt.model": "ring", "belt.loss_factor": 0.15, "belt.radius": 0.3,
                               "belt.horn_gain_db": 6.0})
    again = Design.load(design.save(tmp_path / "p.treadex.json"))
    assert again == design and again.belt.model == "ring" and again.key == design.key
    assert json.loads(design.to_json())["belt"]["loss_factor"] == 0.15


def test_a_version_2_project_without_a_belt_reads_with_the_default_belt():
    body = json.loads(Design().replace("road.seed", 9).to_json())
    assert "belt" not in body  # a default belt is not written: the file reads in a treadex without belts
    design = Design.from_json(json.dumps(body))
    assert design.belt == BeltDesign() and design.road.seed == 9
    # and keeps the key it had before the belt existed: a default belt is not part of it
    assert design.key == Design().replace("road.seed", 9).key
    assert design.replace("belt.loss_factor", 0.2).key != design.key


def test_bad_belt_settings_name_the_field():
    with pytest.raises(TreadexError, match=r"^belt.mass_per_area: must lie in \(0, 1000\] kg/m\^2, got -1.0"):
        Design().replace("belt.mass_per_area", -1.0)
    with pytest.raises(TreadexError, match=r"^belt.model: 'shell' is not one of plate, ring"):
        Design().replace("belt.model", "shell")
    with pytest.raises(TreadexError, match=r"^belt.mode_cutoff: must be at least the upper frequency"):
        Design().replace({"belt.mode_cutoff": 1000.0})
    body = json.loads(Design().replace("belt.loss_factor", 0.2).to_json())
    body["belt"]["colour"] = 1
    with pytest.raises(TreadexError, match=r"project: belt: unknown setting 'colour'"):
        Design.from_json(json.dumps(body))


def test_the_belt_takes_the_tread_bands_size_unless_given():
    belt = BeltDesign().parameters(1.9, 0.17)
    assert belt.radius == pytest.approx(1.9 / (2 * 3.141592653589793)) and belt.width == 0.17
    given = BeltDesign(radius=0.33, width=0.2).parameters(1.9, 0.17)
    assert (given.radius, given.width) == (0.33, 0.2)


def test_respond_is_cached_on_the_design_and_follows_the_belt(coarse_design):
    cache = ResultCache()
    simulation, first = respond(coarse_design, cache=cache, warn=False)
    _, again = respond(coarse_design, cache=cache, warn=False)
    assert again is first
    _, stiffer = respond(coarse_design.replace("belt.loss_factor", 0.2), cache=cache, warn=False)
    assert stiffer is not first and stiffer.belt.loss_factor == 0.2
    assert stiffer.dissipated_power.sum() == pytest.approx(stiffer.input_power.sum(), rel=1e-9)
    assert simulation.design == coarse_design
