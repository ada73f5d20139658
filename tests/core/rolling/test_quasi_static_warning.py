"""A default that warns only when it matters: the quasi-static limit C/(4h) warns for a figure asked for above it.

The default design's band of interest (the paper's 2.5 kHz, not set) lies above the
default compound's 1,832.9 Hz; it runs without a warning. An upper frequency set
above the limit, a band level or a peak search asked for above it, warns.
"""

import subprocess
import sys
import warnings

import pytest

from core import Design, simulate
from core.errors import TreadexWarning
from core.sweep import run_sweep

COARSE = {"tread.element_size": 2e-3}
LIMIT = "lies above the tread natural frequency 1832.9 Hz"


def roll(*extra):
    return subprocess.run([sys.executable, "-m", "core", "roll", "summer-4rib", "--load-n", "4000", "--speed-kmh",
                           "80", *extra], capture_output=True, text=True, timeout=300)


def test_the_default_roll_prints_no_warning():
    done = roll()
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert "tread natural frequency 1832.9 Hz: the method is quasi-static below it" in done.stdout  # still marked


def test_an_upper_frequency_set_above_the_limit_warns_on_the_command_line():
    done = roll("--element-mm", "2", "--fmax", "2500")
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == [f"treadex roll: warning: upper frequency 2500 Hz {LIMIT}: "
                                        "the quasi-static excitation method does not hold there"]


@pytest.fixture(scope="module")
def default_run():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the default design gives none
        simulation = simulate(Design().replace(COARSE))
    assert simulation.notes == ()
    return simulation.run


def test_the_default_design_simulates_without_a_warning(default_run):
    assert not default_run.upper_frequency_set and default_run.upper_frequency == 2500.0
    assert default_run.warnings == ()


def test_an_upper_frequency_set_in_the_design_warns_and_is_noted():
    with pytest.warns(TreadexWarning, match=LIMIT):
        simulation = simulate(Design().replace({**COARSE, "analysis.upper_frequency": 2500.0}))
    assert any(LIMIT in note for note in simulation.notes)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert simulate(Design().replace({**COARSE, "analysis.upper_frequency": 1500.0})).notes == ()


def test_a_band_level_above_the_limit_warns_and_one_below_does_not(default_run):
    with pytest.warns(TreadexWarning, match=f"upper frequency 2238.72 Hz {LIMIT}"):  # the 2 kHz band's upper edge
        default_run.band_levels("leading", centres=[1000, 2000])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        levels = default_run.band_levels("leading", centres=[1000, 1600])  # 1.6 kHz band: up to 1778 Hz
        everything = default_run.band_levels("leading")  # the run's band: checked with the run (not set here)
    assert levels.centre.tolist() == [1000, 1600]
    assert everything.centre.max() == 2500


def test_a_peak_search_above_the_limit_warns_and_one_below_does_not(default_run):
    with pytest.warns(TreadexWarning, match=f"upper frequency 2500 Hz {LIMIT}"):
        default_run.dominant_peak("leading", max_frequency=2500.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        below = default_run.dominant_peak("leading", max_frequency=1000.0)
        everywhere = default_run.dominant_peak("leading")
    assert below.frequency <= 1000.0
    spectrum = default_run.spectrum("leading")
    assert below.amplitude == spectrum.values[1:][spectrum.frequency[1:] <= 1000.0].max()
    assert everywhere.amplitude == spectrum.values[1:].max()


def test_a_re_timed_run_keeps_the_rule(default_run):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert default_run.at_speed(30.0).warnings == ()


def test_the_sweep_points_notes_carry_no_warning_by_default():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dataset = run_sweep(Design().replace(COARSE), {"operating.speed": [60 / 3.6, 100 / 3.6]},
                            metrics=["dominant_frequency"], workers=1)
    assert dataset["notes"].values.tolist() == ["", ""]
