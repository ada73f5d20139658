"""The fast modal projection of a roll against the direct one on its force frames (the oracle), and bad patches."""

import numpy as np
import pytest

from core.errors import TreadexError
from core.grid import patch_coordinates
from core.response.belt import Belt
from core.response.forcing import field_modal_forces, rolled_modal_forces
from core.response.modes import belt_modes


def direct_modal_forces(result, modes):
    """Oracle: Q_r(k) = −Σ_ij φ_r(x_i, y_j)·P_ij(k)·A on every frame, one step at a time."""
    s = result.setup
    x, y = patch_coordinates(s.G.shape, s.dx, s.dy)
    shapes = modes.shapes(np.repeat(x, y.size), np.tile(y, x.size))  # (n·m, L, C)
    out = np.empty((result.kinematics.steps, *modes.kept.shape))
    for k in range(result.kinematics.steps):
        forces = result.frame(k).ravel() * s.area
        out[k] = -np.tensordot(forces, shapes, axes=(0, 0))
    return out


@pytest.mark.parametrize("model", ["plate", "ring"])
def test_the_fast_projection_is_the_direct_one(coarse_roll, model):
    pattern = coarse_roll.pattern
    belt = Belt(model=model, radius=pattern.circumferential_length / (2 * np.pi), width=pattern.width)
    modes = belt_modes(belt, 2500.0)
    fast = rolled_modal_forces(coarse_roll.result, modes)
    direct = direct_modal_forces(coarse_roll.result, modes)
    scale = np.abs(direct).max()
    np.testing.assert_allclose(fast, direct, rtol=0, atol=1e-10 * scale)
    # the n = 0 shape of the ring is 1: its modal force is minus the wheel load at every step (Eq. 5)
    if model == "ring":
        np.testing.assert_allclose(fast[:, 0, 0], -coarse_roll.result.setup.load, rtol=1e-9)


def test_a_field_projection_is_the_sum_over_its_elements():
    modes = belt_modes(Belt(radius=0.3, width=0.16), 1200.0)
    rng = np.random.default_rng(4)
    x, y = np.array([-0.01, 0.0, 0.02]), np.array([-0.05, 0.03])
    forces = rng.normal(size=(7, 3, 2))
    expected = np.zeros((7, *modes.kept.shape))
    for i in range(3):
        for j in range(2):
            expected -= forces[:, i, j, None, None] * modes.shapes(x[i], y[j])[0][None]
    np.testing.assert_allclose(field_modal_forces(forces, x, y, modes), expected, atol=1e-12)


def test_a_patch_wider_than_the_belt_is_refused(coarse_roll):
    belt = Belt(radius=0.3, width=0.1)  # the default patch is 140 mm wide
    with pytest.raises(TreadexError, match=r"belt.width: 100 mm is narrower than the loaded patch"):
        rolled_modal_forces(coarse_roll.result, belt_modes(belt, 1000.0))
