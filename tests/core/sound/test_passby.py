"""Pass-by of a pure tone: the Doppler shift, spherical spreading, the ground's image, against closed forms.

The expected figures come from the geometry alone: the emission time is solved here by
fixed-point iteration of τ = t − r(τ)/c (not the module's closed form), the
instantaneous frequency from the Hilbert transform of the microphone's signal.
"""

import math

import numpy as np
import pytest
import scipy.signal

from core.errors import TreadexError
from core.sound import pass_by

RATE, TONE, SPEED, C = 16000, 1000.0, 25.0, 343.2


@pytest.fixture(scope="module")
def tone():
    """A 1 kHz tone of unit amplitude at 1 m, long enough to drive 200 m at 25 m/s."""
    return np.sin(2 * np.pi * TONE * np.arange(8 * RATE) / RATE)


@pytest.fixture(scope="module")
def passing(tone):
    return pass_by(tone, RATE, SPEED, distance=7.5, height=1.2)


def _reception(x, passing, lateral):
    """When the sound emitted at lane position x [m] arrives [s]."""
    return (x + passing.length / 2) / passing.speed + math.hypot(x, lateral) / C


def _emission(t, passing, lateral):
    tau = np.asarray(t, float).copy()
    for _ in range(60):  # a contraction: |dr/dτ|/c = v·cosθ/c < 1
        tau = t - np.hypot(-passing.length / 2 + passing.speed * tau, lateral) / C
    return tau


def test_the_tone_is_shifted_by_c_over_c_minus_and_plus_v(passing):
    analytic = scipy.signal.hilbert(passing.pressure)
    frequency = np.diff(np.unwrap(np.angle(analytic))) * RATE / (2 * np.pi)
    lateral = math.hypot(7.5, 1.2)
    for x, expected in ((-85.0, TONE * C / (C - SPEED)), (85.0, TONE * C / (C + SPEED))):
        at = int(_reception(x, passing, lateral) * RATE)
        heard = np.median(frequency[at - 800:at + 800])
        assert abs(heard / expected - 1) < 0.005


def test_the_level_falls_with_spherical_spreading(passing):
    lateral = math.hypot(7.5, 1.2)

    def level(x):
        at = int(round(_reception(x, passing, lateral) * RATE))
        window = passing.pressure[at - 400:at + 400]  # 50 ms: 50 periods of the tone
        return 10 * np.log10(np.mean(window**2))

    closest = level(0.0)
    for x in (-50.0, 50.0):
        expected = 20 * math.log10(math.hypot(50.0, lateral) / lateral)
        assert abs(closest - level(x) - expected) < 0.5


def test_the_microphone_signal_is_the_delayed_tone_over_r(passing):
    lateral = math.hypot(7.5, 1.2)
    middle = slice(int(1.0 * RATE), int(7.0 * RATE))
    t = passing.time[middle]
    tau = _emission(t, passing, lateral)
    r = np.hypot(-passing.length / 2 + SPEED * tau, lateral)
    expected = np.sin(2 * np.pi * TONE * tau) / r
    assert np.max(np.abs(passing.pressure[middle] - expected)) < 1e-3 * np.max(np.abs(expected))


def test_a_rigid_road_under_a_source_on_it_doubles_the_pressure(tone, passing):
    rigid = pass_by(tone, RATE, SPEED, reflection=1.0)
    middle = slice(RATE, 7 * RATE)
    np.testing.assert_allclose(rigid.pressure[middle], 2 * passing.pressure[middle], atol=1e-12)
    assert abs(rigid.la_max - passing.la_max - 20 * math.log10(2)) < 0.05


def test_the_closest_approach_and_the_fast_a_weighted_level(passing):
    lateral = math.hypot(7.5, 1.2)
    assert passing.closest_approach == pytest.approx(passing.length / 2 / SPEED + lateral / C, rel=1e-12)
    peak_time = passing.time[np.argmax(passing.la)]
    assert abs(peak_time - passing.closest_approach) < 0.2  # the fast weighting lags by about τ
    # a 1 kHz tone: A(1 kHz) = 0; at closest approach the rms is 1/(√2·r0)
    expected = 20 * math.log10(1 / (math.sqrt(2) * lateral) / 20e-6)
    assert abs(passing.la_max - expected) < 0.5


def test_zero_speed_and_other_bad_input_are_one_line(tone):
    with pytest.raises(TreadexError, match=r"^speed: a pass-by needs a speed > 0 m/s, got 0.0$"):
        pass_by(tone, RATE, 0.0)
    with pytest.raises(TreadexError, match="^speed: 400 m/s is not below the speed of sound"):
        pass_by(tone, RATE, 400.0)
    with pytest.raises(TreadexError, match="^length: 500 m needs 20 s of sound"):
        pass_by(tone, RATE, SPEED, length=500.0)
    with pytest.raises(TreadexError, match="^reflection: "):
        pass_by(tone, RATE, SPEED, reflection=1.5)
