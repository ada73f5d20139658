"""Pitch sequences, pitch lengths and tire circumference."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core.errors import TreadexError
from core.tread.pitch import (
    PITCH_RATIOS,
    parse_pitch_sequence,
    pitch_lengths,
    pitch_row_weights,
    plan_pitches,
    source_pitches_from,
    tire_circumference,
    tire_outer_diameter,
)


class TestSequence:
    def test_default_ratios(self):
        assert PITCH_RATIOS == {"S": 0.8, "M": 1.0, "L": 1.2}

    def test_parse(self):
        assert parse_pitch_sequence(" s-m,L l m s ") == "SMLLMS"

    @pytest.mark.parametrize("bad, message", [
        ("SMX", "unknown pitch letter"), ("", "empty"), ("  - ", "empty"), (5, "expected letters"),
    ])
    def test_bad(self, bad, message):
        with pytest.raises(TreadexError, match=message):
            parse_pitch_sequence(bad)

    @given(st.text(alphabet="SML", min_size=1, max_size=80), st.floats(0.1, 5.0))
    def test_lengths_sum_to_circumference(self, sequence, circumference):
        lengths = pitch_lengths(sequence, circumference)
        assert lengths.sum() == pytest.approx(circumference, rel=1e-12)
        assert len(lengths) == len(sequence)

    def test_lengths_in_ratio(self):
        lengths = pitch_lengths("SMLLMS", 1.2)
        # ratios sum 6.0 → 0.2 m per unit ratio
        assert lengths.tolist() == pytest.approx([0.16, 0.2, 0.24, 0.24, 0.2, 0.16])

    def test_custom_ratios(self):
        lengths = pitch_lengths("AB", 1.0, ratios={"A": 1, "B": 3})
        assert lengths.tolist() == pytest.approx([0.25, 0.75])
        with pytest.raises(TreadexError, match="pitch ratio B"):
            pitch_lengths("AB", 1.0, ratios={"A": 1, "B": -3})


class TestTireSize:
    def test_iso_metric_diameter(self):
        # 205/55R16: 16·25.4 + 2·0.55·205 = 406.4 + 225.5 = 631.9 mm
        assert tire_outer_diameter("205/55R16") == pytest.approx(0.6319)
        assert tire_circumference("205/55R16") == pytest.approx(math.pi * 0.6319)

    @pytest.mark.parametrize("size, diameter_mm", [
        ("P225/45ZR17", 17 * 25.4 + 2 * 0.45 * 225),
        ("265/70 R 17", 17 * 25.4 + 2 * 0.7 * 265),
        ("195/65r15", 15 * 25.4 + 2 * 0.65 * 195),
    ])
    def test_variants(self, size, diameter_mm):
        assert tire_outer_diameter(size) * 1e3 == pytest.approx(diameter_mm)

    @pytest.mark.parametrize("size", ["205/55", "205-55R16", "abc", "", "20/55R16", "205/55R99", "205/5R16", None, 16])
    def test_invalid(self, size):
        with pytest.raises(TreadexError, match="tire_size"):
            tire_outer_diameter(size)


class TestLayout:
    def test_sequence_and_circumference(self):
        sources = source_pitches_from(None, None, 100)
        layout = plan_pitches(sources, 0.3e-3, "SML", 0.09)
        assert layout.count == 3 and sum(layout.lengths_m) == pytest.approx(0.09)

    def test_circumference_only_repeats_the_image(self):
        sources = source_pitches_from(None, None, 100)  # one 30 mm pitch at 0.3 mm/px
        layout = plan_pitches(sources, 0.3e-3, None, 1.0)
        assert layout.count == 33 and layout.sequence == "M" * 33
        assert sum(layout.lengths_m) == pytest.approx(1.0)

    def test_sequence_only_uses_the_image_scale(self):
        sources = source_pitches_from([24e-3, 30e-3, 36e-3], "SML", 360)  # 0.25 mm/px
        layout = plan_pitches(sources, 0.25e-3, "SSLL", None)
        # 30 mm per unit ratio: 2·24 + 2·36 = 120 mm
        assert layout.circumference_m == pytest.approx(0.12)

    def test_source_pitch_rows(self):
        sources = source_pitches_from([24e-3, 30e-3, 36e-3], "SML", 360)
        assert [(p.letter, p.start, p.stop) for p in sources] == [("S", 0, 96), ("M", 96, 216), ("L", 216, 360)]
        with pytest.raises(TreadexError, match="2 letters for 3 pitches"):
            source_pitches_from([24e-3, 30e-3, 36e-3], "SM", 360)
        with pytest.raises(TreadexError, match="lengths must be > 0"):
            source_pitches_from([24e-3, -30e-3], "SM", 360)

    def test_row_weights_stretch_each_pitch(self):
        # source: one 4-row pitch with rows 1,0,0,0; layout "SL" stretches it to 0.8 and 1.2
        sources = source_pitches_from(None, "M", 4)
        layout = plan_pitches(sources, 0.25, "SL", 2.0)  # a 1 m image pitch becomes 0.8 m and 1.2 m
        W = pitch_row_weights(layout, sources, 4, 20).toarray()
        assert np.allclose(W.sum(axis=1), 1)
        column = np.array([1.0, 0, 0, 0])
        stretched = W @ column
        # each pitch's first quarter (0.2 m of S, 0.3 m of L) is the marked row; 0.1 m per element
        assert stretched[:2].tolist() == pytest.approx([1, 1]) and stretched[2:8].sum() == pytest.approx(0)
        assert stretched[8:11].tolist() == pytest.approx([1, 1, 1]) and stretched[11:].sum() == pytest.approx(0)

    def test_a_pitch_stretched_beyond_range_is_refused(self):
        sources = source_pitches_from(None, "M", 50)  # one 50 mm image pitch at 1 mm pixels
        plan_pitches(sources, 1e-3, "SML", 0.15)  # 40 / 50 / 60 mm: fine
        with pytest.raises(TreadexError,
                           match=r"pitches: a M pitch of 1 mm stretches the image pitch of 50 mm by 0.02x"):
            plan_pitches(sources, 1e-3, None, 0.001)
        with pytest.raises(TreadexError, match=r"by 2.\d+x, outside \[0.5, 2\]"):
            plan_pitches(sources, 1e-3, "SML", 0.4)

    def test_letters_pick_matching_source_pitch(self):
        sources = source_pitches_from([1, 1], "SL", 2)  # row 0 is the S pitch, row 1 the L pitch
        layout = plan_pitches(sources, 1.0, "LS", None)
        W = pitch_row_weights(layout, sources, 2, 2).toarray()
        assert W[0, 1] == pytest.approx(1) and W[1, 0] > 0.5
