"""The rotating belt seen from the patch: a load fixed on the material rolls past as a static deflection, the power
balance holds in the material frame, and a vanishing speed gives the belt that stands still."""

import math

import numpy as np
import pytest

from core.response.belt import Belt
from core.response.response import belt_response, field_response

RING = Belt(model="ring", radius=0.3, width=0.16, loss_factor=0.1)


def test_a_load_fixed_on_the_material_is_a_static_deflection_rolling_past():
    speed, order, grid, steps, force = 20.0, 5, 64, 512, 3.0
    spin = speed / RING.radius
    dt = 2 * math.pi / spin / steps  # one revolution
    t = np.arange(steps) * dt
    x = (np.arange(grid) - grid / 2) * RING.circumference / grid  # the whole circumference
    forces = force * np.cos(order * (x[None, :] + speed * t[:, None]) / RING.radius)[:, :, None]
    point = {"p": (0.05, 0.0)}
    rolling = field_response(forces, dt, x, [0.0], RING, point, 4000.0, 2000.0, rotation_speed=spin)
    v = np.abs(rolling.point_velocity["p"])
    # seen from the patch it passes at n·Ω, with the static receptance 1 / (M·ω_n²), M = m''·b·πR (a static load
    # loses nothing: the hysteretic η·sgn(ω) vanishes at ω = 0)
    assert v.argmax() == order and np.delete(v, order).max() < 1e-9 * v[order]
    mass = RING.mass_per_area * RING.width * math.pi * RING.radius
    natural = 2 * math.pi * float(rolling.modes.frequency[0, 2 * order - 1])
    static = 1 / (mass * natural**2)
    assert v[order] == pytest.approx(order * spin * static * force * grid / 2, rel=1e-9)
    # nothing vibrates in the material frame: the forces put no power in
    assert np.abs(rolling.input_power).max() < 1e-9 * v[order] ** 2 * mass
    # the belt that stands still sees a travelling load at n·Ω instead: another amplitude, and input power
    still = field_response(forces, dt, x, [0.0], RING, point, 4000.0, 2000.0)
    dynamic = 1 / abs(mass * (natural**2 * (1 + 1j * RING.loss_factor) - (order * spin) ** 2))
    assert abs(still.point_velocity["p"][order]) == pytest.approx(order * spin * dynamic * force * grid / 2, rel=1e-9)
    assert still.input_power.sum() > 0


def test_the_power_balance_holds_in_the_material_frame(coarse_roll):
    pattern = coarse_roll.pattern
    belt = Belt(radius=pattern.circumferential_length / (2 * np.pi), width=0.16)
    rolling = belt_response(coarse_roll.result, belt, 4000.0, 2000.0, rotation=True)
    assert rolling.rotation_speed == pytest.approx(coarse_roll.kinematics.speed / belt.radius)
    assert rolling.input_power.sum() > 0
    np.testing.assert_allclose(rolling.input_power, rolling.dissipated_power, rtol=1e-9,
                               atol=1e-12 * rolling.dissipated_power.max())


def test_a_vanishing_rotation_is_the_belt_standing_still(coarse_roll):
    from core.response.forcing import rolled_modal_forces
    from core.response.modes import belt_modes
    from core.response.response import modal_response, patch_points

    belt = Belt(radius=coarse_roll.pattern.circumferential_length / (2 * np.pi), width=0.16)
    modes = belt_modes(belt, 3000.0)
    forces = rolled_modal_forces(coarse_roll.result, modes)
    points = patch_points(coarse_roll.result)
    dt = coarse_roll.kinematics.time_step
    still = modal_response(forces, dt, modes, points, 2000.0)
    creeping = modal_response(forces, dt, modes, points, 2000.0, rotation_speed=1e-9)
    scale = np.abs(still.modal_displacement).max()
    np.testing.assert_allclose(creeping.modal_displacement, still.modal_displacement, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(creeping.input_power, still.input_power, rtol=1e-6, atol=1e-9 * still.input_power.max())
