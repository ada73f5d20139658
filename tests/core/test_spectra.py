"""Spectra: amplitude scaling, PSD units, 1/3-octave bands, A-weighting, markers."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core import spectra
from core.errors import TreadexError, TreadexWarning

DT = 1e-4  # 10 kHz sampling
N = 4000  # 2.5 Hz lines


def sine(amplitude, frequency, n=N, dt=DT, phase=0.3):
    t = np.arange(n) * dt
    return amplitude * np.sin(2 * np.pi * frequency * t + phase)


@pytest.mark.parametrize("window", ["boxcar", "hann", "hamming", "blackman", "flattop"])
def test_sinusoid_on_a_line_peaks_at_its_amplitude(window):
    s = spectra.amplitude_spectrum(sine(2.5, 500.0) + 7.0, DT, window=window)
    k = np.argmax(s.values)
    assert s.frequency[k] == pytest.approx(500.0)
    assert s.values[k] == pytest.approx(2.5, rel=1e-9)
    assert s.resolution == pytest.approx(1 / (N * DT))


@given(amplitude=st.floats(1e-3, 1e4), line=st.integers(5, N // 2 - 5), phase=st.floats(0, 6.28))
def test_amplitude_scaling_property(amplitude, line, phase):
    f = line / (N * DT)
    s = spectra.amplitude_spectrum(sine(amplitude, f, phase=phase), DT, window="hann")
    assert s.values[line] == pytest.approx(amplitude, rel=1e-9)


def test_flattop_reads_amplitude_between_lines():
    # Off-line sinusoid: flat-top scallop loss is below 0.1 %; rectangular loses up to 36 %.
    f = 501.25  # half a line off
    assert spectra.amplitude_spectrum(sine(1.0, f), DT, window="flattop").values.max() == pytest.approx(1.0, abs=2e-3)
    assert spectra.amplitude_spectrum(sine(1.0, f), DT, window="boxcar").values.max() == pytest.approx(
        2 / np.pi, rel=0.01
    )


def test_mean_is_removed_by_default():
    s = spectra.amplitude_spectrum(np.full(64, 5.0) + sine(1.0, 1250.0, n=64), DT)
    assert s.values[0] == pytest.approx(0.0, abs=1e-12)
    kept = spectra.amplitude_spectrum(np.full(64, 5.0), DT, window="boxcar", detrend=False)
    assert kept.values[0] == pytest.approx(5.0)


def test_psd_integrates_to_mean_square():
    rng = np.random.default_rng(0)
    x = rng.normal(0, 3.0, 2**14)
    psd = spectra.power_spectral_density(x, DT, segment_length=1024, unit="N")
    assert psd.unit == "N²/Hz"
    area = np.trapezoid(psd.values, psd.frequency)
    assert area == pytest.approx(9.0, rel=0.05)


def test_psd_of_sinusoid_holds_its_power():
    psd = spectra.power_spectral_density(sine(2.0, 500.0, n=2**14), DT, segment_length=2048)
    assert np.sum(psd.values) * psd.resolution == pytest.approx(2.0**2 / 2, rel=0.01)


def test_orders():
    np.testing.assert_allclose(spectra.frequency_to_order([11.0, 22.0, 770.0], 11.0), [1, 2, 70])


def test_third_octave_nominal_centres_follow_iec_61260():
    exact, lower, upper = spectra.third_octave_edges()
    nominal = np.array(spectra.NOMINAL_THIRD_OCTAVE_CENTRES, float)
    assert exact[nominal == 1000.0][0] == 1000.0
    np.testing.assert_allclose(exact, nominal, rtol=0.03)  # nominal values round the exact ones
    np.testing.assert_allclose(exact[1:] / exact[:-1], 10**0.1, rtol=1e-12)  # base-10 thirds
    np.testing.assert_allclose(upper[:-1], lower[1:], rtol=1e-12)  # contiguous bands
    assert list(nominal[14:20]) == [250, 315, 400, 500, 630, 800]


def test_third_octave_level_of_a_sinusoid():
    # A sinusoid of amplitude a has mean square a²/2: level 10·log10(a²/2) dB re 1.
    x = sine(4.0, 1000.0, n=10000)
    bands = spectra.third_octave_levels(x, DT, reference=1.0, unit="N")
    at = list(bands.centre).index(1000.0)
    assert bands.level_db[at] == pytest.approx(10 * np.log10(8.0), abs=0.01)
    assert bands.mean_square.sum() == pytest.approx(8.0, rel=1e-6)
    assert bands.centre.max() <= 5000 / 10**0.05  # no band above Nyquist


def test_third_octave_a_weighting_at_100_hz():
    x = sine(1.0, 100.0, n=20000)
    flat = spectra.third_octave_levels(x, DT)
    weighted = spectra.third_octave_levels(x, DT, a_weighted=True)
    at = list(flat.centre).index(100.0)
    assert weighted.level_db[at] - flat.level_db[at] == pytest.approx(-19.1, abs=0.1)
    assert weighted.weighting == "A"


@pytest.mark.parametrize(
    "frequency, expected",
    # IEC 61672-1:2013 Table 3, A-weighting (dB).
    [(100, -19.1), (1000, 0.0), (10000, -2.5), (50, -30.2), (2000, 1.2), (4000, 1.0), (31.5, -39.4)],
)
def test_a_weighting_iec_61672(frequency, expected):
    # The standard tabulates at the exact base-10 mid-band frequencies.
    exact = spectra.third_octave_edges([frequency])[0][0]
    assert spectra.a_weighting(exact) == pytest.approx(expected, abs=0.05)


def test_pitch_and_harmonic_markers():
    f_pitch = spectra.pitch_frequency(64, 11.0)
    assert f_pitch == 704.0
    np.testing.assert_allclose(spectra.harmonic_markers(f_pitch, 2500.0), [704, 1408, 2112])
    assert spectra.harmonic_markers(f_pitch, 1e5, count=5).size == 5


def test_quasi_static_warning():
    assert spectra.check_quasi_static(1000.0, 1833.0)
    with pytest.warns(TreadexWarning, match="above the tread natural frequency 1833 Hz"):
        assert not spectra.check_quasi_static(2500.0, 1833.0)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: spectra.amplitude_spectrum([1.0], DT), "signal: must be a 1-D history of at least 2"),
        (lambda: spectra.amplitude_spectrum(np.ones((3, 3)), DT), r"shape \(3, 3\)"),
        (lambda: spectra.amplitude_spectrum([1.0, np.nan], DT), "signal: must be finite, got nan"),
        (lambda: spectra.amplitude_spectrum([1.0, 2.0], 0.0), "time_step: must be > 0, got 0.0 s"),
        (lambda: spectra.amplitude_spectrum([1.0, 2.0, 3.0], DT, window="nonsense"), "window: 'nonsense'"),
        (lambda: spectra.power_spectral_density(np.ones(10), DT, segment_length=20), "segment_length"),
        (lambda: spectra.pitch_frequency(0, 10.0), "pitch_count: must be an integer >= 1, got 0"),
        (lambda: spectra.frequency_to_order([1.0], -2.0), "rotation_frequency: must be > 0"),
        (lambda: spectra.third_octave_levels(np.ones(64), DT, centres=[1100.0]),
         "centres: 1100 Hz is not an IEC 61260-1"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(TreadexError, match=message):
        call()


def test_a_weighting_poles_are_the_standards_exact_values():
    # IEC 61672-1:2013 Annex E quotes f1-f4 to eight digits; A_1000 = -2.000 dB.
    assert spectra.A_WEIGHTING_POLES == pytest.approx((20.598997, 107.65265, 737.86223, 12194.217), rel=1e-7)
    assert spectra.a_weighting(1000.0) == 0.0
    assert 20 * np.log10(spectra._a_response(1000.0**2)) == pytest.approx(-2.000, abs=5e-4)


@given(n=st.integers(2, 300), seed=st.integers(0, 2**16))
def test_a_periodic_record_gives_its_fourier_amplitudes_dc_and_nyquist_once(n, seed):
    x = np.random.default_rng(seed).normal(size=n) + 3.0
    s = spectra.amplitude_spectrum(x, DT, periodic=True, detrend=False)
    expected = 2 * np.abs(np.fft.rfft(x)) / n
    expected[0] /= 2  # DC: the mean, not folded
    if n % 2 == 0:
        expected[-1] /= 2  # Nyquist: its own mirror, not folded
    np.testing.assert_allclose(s.values, expected, rtol=1e-12, atol=1e-12 * np.abs(x).max())
    assert s.periodic and s.window == "boxcar"


def test_dc_and_nyquist_lines_read_their_amplitudes():
    n = 64
    alternating = 2.5 * np.cos(np.pi * np.arange(n))  # a cosine at Nyquist
    s = spectra.amplitude_spectrum(alternating + 7.0, DT, periodic=True, detrend=False)
    assert s.values[-1] == pytest.approx(2.5, rel=1e-12) and s.values[0] == pytest.approx(7.0, rel=1e-12)


def test_a_record_not_periodic_keeps_hann_and_a_periodic_one_only_takes_the_rectangular_window():
    assert spectra.amplitude_spectrum(sine(1.0, 500.0), DT).window == "hann"
    assert not spectra.amplitude_spectrum(sine(1.0, 500.0), DT).periodic
    assert spectra.amplitude_spectrum(sine(1.0, 500.0), DT, window="rectangular", periodic=True).window == "boxcar"
    with pytest.raises(TreadexError, match="window: a periodic record's lines are exact with the rectangular window"):
        spectra.amplitude_spectrum(sine(1.0, 500.0), DT, window="flattop", periodic=True)
