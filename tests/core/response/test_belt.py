"""The belt's natural frequencies against Kropp's equation worked by hand, the ring as k_y = 0, and bad input."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import TreadexError
from core.response.belt import Belt, natural_frequency, plate_stiffness

BELT = Belt(radius=0.3, width=0.15, mass_per_area=11.0, bending_x=6.0, bending_y=2.0, bending_xy=1.5,
            tension_x=4e4, tension_y=8e3, foundation=1.2e6)


@pytest.mark.parametrize("n, m", [(0, 1), (1, 1), (7, 1), (3, 4), (25, 9)])
def test_natural_frequency_is_kropps_equation(n, m):
    kx, ky = n / 0.3, m * math.pi / 0.15  # k_x = n/R, k_y = m·π/b
    stiffness = 6.0 * kx**4 + 2 * 1.5 * kx**2 * ky**2 + 2.0 * ky**4 + 4e4 * kx**2 + 8e3 * ky**2 + 1.2e6
    expected = math.sqrt(stiffness / 11.0) / (2 * math.pi)
    assert float(natural_frequency(BELT, n, m)) == pytest.approx(expected, rel=1e-13)


def test_the_ring_is_the_plate_without_lateral_wavenumber():
    ring = Belt(**{**BELT.__dict__, "model": "ring"})
    n = np.arange(30)
    kx = n / 0.3
    expected = np.sqrt((6.0 * kx**4 + 4e4 * kx**2 + 1.2e6) / 11.0) / (2 * math.pi)
    np.testing.assert_allclose(natural_frequency(ring, n, 0), expected, rtol=1e-13)
    # the ring's breathing mode is the foundation's mass-spring frequency sqrt(s/m'')/2π
    assert float(natural_frequency(ring, 0, 0)) == pytest.approx(math.sqrt(1.2e6 / 11.0) / (2 * math.pi))


def test_the_default_belt_has_its_lowest_mode_where_passenger_tires_are_measured():
    from core import Design, simulate

    simulation = simulate(Design().replace({"tread.element_size": 4e-3, "road.kind": "smooth",
                                            "analysis.upper_frequency": 1500.0}), warn=False)
    pattern = simulation.pattern
    belt = Design().belt.parameters(pattern.circumferential_length, pattern.width)
    orders = np.arange(60)
    lowest = min(float(natural_frequency(belt, orders, m).min()) for m in range(1, 10))
    assert 80.0 <= lowest <= 100.0  # the 80-100 Hz measured on passenger tires (issue 18)


@settings(max_examples=40, deadline=None)
@given(n=st.integers(0, 200), m=st.integers(1, 60))
def test_the_frequency_grows_with_both_orders(n, m):
    # every term of the stiffness is non-negative and grows with |k_x| and |k_y|
    f = float(natural_frequency(BELT, n, m))
    assert float(natural_frequency(BELT, n + 1, m)) > f
    assert float(natural_frequency(BELT, n, m + 1)) > f
    assert float(plate_stiffness(BELT, n / 0.3, m * math.pi / 0.15)) >= BELT.foundation


@pytest.mark.parametrize("changes, message", [
    ({"model": "shell"}, "belt.model: 'shell' is not one of plate, ring"),
    ({"radius": 0.0}, "belt.radius: must be > 0, got 0.0"),
    ({"tension_x": -1.0}, "belt.tension_x: must be >= 0, got -1.0"),
    ({"foundation": float("nan")}, "belt.foundation: expected a finite number, got nan"),
])
def test_bad_parameters_are_refused_naming_them(changes, message):
    with pytest.raises(TreadexError) as caught:
        Belt(**changes)
    assert str(caught.value) == message


def test_a_frequency_dependent_loss_factor_follows_its_power_law():
    belt = Belt(loss_factor=0.1, loss_exponent=-0.5, loss_reference_frequency=400.0)
    np.testing.assert_allclose(belt.loss([100.0, 400.0, 1600.0]), [0.2, 0.1, 0.05])
    assert Belt(loss_factor=0.12).loss([5.0, 5000.0]).tolist() == [0.12, 0.12]
