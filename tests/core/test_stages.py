"""simulate's declared stages: counted builds show what an edit reuses, keys follow the declared reads only."""

from collections import Counter

import pytest

from core import Design, simulate
from core.cache import ResultCache
from core.errors import TreadexError
from core.simulation import STAGES, evaluate, respond, solve_mechanics
from core.stages import Evaluation, Inputs, Stage
from core.units import KMH

pytestmark = pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")

#: Coarse and short: 2 mm elements, a quarter revolution.
COARSE = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": 0.25})
#: The stages simulate builds (the rest are keyed by value, or built on first access).
CHAIN = ("tread", "footprint", "contact road", "road", "contact", "roll", "run")


def builds(cache, design, extra=()):
    """The builds of each stage that simulating ``design`` (and reading ``extra`` stages) adds to ``cache``."""
    before = Counter(cache.built)
    simulation = simulate(design, cache=cache)
    for name in extra:
        simulation.stage(name)
    return {name: cache.built[name] - before[name] for name in (*CHAIN, *extra)}


@pytest.fixture
def cache():
    cache = ResultCache()
    simulate(COARSE, cache=cache)
    return cache


def test_the_first_simulation_builds_every_stage_once():
    cache = ResultCache()
    assert builds(cache, COARSE) == dict.fromkeys(CHAIN, 1)
    assert builds(cache, COARSE) == dict.fromkeys(CHAIN, 0)  # the same design again: nothing is built


def test_a_new_road_reuses_the_tread_and_the_footprint(cache):
    first = simulate(COARSE, cache=cache)
    counts = builds(cache, COARSE.replace("road.seed", 2))
    assert counts == {"tread": 0, "footprint": 0, "contact road": 1, "road": 1, "contact": 1, "roll": 1, "run": 1}
    second = simulate(COARSE.replace("road.seed", 2), cache=cache)
    assert second.result.tread_sums is first.result.tread_sums  # the roll's tread-side sums, reused


def test_a_new_speed_reuses_the_roll(cache):
    counts = builds(cache, COARSE.replace("operating.speed", 120 * KMH))
    assert counts == {"tread": 0, "footprint": 0, "contact road": 0, "road": 0, "contact": 0, "roll": 0, "run": 1}


def test_a_run_given_as_a_duration_rolls_again_at_a_new_speed():
    timed = COARSE.replace({"operating.revolutions": None, "operating.duration": 0.02})
    cache = ResultCache()
    simulate(timed, cache=cache)
    counts = builds(cache, timed.replace("operating.speed", 30.0))
    assert counts["tread"] == counts["footprint"] == 0 and counts["road"] == counts["roll"] == 1  # more road


def test_a_new_belt_reuses_everything_up_to_the_run(cache):
    simulate(COARSE, cache=cache).response
    counts = builds(cache, COARSE.replace("belt.loss_factor", 0.2), extra=("response",))
    assert counts == {**dict.fromkeys(CHAIN, 0), "response": 1}


def test_a_new_bedding_rolls_again_on_the_same_road(cache):
    counts = builds(cache, COARSE.replace("road.stiffness", 2e8))
    assert counts == {"tread": 0, "footprint": 0, "contact road": 0, "road": 0, "contact": 0, "roll": 1, "run": 1}


def test_a_new_compound_rolls_again_and_keeps_the_road(cache):
    counts = builds(cache, COARSE.replace("compound.modulus", 5e6))
    assert counts == {"tread": 0, "footprint": 0, "contact road": 0, "road": 0, "contact": 1, "roll": 1, "run": 1}


def test_a_new_footprint_keeps_the_tread(cache):
    counts = builds(cache, COARSE.replace("footprint.length", 0.13))
    assert counts["tread"] == 0 and counts["footprint"] == 1 and counts["roll"] == 1


def test_a_tread_on_the_same_grid_keeps_the_footprint(cache):
    # the grid is keyed by its value: a new threshold changes T and IT, not dx × dy
    counts = builds(cache, COARSE.replace("tread.it_threshold", 0.3))
    assert counts["tread"] == 1 and counts["footprint"] == 0 and counts["roll"] == 1


def test_a_new_fe_section_changes_nothing_the_roll_built(cache):
    design = COARSE.replace("mechanics.steps", 40)
    assert builds(cache, design) == dict.fromkeys(CHAIN, 0)


@pytest.mark.parametrize("change, changed", [
    ({"road.seed": 2}, {"contact road", "road", "contact", "roll", "run", "response", "contact comparison"}),
    ({"operating.speed": 30.0}, {"run", "response"}),
    ({"belt.loss_factor": 0.2}, {"response"}),
    ({"mechanics.steps": 40}, {"mechanics"}),
    ({"road.poisson": 0.45}, {"contact comparison"}),  # the bedding rolls without it
    ({"road.stiffness": 2e8}, {"roll", "run", "response", "contact comparison"}),
    ({"road.contact": "halfspace"}, {"contact", "roll", "run", "response"}),
    ({"analysis.edge_band_fraction": 0.2}, {"roll", "run", "response"}),
    ({"units": "US"}, set()),
])
def test_a_key_changes_exactly_when_what_its_stage_reads_does(change, changed):
    names = [name for name, stage in STAGES.items() if not stage.by_value and name != "pitch comparison"]
    before, after = Evaluation(STAGES, COARSE, ResultCache()), Evaluation(STAGES, COARSE.replace(change), ResultCache())
    assert {name for name in names if before.key(name) != after.key(name)} == changed


def test_a_build_reads_only_what_its_stage_declares():
    stage = Stage("peek", lambda inputs: inputs.read("road.seed"), reads=("road.kind",))
    inputs = Inputs(stage, COARSE, {}, {})
    assert inputs.read("road.kind") == "random"
    with pytest.raises(TreadexError, match=r"stage peek: reads road.seed, which it does not declare"):
        stage.build(inputs)


def test_every_stage_takes_only_stages_declared_before_it():
    names = list(STAGES)
    for index, stage in enumerate(STAGES.values()):
        assert set(stage.takes) <= set(names[:index]), stage.name


def test_the_stages_on_first_access_are_the_design_level_functions():
    cache = ResultCache()
    simulation = simulate(COARSE, cache=cache)
    assert respond(COARSE, cache=cache)[1] is simulation.response
    coarse = COARSE.replace({"mechanics.element_size": 1.0e-3, "mechanics.steps": 32})
    solved = solve_mechanics(coarse.mechanics, cache=cache)
    assert simulate(coarse, cache=cache).mechanics is solved
    assert evaluate(coarse, "mechanics", cache=cache) is solved and cache.built["mechanics"] == 1


def test_an_unknown_stage_is_refused():
    with pytest.raises(TreadexError, match="stage: 'belt' is not a stage; valid: tread, grid"):
        simulate(COARSE).stage("belt")


def test_a_build_elsewhere_runs_only_when_the_stage_is_not_cached():
    cache, ran = ResultCache(), []

    def elsewhere(build, inputs):
        ran.append(inputs.stage.name)
        assert inputs.progress is None and inputs.cache is None  # what travels to a child process
        return build(inputs)

    coarse = COARSE.replace({"mechanics.element_size": 1.0e-3, "mechanics.steps": 32})
    first = solve_mechanics(coarse.mechanics, cache=cache, elsewhere=elsewhere)
    assert solve_mechanics(coarse.mechanics, cache=cache, elsewhere=elsewhere) is first and ran == ["mechanics"]
