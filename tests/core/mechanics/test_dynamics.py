"""Eq. 1-3 and the quarter-wave rod against closed forms and the paper's example."""

import math

import numpy as np
import pytest

from core import units
from core.errors import TreadexError
from core.mechanics import dynamics as td

E_PAPER = units.psi_to_pa(520)  # paper: 520 psi (3.6 MPa)
R_PAPER = units.US.to_si("weight_density", 0.0415)  # paper: 0.0415 lb/in³
H_PAPER = units.in_to_m(0.3)  # paper: 0.3 in tread height


def test_wave_speed_closed_form():
    assert td.wave_speed(4.0e6, 9.80665 * 1000.0) == pytest.approx(math.sqrt(4.0e3), rel=1e-15)


def test_wave_speed_paper_example():
    c = td.wave_speed(E_PAPER, R_PAPER)
    assert c == pytest.approx(55.9, abs=0.05)  # paper: 55.9 m/s
    assert units.m_to_in(c) == pytest.approx(2200, rel=0.001)  # paper: 2,200 in/s


def test_wave_speed_in_us_units_with_g_in_inches():
    # Eq. 1 worked entirely in the paper's units: psi, lbf/in³, g in in/s².
    c_in = td.wave_speed(520.0, 0.0415, gravity=units.STANDARD_GRAVITY_IN)
    assert c_in == pytest.approx(units.m_to_in(td.wave_speed(E_PAPER, R_PAPER)), rel=1e-12)


def test_mass_density_form_equals_weight_density_form():
    rho = units.weight_density_to_mass_density(0.0415)
    assert td.wave_speed_from_density(E_PAPER, rho) == pytest.approx(
        td.wave_speed(E_PAPER, R_PAPER), rel=1e-14
    )


def test_wavelength_time_step_and_element_size():
    c, f = 55.9, 2500.0
    length = td.wavelength(c, f)
    assert length == pytest.approx(c / f, rel=1e-15)
    assert td.time_increment(length, c) == pytest.approx(1 / (32 * f), rel=1e-14)
    assert td.element_size(length) == pytest.approx(c / f / 16, rel=1e-15)


def test_paper_discretisation_example():
    d = td.discretise(td.wave_speed(E_PAPER, R_PAPER), 2500.0, 128, H_PAPER)
    assert d.time_step == pytest.approx(0.0125e-3, rel=1e-12)  # paper: 0.0125 ms
    assert d.nyquist == pytest.approx(40_000, rel=1e-12)  # paper: 40 kHz
    assert d.frequency_resolution == pytest.approx(625, rel=1e-12)  # paper: 625 Hz
    assert d.spectral_lines == 64  # paper: 64-line spectrum
    assert d.natural_frequencies[0] == pytest.approx(1833, abs=1)  # paper: 1,833 Hz
    # The paper picks 0.060 in elements, just above L/16 = 0.055 in.
    assert units.m_to_in(d.element_size) == pytest.approx(0.055, abs=0.0005)


def test_rod_frequencies_are_odd_harmonics():
    f = td.rod_natural_frequencies(100.0, 0.01, modes=4)
    np.testing.assert_allclose(f, [2500.0, 7500.0, 12500.0, 17500.0], rtol=1e-14)
    # A quarter wavelength fits the rod at the fundamental: h = (C/f1)/4.
    assert 100.0 / f[0] / 4 == pytest.approx(0.01, rel=1e-14)


def test_resolution_and_nyquist():
    assert td.frequency_resolution(1e-3, 1000) == pytest.approx(1.0, rel=1e-15)
    assert td.nyquist_frequency(1e-3) == pytest.approx(500.0, rel=1e-15)
    assert td.spectral_lines(129) == 64


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: td.wave_speed(-1.0, 1.0), r"modulus: must be > 0, got -1\.0 Pa"),
        (lambda: td.wave_speed(1.0, 0.0), r"weight_density: must be > 0, got 0\.0"),
        (lambda: td.wave_speed_from_density(1.0, math.nan), r"density: must be > 0, got nan"),
        (lambda: td.wavelength(55.9, 0.0), r"frequency: must be > 0, got 0\.0 Hz"),
        (lambda: td.frequency_resolution(1e-3, 1.5), r"steps: must be an integer >= 2, got 1\.5"),
        (lambda: td.rod_natural_frequencies(55.9, -0.01), r"tread_height: must be > 0"),
        (lambda: td.rod_natural_frequencies(55.9, 0.01, modes=0), r"modes: must be an integer in \[1, 1000\], got 0"),
        (lambda: td.rod_natural_frequencies(55.9, 0.01, modes=10**8), r"modes: must be an integer in \[1, 1000\]"),
        (lambda: td.rod_natural_frequencies(55.9, 1e-320),
         r"tread_height: 1e-320 m gives infinite natural frequencies"),
        (lambda: td.wave_speed_from_density(520.0, 1e-320),
         r"density: 1e-320 with modulus 520.0 Pa gives an infinite wave speed"),
        (lambda: td.discretise(55.9, steps=float("nan")), r"steps: must be an integer >= 2, got nan"),
        (lambda: td.wave_speed("soft", 1.0), r"modulus: expected a number, got 'soft'"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(TreadexError, match=message):
        call()
