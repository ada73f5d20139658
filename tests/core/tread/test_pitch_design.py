"""Pitch-sequence analysis against closed forms, a plain oracle and the ring's symmetries."""

import cmath
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import TreadexError
from core.tread.pitch_design import analyse, encode, modulation_spectrum, order_spectrum, run_lengths, tonal_orders

RATIOS = np.array([0.8, 1.0, 1.2])


def oracle_order(codes, ratios, h):
    """c_h straight from its definition: |(1/N) Σ exp(−2πi·h·s_j/C)|, with s_j summed pitch by pitch."""
    lengths = [ratios[c] for c in codes]
    circumference, start, total = sum(lengths), 0.0, 0j
    for length in lengths:
        total += cmath.exp(-2j * math.pi * h * start / circumference)
        start += length
    return abs(total) / len(codes)


def oracle_modulation(codes, ratios, q):
    """m_q straight from its definition (docs/pitch.md)."""
    lengths = [ratios[c] for c in codes]
    n, circumference = len(codes), sum(lengths)
    mean, start, total = circumference / n, 0.0, 0j
    for k, length in enumerate(lengths):
        total += (start - k * mean) / mean * cmath.exp(-2j * math.pi * q * k / n)
        start += length
    return 2 * abs(total) / n


sequences = st.lists(st.integers(0, 2), min_size=2, max_size=40).map(np.array)


def test_a_constant_pitch_has_order_n_and_its_multiples_only():
    n = 60
    c = order_spectrum(np.zeros(n, int), [1.0], (1, 4 * n))
    orders = np.arange(1, 4 * n + 1)
    np.testing.assert_allclose(c[orders % n == 0], 1.0, atol=1e-12)
    np.testing.assert_allclose(c[orders % n != 0], 0.0, atol=1e-12)
    assert np.all(modulation_spectrum(np.zeros(n, int), [1.0]) == 0)


@pytest.mark.parametrize("a, b", [(0.8, 1.2), (1.0, 1.5), (0.9, 1.1)])
def test_two_sizes_alternating_give_cosines_at_multiples_of_n_over_2(a, b):
    # s_2m = 2m·C/N and s_2m+1 = s_2m + 2a·C/(N(a+b)): c_h = |cos(π·q·a/(a+b))| at h = q·N/2, and 0 elsewhere
    n = 40
    codes = np.tile([0, 1], n // 2)
    c = order_spectrum(codes, [a, b], (1, 4 * n))
    orders = np.arange(1, 4 * n + 1)
    q = orders / (n / 2)
    expected = np.where(orders % (n // 2) == 0, np.abs(np.cos(np.pi * q * a / (a + b))), 0.0)
    np.testing.assert_allclose(c, expected, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(sequences)
def test_the_order_spectrum_matches_its_definition(codes):
    lo, hi = tonal_orders(codes.size)
    fast = order_spectrum(codes, RATIOS, (lo, hi))
    slow = [oracle_order(codes, RATIOS, h) for h in range(lo, hi + 1)]
    np.testing.assert_allclose(fast, slow, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(sequences)
def test_the_modulation_spectrum_matches_its_definition(codes):
    fast = modulation_spectrum(codes, RATIOS)
    slow = [oracle_modulation(codes, RATIOS, q) for q in range(1, fast.size + 1)]
    assert fast.size == min(20, (codes.size - 1) // 2)
    np.testing.assert_allclose(fast, slow, atol=1e-9)


def test_a_cosine_deviation_has_its_amplitude_at_its_order():
    # pitch lengths 1 + ε·cos-like steps make d_k ≈ A·cos(2πqk/N); here exact: d_k given, lengths its differences
    n, q, amplitude = 64, 3, 0.4
    k = np.arange(n + 1)
    deviation = amplitude * np.cos(2 * np.pi * q * k / n)
    starts = k + deviation - deviation[0]  # in mean pitches, s_0 = 0 and s_N = N
    lengths = np.diff(starts)
    codes = np.arange(n)  # one "size" per pitch, with its own ratio
    m = modulation_spectrum(codes, lengths)
    assert m[q - 1] == pytest.approx(amplitude, rel=1e-12)
    assert np.delete(m, q - 1).max() < 1e-12


@settings(max_examples=40, deadline=None)
@given(sequences, st.integers(0, 39))
def test_both_spectra_are_the_same_for_a_rotated_or_reversed_ring(codes, shift):
    orders = tonal_orders(codes.size)
    for other in (np.roll(codes, shift), codes[::-1]):
        np.testing.assert_allclose(order_spectrum(other, RATIOS, orders), order_spectrum(codes, RATIOS, orders),
                                   atol=1e-9)
        np.testing.assert_allclose(modulation_spectrum(other, RATIOS), modulation_spectrum(codes, RATIOS),
                                   atol=1e-9)


def test_many_sequences_at_once_give_what_each_gives_alone():
    rng = np.random.default_rng(3)
    batch = rng.integers(0, 3, size=(7, 64))
    together = order_spectrum(batch, RATIOS, (32, 256))
    for row, codes in zip(together, batch):
        np.testing.assert_array_equal(row, order_spectrum(codes, RATIOS, (32, 256)))


def test_runs_are_cyclic():
    codes, lengths = run_lengths(encode("SSMMMS", "SML"))
    assert codes.tolist() == [1, 0] and lengths.tolist() == [3, 3]  # the last S joins the first two
    sequences = ([0, 0, 1, 1, 1, 0], [0, 1, 0, 1, 0, 1], [2, 2, 2, 2, 2, 2])
    longest = [int(run_lengths(codes)[1].max()) for codes in sequences]
    assert longest == [3, 1, 6]


def test_the_analysis_of_a_sequence_reports_what_the_cli_prints():
    result = analyse("SMLLMS")
    summary = result.summary()
    assert summary["n_pitches"] == 6 and summary["counts"] == {"S": 2, "M": 2, "L": 2}
    assert summary["max_run"] == 2 and summary["min_run"] == 1  # the last S and the first make a run of 2
    assert result.neighbours == {"SS": 1, "SM": 1, "ML": 1, "LL": 1, "LM": 1, "MS": 1}
    assert summary["orders"][0] == 3 and summary["orders"][-1] == 24
    assert summary["tonal_peak"] == pytest.approx(max(oracle_order(encode("SMLLMS", "SML"), RATIOS, h)
                                                      for h in range(3, 25)), abs=1e-12)


@pytest.mark.parametrize("sequence, ratios, orders, message", [
    ("SMX", None, None, "unknown pitch letter"),
    ("SML", {"S": 0.8, "M": 1.0}, None, "unknown pitch letter(s) 'L'"),
    ("SML", {"S": -1, "M": 1.0, "L": 1.2}, None, "positive"),
    ("SML", None, (5, 2), "LO <= HI"),
    ("SML", None, ("a", 2), "LO:HI"),
])
def test_bad_input_is_refused_in_one_line(sequence, ratios, orders, message):
    with pytest.raises(TreadexError, match=None) as error:
        analyse(sequence, ratios, orders)
    assert message in str(error.value) and "\n" not in str(error.value)
