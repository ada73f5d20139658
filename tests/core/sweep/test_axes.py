"""Sweep axes: values as typed, unit suffixes to SI with the exact constants, and the refusals."""

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from core.design import Design
from core.errors import TreadexError
from core.sweep import make_axis, make_plan, parse_axis, parse_values, resolve_path
from core.sweep.plan import point_design, roll_group
from core.units import KMH, MILLIMETRE, POUND_FORCE


@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6), st.integers(2, 200))
def test_a_range_has_k_values_from_a_to_b_evenly(a, b, k):
    assume(abs(b - a) >= 1e-6)  # narrower ranges cannot hold k distinct floats: refused below
    values = parse_values(f"{a!r}:{b!r}:{k}")
    assert len(values) == k and values[0] == a and values[-1] == pytest.approx(b, rel=1e-12, abs=1e-9)
    steps = [y - x for x, y in zip(values, values[1:])]
    assert max(steps) - min(steps) <= 1e-9 * max(1.0, abs(a), abs(b))


@pytest.mark.parametrize("name, path, scale, unit", [
    ("operating.speed_kmh", "operating.speed", KMH, "km/h"),
    ("operating.load_n", "operating.load", 1.0, "N"),
    ("operating.load_lbf", "operating.load", POUND_FORCE, "lbf"),
    ("road.mpd_mm", "road.mpd", MILLIMETRE, "mm"),
    ("footprint.length_mm", "footprint.length", MILLIMETRE, "mm"),
    ("compound.modulus_mpa", "compound.modulus", 1e6, "MPa"),
    ("road.stiffness_n_mm3", "road.stiffness", 1e9, "N/mm³"),
    ("road.seed", "road.seed", 1.0, ""),
    ("operating.speed", "operating.speed", 1.0, "m/s"),
])
def test_designer_names_and_si_paths_resolve_to_the_field_and_its_unit(name, path, scale, unit):
    assert resolve_path(name) == (path, scale, unit)


def test_typed_values_become_si_and_the_point_designs_hold_them():
    axis = parse_axis("operating.speed_kmh=40:120:3")
    assert axis.values == (40.0, 80.0, 120.0) and axis.si_values == (40 * KMH, 80 * KMH, 120 * KMH)
    plan = make_plan(Design(), [axis, parse_axis("road.seed=1,2")])
    assert plan.shape == (3, 2) and plan.size == 6
    design, reason = point_design(plan, 5)  # the last: 120 km/h, seed 2
    assert reason is None and design.operating.speed == 120 * KMH and design.road.seed == 2
    assert plan.label(5) == "operating.speed_kmh=120, road.seed=2"


def test_zipped_axes_advance_together():
    plan = make_plan(Design(), {"road.seed": "1,2,3", "operating.load_n": [3000, 4000, 5000]}, zipped=True)
    assert plan.dims == ("point",) and plan.shape == (3,)
    assert [plan.changes(i) for i in range(3)] == [{"road.seed": s, "operating.load": f} for s, f in
                                                    ((1, 3000.0), (2, 4000.0), (3, 5000.0))]


def test_points_that_differ_only_in_speed_share_a_roll_group():
    base = Design()
    plan = make_plan(base, ["operating.speed_kmh=40,80", "road.seed=1,2"])
    groups = {roll_group(point_design(plan, i)[0], base) for i in range(plan.size)}
    assert len(groups) == 2  # one per seed
    by_duration = base.replace({"operating.revolutions": None, "operating.duration": 0.1})
    plan = make_plan(by_duration, ["operating.speed_kmh=40,80"])
    assert len({roll_group(point_design(plan, i)[0], by_duration) for i in range(2)}) == 2  # steps follow the speed


@pytest.mark.parametrize("text, message", [
    ("road.colour=1,2", "road.colour: unknown setting of road"),
    ("roads.seed=1", "roads.seed: unknown section"),
    ("road.seed_mm=1", "road.seed_mm: road.seed is a plain number, not a quantity in m like _mm"),
    ("operating.load_mm=1", "operating.load_mm: operating.load is in N, not a quantity in m like _mm"),
    ("road=1", "road: is a whole section"),
    ("road.kind=1,2", "road.kind: only numeric fields can be swept"),
    ("road.seed=1.5,2", "road.seed: expected whole numbers"),
    ("road.seed=1,1", "road.seed: a value is given twice"),
    ("road.seed=1:3", "road.seed: expected A:B:K"),
    ("road.seed=1:3:0", "road.seed: K in A:B:K must be a whole number >= 1"),
    ("operating.load_n=1:2:100001", "at most 10000 per axis"),
    ("operating.load_n=nan", "values must be finite"),
    ("operating.load_n=4k", "'4k' in '4k' is not a number"),
    ("operating.load_n=", "no values given"),
    ("road.seed", "expected PATH=VALUES"),
    ("operating.load_n=0:5e-324:3", "a value is given twice in '0:5e-324:3'"),  # too narrow for 3 floats
])
def test_bad_axes_are_refused_in_one_line_naming_the_axis(text, message):
    with pytest.raises(TreadexError, match=None) as caught:
        parse_axis(text)
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_bad_plans_are_refused():
    with pytest.raises(TreadexError, match="zipped axes need the same number of values, got road.seed 2, "
                                           "operating.load_n 3"):
        make_plan(Design(), ["road.seed=1,2", "operating.load_n=1,2,3"], zipped=True)
    with pytest.raises(TreadexError, match="operating.speed is swept twice"):
        make_plan(Design(), ["operating.speed=10,20", "operating.speed_kmh=40,80"])
    with pytest.raises(TreadexError, match="give at least one field"):
        make_plan(Design(), [])
    with pytest.raises(TreadexError, match="200000 points; at most 100000"):
        make_plan(Design(), ["road.seed=1:2000:2000", "operating.load_n=1000:5000:100"])


def test_a_value_outside_its_field_is_a_failed_point_not_a_refused_sweep():
    plan = make_plan(Design(), ["operating.load_n=0.5,4000"])
    design, reason = point_design(plan, 0)
    assert design is None and reason == "operating.load_n=0.5: operating.load: must lie in [1, 1e+06] N, got 0.5 N"
    assert point_design(plan, 1)[0].operating.load == 4000.0


def test_make_axis_takes_numbers_too():
    assert make_axis("road.seed", [3, 1]).values == (3, 1)
