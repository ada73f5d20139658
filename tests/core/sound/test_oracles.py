"""The fast paths against plain reference implementations: the inverse-FFT synthesis against a direct sum of
cosines, the FFT A-weighting against IEC 61672-1's table, the fast level against its closed form."""

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from core.sound import ListeningRequest, render
from core.sound.passby import a_weighted, fast_level
from core.sound.synthesis import LineSpectrum


@given(orders=st.lists(st.integers(1, 400), min_size=1, max_size=12, unique=True),
       seed=st.integers(0, 2**32 - 1), period=st.floats(0.02, 0.2), rate=st.sampled_from([8000, 44100, 48000]))
def test_the_synthesis_is_the_direct_sum_of_its_lines(orders, seed, period, rate):
    rng = np.random.default_rng(seed)
    k = np.array(sorted(orders))
    amplitude = rng.normal(size=k.size) + 1j * rng.normal(size=k.size)
    lines = LineSpectrum(frequency=k / period, amplitude=amplitude, period=period, unit="N")
    sound = render([lines], ListeningRequest(seconds=0.05, rate=rate, roads=1), pitch_count=1, circumference=1.0)
    m = sound.period_samples
    assert m == round(period * rate)
    kept = k < m / 2  # below the audio Nyquist
    t = np.arange(sound.samples.size) / rate
    direct = sum((a * np.exp(2j * np.pi * order * rate / m * t)).real
                 for order, a in zip(k[kept], amplitude[kept]))
    np.testing.assert_allclose(sound.samples, direct if np.ndim(direct) else 0 * t, rtol=0,
                               atol=1e-9 * max(1.0, np.abs(amplitude).sum()))


def test_the_a_weighting_of_tones_is_iec_61672s_table():
    rate = 48000
    t = np.arange(2 * rate) / rate
    for frequency, table_db in ((100.0, -19.1), (1000.0, 0.0), (10000.0, -2.5)):  # IEC 61672-1 Table 3
        weighted = a_weighted(np.sin(2 * np.pi * frequency * t), rate)
        middle = weighted[rate // 2: 3 * rate // 2]
        level = 20 * math.log10(math.sqrt(2 * np.mean(middle**2)))
        assert abs(level - table_db) < 0.1


def test_the_fast_level_of_a_switched_on_tone_rises_as_one_minus_exp():
    rate, tau = 48000, 0.125
    t = np.arange(rate) / rate
    tone = np.where(t >= 0.2, np.sin(2 * np.pi * 1000 * t), 0.0)
    level = fast_level(tone, rate, reference=1.0)
    for after in (0.1, 0.25, 0.6):
        at = int((0.2 + after) * rate)
        expected = 10 * math.log10(0.5 * (1 - math.exp(-after / tau)))
        assert abs(level[at] - expected) < 0.05
