"""The mode set: orthogonal shapes whose norms are the modal masses, and exactly the modes below the cutoff."""

import itertools
import math

import numpy as np
import pytest

from core.errors import TreadexError
from core.response.belt import Belt, natural_frequency
from core.response.modes import belt_modes

BELT = Belt(radius=0.3, width=0.16)


@pytest.mark.parametrize("model", ["plate", "ring"])
def test_shapes_are_orthogonal_with_the_modal_norms(model):
    modes = belt_modes(Belt(model=model, radius=0.3, width=0.16), 900.0)
    # quadrature exact for these trigonometric products: uniform around the circumference, Gauss across
    count = 4 * int(modes.circumferential_orders.max()) + 8
    x = np.arange(count) * (2 * math.pi * 0.3) / count
    nodes, weights = np.polynomial.legendre.leggauss(64)
    y, wy = nodes * 0.08, weights * 0.08
    X, Y = modes.circumferential_shapes(x), modes.lateral_shapes(y)
    gram_x = X.T @ X * (x[1] - x[0])
    gram_y = Y.T @ (Y * wy[:, None])
    np.testing.assert_allclose(gram_x, np.diag(modes.circumferential_norm), atol=1e-9)
    np.testing.assert_allclose(gram_y, np.diag(modes.lateral_norm), atol=1e-9)
    expected_mass = BELT.mass_per_area * np.outer(np.diag(gram_y), np.diag(gram_x))
    np.testing.assert_allclose(modes.modal_mass, expected_mass, rtol=1e-9)


def test_the_kept_modes_are_every_mode_below_the_cutoff():
    cutoff = 1500.0
    modes = belt_modes(BELT, cutoff)
    expected = {(n, m) for n, m in itertools.product(range(300), range(1, 100))
                if natural_frequency(BELT, n, m) <= cutoff}
    kept = set()
    for lateral, circumferential in zip(*np.nonzero(modes.kept)):
        kept.add((int(modes.circumferential_orders[circumferential]), int(modes.lateral_orders[lateral])))
    assert kept == expected
    # each order n > 0 has a cos and a sin shape
    assert modes.count == sum(1 if n == 0 else 2 for n, _ in expected)


def test_the_natural_frequency_table_is_sorted_and_below_the_limit():
    modes = belt_modes(BELT, 3000.0)
    table = modes.natural_frequencies(2000.0)
    f = [row["f"] for row in table]
    assert f == sorted(f) and max(f) < 2000.0
    assert table[0]["n"] == 0 and table[0]["m"] == 1
    assert all(row["f"] == pytest.approx(float(natural_frequency(BELT, row["n"], row["m"]))) for row in table[:20])


def test_a_cutoff_below_the_lowest_mode_is_refused():
    with pytest.raises(TreadexError, match=r"belt.mode_cutoff: 50 Hz lies below the lowest mode"):
        belt_modes(BELT, 50.0)
