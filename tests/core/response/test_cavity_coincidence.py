"""The air cavity's first mode and the belt's coincidence frequencies, against their closed forms."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from core.errors import TreadexError
from core.response import Belt, cavity_frequency, coincidence_frequency
from core.response.radiation import SOUND_SPEED


@given(mass=st.floats(0.1, 100.0), stiffness=st.floats(1e-2, 1e3))
def test_at_coincidence_the_bending_wave_travels_at_the_speed_of_sound(mass, stiffness):
    omega = 2 * math.pi * coincidence_frequency(mass, stiffness)
    bending_wavenumber = (omega**2 * mass / stiffness) ** 0.25  # free bending wave of the plate
    assert bending_wavenumber == pytest.approx(omega / SOUND_SPEED, rel=1e-12)


def test_a_steel_plate_of_1_mm_coincides_at_about_12_khz():
    # Cremer-Heckl: f_c = c²·√12 / (2π·c_L·h), c_L = sqrt(E / (ρ(1 − ν²))); about 12 kHz for 1 mm of steel
    E, rho, nu, h = 210e9, 7850.0, 0.3, 1e-3
    bending = E * h**3 / (12 * (1 - nu**2))
    c_l = math.sqrt(E / (rho * (1 - nu**2)))
    expected = SOUND_SPEED**2 * math.sqrt(12) / (2 * math.pi * c_l * h)
    assert coincidence_frequency(rho * h, bending) == pytest.approx(expected, rel=1e-12)
    assert 11e3 < expected < 13e3


def test_the_default_belt_coincides_far_above_the_band():
    belt = Belt()
    along = coincidence_frequency(belt.mass_per_area, belt.bending_x)
    across = coincidence_frequency(belt.mass_per_area, belt.bending_y)
    assert along == pytest.approx(29e3, rel=0.01) and across == pytest.approx(65e3, rel=0.01)


def test_the_cavity_mode_fits_one_wavelength_in_the_mean_circumference():
    outer, inner = 0.3159, 16 * 0.0254 / 2  # 205/55R16: the default belt's radius, a 16 in rim
    f = cavity_frequency(outer, inner)
    assert SOUND_SPEED / f == pytest.approx(2 * math.pi * (outer + inner) / 2, rel=1e-12)
    assert 200 < f < 230  # measured on passenger tires
    assert cavity_frequency(1.0, 1.0 - 1e-9) == pytest.approx(SOUND_SPEED / (2 * math.pi), rel=1e-8)  # a thin ring


def test_a_cavity_inside_out_is_refused():
    with pytest.raises(TreadexError, match="inner_radius: must lie below the outer radius 0.2 m, got 0.3 m"):
        cavity_frequency(0.2, 0.3)
