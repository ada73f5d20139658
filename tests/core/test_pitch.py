"""A design's pitch sequence: the analysis agrees with the rolled excitation, and a better sequence lowers it."""

import warnings

import numpy as np
import pytest
from scipy.stats import spearmanr

from core.design import Design, TreadDesign
from core.errors import TreadexError
from core.pitch import apply_sequence, design_sequence, rules_of
from core.simulation import compare_sequences, simulate
from core.tread.pitch_design import analyse
from core.tread.pitch_search import optimise


@pytest.fixture(scope="module")
def design():
    """The variable-pitch library tread (66 pitches) on a smooth road, 2 mm elements, one revolution."""
    return Design().replace({"tread": TreadDesign(pattern="variable-pitch", element_size=2e-3), "road.kind": "smooth"})


def _quiet_simulate(design):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the run's notes (quasi-static limit) are checked elsewhere
        return simulate(design)


def _force_by_order(simulation, orders):
    """The leading-zone force amplitude [N] at whole orders (one revolution: one spectral line per order)."""
    run = simulation.run
    spectrum = run.spectrum("leading", window="boxcar")
    line_orders = np.asarray(spectrum.frequency) / run.kinematics.rotation_frequency
    assert np.allclose(line_orders[:10], np.arange(10))  # one revolution: line k is order k
    return np.asarray(spectrum.values)[np.asarray(orders)]


def test_the_rolled_force_peaks_where_the_order_coefficients_are_large(design):
    sequence = design_sequence(design)
    n = len(sequence)
    analysis = analyse(sequence, rules_of(design).ratios, (n // 2, 2 * n))
    orders = np.arange(n // 2, 2 * n + 1)
    force = _force_by_order(_quiet_simulate(design), orders)
    # the pitch's own shape filters the impulses, so the ranks, not the values, agree
    assert spearmanr(analysis.amplitudes, force).statistic > 0.6
    strongest = orders[np.argmax(force)]
    assert analysis.amplitudes[strongest - orders[0]] >= 0.7 * analysis.tonal_peak


def test_an_optimised_sequence_lowers_the_rolled_pitch_orders(design):
    n = len(design_sequence(design))
    band = (n // 2, 2 * n)
    rules = rules_of(design, max_run=4)
    result = optimise(rules, orders=band, exact=False, restarts=1, iterations=150, workers=1, seed=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        comparison = compare_sequences(design, result.sequence, band)
    assert comparison.analysis_after.tonal_peak == pytest.approx(result.tonal_peak, abs=1e-12)
    assert comparison.analysis_after.tonal_peak < comparison.analysis_before.tonal_peak
    orders = np.arange(band[0], band[1] + 1)
    before = _force_by_order(comparison.before, orders).max()
    after = _force_by_order(comparison.after, orders).max()
    assert after < before  # the strongest pitch order of the rolled force drops with the sequence's tonal peak
    assert comparison.after.design.tread.pitch_sequence == result.sequence
    summary = comparison.summary()
    assert summary["after"]["sequence"] == result.sequence and summary["before"]["sequence"] == design_sequence(design)


def test_a_sequence_with_other_counts_is_refused(design):
    sequence = design_sequence(design)
    with pytest.raises(TreadexError, match="differ from the design's"):
        apply_sequence(design, "S" + sequence[1:] if sequence[0] != "S" else "M" + sequence[1:])
    assert apply_sequence(design, sequence[::-1]).tread.pitch_sequence == sequence[::-1]


def test_a_tread_without_a_sequence_has_no_rules():
    with pytest.raises(TreadexError, match="no pitch sequence"):
        rules_of(Design())


def test_the_search_with_progress_finds_what_optimise_finds(design):
    from core.pitch import search_sequence
    from core.tread.pitch_design import tonal_orders
    from core.tread.pitch_search import Objective

    rules = rules_of(design, max_run=4)
    reports = []
    outcome = search_sequence(rules, Objective(rules, tonal_orders(rules.n_pitches)), restarts=2, iterations=60,
                              seed=7, progress=lambda done, total, best: reports.append((done, total, best)))
    expected = optimise(rules, seed=7, restarts=2, iterations=60, exact=False, workers=1)
    assert outcome.sequence == expected.sequence and not outcome.exact and not outcome.stopped
    assert outcome.objective == pytest.approx(expected.objective, abs=1e-12)
    assert reports[-1][:2] == (120, 120) and reports[-1][2] == pytest.approx(outcome.objective, abs=1e-12)
    assert all(later[0] >= earlier[0] for earlier, later in zip(reports, reports[1:]))


def test_a_stopped_search_gives_the_best_of_what_it_ran(design):
    from core.pitch import search_sequence
    from core.tread.pitch_design import tonal_orders
    from core.tread.pitch_search import Objective

    rules = rules_of(design, max_run=4)
    calls = []
    outcome = search_sequence(rules, Objective(rules, tonal_orders(rules.n_pitches)), restarts=3, iterations=200,
                              seed=1, progress=lambda done, total, best: calls.append(done) or True)
    assert outcome.stopped and max(calls) < 600  # stopped in its first restart
    assert sorted(outcome.sequence) == sorted(design_sequence(design))


def test_the_pitch_comparison_is_a_stage_of_the_simulation(design):
    from core.cache import ResultCache

    cache = ResultCache()
    simulation = _quiet_simulate_in(design, cache)
    sequence = design_sequence(design)[::-1]
    comparison = simulation.pitch_comparison(sequence)
    assert simulation.pitch_comparison(sequence.lower()) is comparison and cache.built["pitch comparison"] == 1
    assert comparison.before.run is simulation.run  # the design's own roll, from the cache
    assert comparison.after.design.tread.pitch_sequence == sequence


def _quiet_simulate_in(design, cache):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(design, cache=cache)
