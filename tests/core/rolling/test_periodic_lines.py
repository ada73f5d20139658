"""Exact lines for periodic records: a run of whole revolutions is analysed with the rectangular window.

The oracle is numpy's own FFT of the exported history: line k of a record of N samples
has the Fourier amplitude 2|X_k|/N (|X_k|/N at DC and Nyquist). The figures of the
issue (#25: summer-4rib, 2 mm, 80 km/h, 4000 N, one revolution) come from an independent
audit's recomputation.
"""

import json
import subprocess
import sys
import warnings

import numpy as np
import pandas as pd
import pytest

from core import Design, simulate
from core.errors import TreadexError
from core.sweep.metrics import point_metrics

DESIGN = {"tread.element_size": 2e-3, "operating.load": 4000.0, "operating.speed": 80 / 3.6}


def fourier_amplitudes(history):
    """2|X_k|/N of numpy's FFT of the mean-free history, |X_k|/N at DC and (even N) Nyquist."""
    x = np.asarray(history, float)
    x = x - x.mean()
    amplitude = 2 * np.abs(np.fft.rfft(x)) / x.size
    amplitude[0] /= 2
    if x.size % 2 == 0:
        amplitude[-1] /= 2
    return amplitude


@pytest.fixture(scope="module")
def one_revolution():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the design's band may warn (quasi-static limit): not what is tested here
        return simulate(Design().replace(DESIGN), warn=False)


@pytest.fixture(scope="module")
def exported(one_revolution, tmp_path_factory):
    """`treadex roll --json --out run.csv`: the reported figures and the exported histories."""
    folder = tmp_path_factory.mktemp("roll")
    done = subprocess.run([sys.executable, "-m", "core", "roll", "summer-4rib", "--load-n", "4000", "--speed-kmh",
                           "80", "--element-mm", "2", "--out", str(folder / "run.csv"), "--json"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout), pd.read_csv(folder / "run.csv")


def test_a_run_of_whole_revolutions_is_periodic_and_analysed_with_the_rectangular_window(one_revolution):
    run = one_revolution.run
    assert run.periodic and run.revolutions == 1.0
    s = run.spectrum("leading")
    assert s.periodic and s.window == "boxcar"
    assert "rectangular window" in run.spectrum_note


def test_every_line_is_the_fourier_amplitude_of_the_history(one_revolution):
    run = one_revolution.run
    for zone in ("leading", "rib_2", "band_4"):
        s = run.spectrum(zone)
        np.testing.assert_allclose(s.values, fourier_amplitudes(run.result.zone_force[zone]), rtol=1e-12, atol=0)


def test_the_reported_lines_are_the_fourier_amplitudes_of_the_exported_history(exported):
    report, table = exported
    amplitude = fourier_amplitudes(table["zone_leading_n"].to_numpy())
    resolution = report["frequency_resolution_hz"]
    dominant = int(round(report["dominant_frequency_hz"] / resolution))
    assert dominant == 1 + int(np.argmax(amplitude[1:]))
    assert report["dominant_amplitude"] == pytest.approx(amplitude[dominant], rel=1e-12)
    pitch = int(round(report["pitch_tone_frequency_hz"] / resolution))
    assert pitch == report["pitch_count"]  # one revolution: the pitch tone is line 66 exactly
    assert report["pitch_tone_amplitude"] == pytest.approx(amplitude[pitch], rel=1e-12)
    assert report["periodic"] is True and report["spectrum_window"] == "boxcar"


def test_the_issues_figures_order_30_strongest_order_36_and_the_pitch_tone(one_revolution):
    # issue #25's audit: order 30 at 4.90 N is the strongest line; order 36 is 3.78 N (the Hann-read "dominant"
    # line of 6.12 N); the pitch tone, order 66, is 3.41 N (read 4.74 N through Hann)
    run = one_revolution.run
    s = run.spectrum("leading")
    orders = s.frequency / run.kinematics.rotation_frequency
    assert orders[1 + np.argmax(s.values[1:])] == pytest.approx(30)
    assert s.values[30] == pytest.approx(4.90, abs=0.005)
    assert s.values[36] == pytest.approx(3.78, abs=0.005)
    peak, tone = run.dominant_peak("leading"), run.pitch_tone("leading")
    assert peak.frequency == pytest.approx(30 * run.kinematics.rotation_frequency, rel=1e-12)
    assert peak.amplitude == s.values[30]
    assert tone.frequency == pytest.approx(66 * run.kinematics.rotation_frequency, rel=1e-12)
    assert tone.amplitude == s.values[66] and tone.amplitude == pytest.approx(3.41, abs=0.005)


def test_the_sweep_metrics_read_the_same_lines(one_revolution):
    run = one_revolution.run
    amplitude = fourier_amplitudes(run.result.zone_force["leading"])
    scalars = point_metrics(one_revolution, ("dominant_frequency", "dominant_amplitude", "tonal_peak_level",
                                             "pitch_tone_level"))["scalars"]
    assert scalars["dominant_amplitude"] == pytest.approx(amplitude[30], rel=1e-12)
    assert scalars["tonal_peak_level"] == pytest.approx(20 * np.log10(amplitude[30] / np.sqrt(2)), rel=1e-12)
    assert scalars["pitch_tone_level"] == pytest.approx(20 * np.log10(amplitude[66] / np.sqrt(2)), rel=1e-12)


def test_a_periodic_run_refuses_a_window_that_would_smear_its_lines(one_revolution):
    with pytest.raises(TreadexError, match="window: a periodic record's lines are exact with the rectangular"):
        one_revolution.run.spectrum("leading", window="hann")


@pytest.fixture(scope="module")
def half_revolution():
    return simulate(Design().replace({**DESIGN, "operating.revolutions": 0.5}), warn=False)


def test_a_partial_revolution_is_windowed_and_says_so(half_revolution):
    run = half_revolution.run
    assert not run.periodic and run.revolutions == pytest.approx(0.5, abs=1e-3)
    s = run.spectrum("leading")
    assert not s.periodic and s.window == "hann"
    assert run.spectrum_note == f"hann window ({run.revolutions:.4g} revolutions, not a whole number)"
    tone = run.pitch_tone("leading")  # the Hann window spreads a tone over three lines: the largest of them
    line = int(round(run.pitch_frequency / s.resolution))
    assert tone.amplitude == s.values[line - 1:line + 2].max()


def test_the_command_line_says_which_window_its_spectra_took(tmp_path):
    args = [sys.executable, "-m", "core", "roll", "summer-4rib", "--load-n", "4000", "--speed-kmh", "80",
            "--element-mm", "2", "--fmax", "1500"]
    whole = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    assert "spectra: 1 whole revolution, rectangular window: the lines are the histories' Fourier amplitudes" in whole
    half = subprocess.run([*args, "--revolutions", "0.5", "--json"], capture_output=True, text=True, check=True)
    report = json.loads(half.stdout)
    assert report["periodic"] is False and report["spectrum_window"] == "hann"
