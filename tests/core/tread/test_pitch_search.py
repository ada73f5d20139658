"""The mould's rules and the pitch-sequence search: plain oracles, the global optimum, determinism, infeasibility."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import TreadexError
from core.tread.pitch_constraints import (
    PitchRules,
    all_sequences,
    explain_infeasible,
    feasible_start,
    satisfied,
    sequence_count,
)
from core.tread.pitch_design import decode, order_spectrum, tonal_orders
from core.tread.pitch_search import Objective, optimise, tabu_search


def keeps(codes, rules):
    """The rules checked one pitch at a time around the ring (the oracle of ``satisfied``)."""
    n, sizes = len(codes), rules.sizes
    if [list(codes).count(i) for i in range(len(sizes))] != list(rules.count_vector):
        return False
    for j in range(n):
        pair = sizes[codes[j]] + sizes[codes[(j + 1) % n]]
        if pair in rules.forbid or pair[::-1] in rules.forbid:
            return False
    if len(set(codes)) == 1:
        return rules.max_run is None or rules.max_run >= n
    start = next(j for j in range(n) if codes[j] != codes[j - 1])
    ring = list(codes[start:]) + list(codes[:start])
    runs = [len(list(group)) for _, group in itertools.groupby(ring)]
    return (rules.max_run is None or max(runs) <= rules.max_run) and min(runs) >= rules.min_run


def every_sequence(rules):
    """Every distinct arrangement of the counts, by itertools (the oracle of ``all_sequences``)."""
    pool = [i for i, c in enumerate(rules.count_vector) for _ in range(c)]
    return sorted(set(itertools.permutations(pool)))


@st.composite
def rules_strategy(draw):
    """Small rules (N of 2 to 11 over S, M and L): every arrangement can be listed by itertools."""
    counts = {"S": draw(st.integers(0, 4)), "M": draw(st.integers(1, 4)), "L": draw(st.integers(0, 3))}
    n = sum(counts.values())
    if n < 2:
        counts["M"] = 2
        n = sum(counts.values())
    max_run = draw(st.one_of(st.none(), st.integers(1, min(4, n))))
    min_run = draw(st.integers(1, min(2, max_run or 2)))
    present = [s for s, c in counts.items() if c]
    forbid = draw(st.sampled_from([(), ("SL",), ("SM",), ("SL", "ML")]))
    forbid = tuple(pair for pair in forbid if set(pair) <= set(present))
    return PitchRules(counts, max_run=max_run, min_run=min_run, forbid=forbid)


@settings(max_examples=60, deadline=None)
@given(rules_strategy(), st.integers(0, 2**32 - 1))
def test_the_vectorised_rules_agree_with_the_pitch_by_pitch_oracle(rules, seed):
    rng = np.random.default_rng(seed)
    pool = np.repeat(np.arange(3), rules.count_vector)
    batch = np.array([rng.permutation(pool) for _ in range(30)])
    assert satisfied(batch, rules).tolist() == [keeps(row, rules) for row in batch]


@settings(max_examples=40, deadline=None)
@given(rules_strategy())
def test_every_sequence_is_listed_once_and_only_those_that_keep_the_rules(rules):
    listed = sorted(map(tuple, all_sequences(rules).tolist()))
    assert listed == [s for s in every_sequence(rules) if keeps(s, rules)]
    assert sequence_count(rules) == len(every_sequence(rules))


@settings(max_examples=40, deadline=None)
@given(rules_strategy())
def test_a_counting_reason_is_given_only_when_no_sequence_exists(rules):
    if explain_infeasible(rules) is not None:
        assert len(all_sequences(rules)) == 0


def test_the_issue_example_is_infeasible_and_says_why():
    rules = PitchRules({"S": 20, "M": 2, "L": 2}, max_run=2, forbid=("SL",))
    with pytest.raises(TreadexError) as error:
        feasible_start(rules)
    message = str(error.value)
    assert "S: 20 pitches in runs of at most 2 need at least 10" in message and "but there are 2" in message


def test_cp_sat_proves_infeasibility_that_counting_does_not_see():
    found = None  # the first small instance with no counting reason but no sequence either
    for small, medium, large, max_run in itertools.product(range(1, 5), range(0, 4), range(0, 4), range(1, 4)):
        total = small + medium + large
        if total < 2 or max_run > total:
            continue
        rules = PitchRules({"S": small, "M": medium, "L": large}, max_run=max_run, forbid=("ML",))
        if explain_infeasible(rules) is None and len(all_sequences(rules)) == 0:
            found = rules
            break
    assert found is not None, "no instance that only the solver can refuse"
    with pytest.raises(TreadexError, match="CP-SAT proved"):
        feasible_start(found)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_feasible_start_keeps_the_rules_and_is_the_same_for_a_seed(seed):
    rules = PitchRules({"S": 16, "M": 32, "L": 16}, max_run=4, forbid=("SL",))
    start = feasible_start(rules, seed=seed)
    assert keeps(start, rules)
    assert feasible_start(rules, seed=seed).tolist() == start.tolist()


def _oracle_optimum(rules, orders):
    """The best tonal peak over every arrangement, by the plain definitions."""
    from tests.core.tread.test_pitch_design import oracle_order

    best = math.inf
    for sequence in every_sequence(rules):
        if keeps(sequence, rules):
            best = min(best, max(oracle_order(sequence, rules.ratio_values, h)
                                 for h in range(orders[0], orders[1] + 1)))
    return best


@pytest.mark.parametrize("counts, max_run, forbid", [
    ({"S": 3, "M": 4, "L": 3}, 2, ("SL",)),
    ({"S": 4, "M": 2, "L": 3}, None, ()),
    ({"S": 2, "L": 6}, 3, ()),
])
def test_the_search_finds_the_global_optimum_of_an_enumerable_instance(counts, max_run, forbid):
    rules = PitchRules(counts, max_run=max_run, forbid=forbid)
    orders = tonal_orders(rules.n_pitches)
    result = optimise(rules)
    assert result.exact and keeps(result.codes, rules)
    assert result.tonal_peak == pytest.approx(_oracle_optimum(rules, orders), abs=1e-12)
    assert result.objective == pytest.approx(result.tonal_peak)


def test_the_tabu_search_reaches_the_optimum_of_a_small_instance_and_keeps_the_rules():
    rules = PitchRules({"S": 4, "M": 6, "L": 4}, max_run=3, forbid=("SL",))
    exact = optimise(rules)
    heuristic = optimise(rules, exact=False, restarts=2, iterations=400, workers=1, seed=5)
    assert keeps(heuristic.codes, rules) and not heuristic.exact
    assert heuristic.objective == pytest.approx(exact.objective, abs=1e-9)


def test_the_same_seed_gives_the_same_sequence_and_a_better_one_than_its_start():
    rules = PitchRules({"S": 16, "M": 32, "L": 16}, max_run=4, forbid=("SL",))
    objective = Objective(rules, tonal_orders(64))
    first = tabu_search(rules, objective, seed=3, iterations=150)
    again = tabu_search(rules, objective, seed=3, iterations=150)
    assert first[0].tolist() == again[0].tolist() and first[1] == again[1]
    assert keeps(first[0], rules)
    history = first[3]
    assert history[-1][1] < history[0][1]  # the search improved on its CP-SAT start
    assert first[1] == pytest.approx(order_spectrum(first[0], rules.ratio_values, tonal_orders(64)).max())


def test_the_modulation_weight_trades_tonal_peak_for_modulation():
    rules = PitchRules({"S": 4, "M": 4, "L": 4}, max_run=3)
    plain = optimise(rules)
    weighted = optimise(rules, modulation_weight=5.0)
    assert weighted.modulation_peak <= plain.modulation_peak + 1e-12
    assert weighted.tonal_peak >= plain.tonal_peak - 1e-12
    assert weighted.objective == pytest.approx(weighted.tonal_peak + 5.0 * weighted.modulation_peak)


def test_restarts_on_a_local_dask_cluster_give_what_one_process_gives():
    rules = PitchRules({"S": 8, "M": 16, "L": 8}, max_run=4, forbid=("SL",))
    here = optimise(rules, exact=False, restarts=2, iterations=60, workers=1, seed=9)
    cluster = optimise(rules, exact=False, restarts=2, iterations=60, workers=2, seed=9)
    assert cluster.sequence == here.sequence and cluster.objective == here.objective
    assert cluster.evaluations == here.evaluations


@pytest.mark.parametrize("make, message", [
    (lambda: PitchRules({"S": 1}), "2 to"),
    (lambda: PitchRules({"S": -1, "M": 3}), "whole number >= 0"),
    (lambda: PitchRules({"S": 2, "X": 3}), "no length ratio for pitch size(s) X"),
    (lambda: PitchRules({"S": 2, "M": 3}, max_run=0), "max-run"),
    (lambda: PitchRules({"S": 2, "M": 3}, max_run=2, min_run=3), "below min-run"),
    (lambda: PitchRules({"S": 2, "M": 3}, forbid=("SX",)), "forbid"),
    (lambda: optimise(PitchRules({"S": 2, "M": 3}), modulation_weight=float("nan")), "modulation-weight"),
])
def test_bad_rules_are_refused_in_one_line(make, message):
    with pytest.raises(TreadexError) as error:
        make()
    assert message in str(error.value) and "\n" not in str(error.value)


def test_decoded_sequences_use_the_sizes_in_order_of_ratio():
    rules = PitchRules({"L": 1, "S": 1, "M": 1})
    assert rules.sizes == "SML" and decode([2, 0, 1], rules.sizes) == "LSM"


@settings(max_examples=15, deadline=None)
@given(rules_strategy(), st.integers(0, 1000))
def test_every_sequence_the_tabu_search_returns_keeps_the_rules(rules, seed):
    if explain_infeasible(rules) is not None or len(all_sequences(rules)) == 0:
        with pytest.raises(TreadexError, match="cannot be met"):
            optimise(rules, exact=False, restarts=1, iterations=5, workers=1, seed=seed)
        return
    result = optimise(rules, exact=False, restarts=1, iterations=10, workers=1, seed=seed)
    assert keeps(result.codes, rules) and decode(result.codes, rules.sizes) == result.sequence


def test_restarts_on_a_running_scheduler_give_what_one_process_gives(dask_scheduler):
    rules = PitchRules({"S": 8, "M": 16, "L": 8}, max_run=4, forbid=("SL",))
    here = optimise(rules, exact=False, restarts=2, iterations=40, workers=1, seed=11)
    remote = optimise(rules, exact=False, restarts=2, iterations=40, scheduler=dask_scheduler, seed=11)
    assert remote.sequence == here.sequence and remote.objective == here.objective


def test_a_progress_callback_stops_the_search_at_its_first_report():
    rules = PitchRules({"S": 8, "M": 16, "L": 8}, max_run=4, forbid=("SL",))
    calls = []
    best, value, evaluations, _ = tabu_search(rules, Objective(rules, tonal_orders(32)), iterations=10**6,
                                              progress=lambda iteration, best: calls.append(iteration) or True)
    assert calls == [50] and evaluations <= 49 * 400 + 1 and keeps(best, rules)
