"""The forced response: power balance, a single tone, the spindle force and radiation against brute-force integrals,
the histories' scaling, and the convergence with the mode count."""

import math

import numpy as np
import pytest

from core.grid import patch_coordinates
from core.response.belt import Belt
from core.response.radiation import AIR_DENSITY, SOUND_SPEED
from core.response.response import Radiation, belt_response, field_response


@pytest.fixture(scope="module")
def rolled(coarse_roll):
    pattern = coarse_roll.pattern
    belt = Belt(radius=pattern.circumferential_length / (2 * np.pi), width=0.16)
    return belt_response(coarse_roll.result, belt, 4000.0, 2000.0, radiation=Radiation(0.3, 0.8, 3.0))


def test_input_power_is_the_power_dissipated_through_the_loss_factor(rolled, coarse_roll):
    assert rolled.input_power.sum() > 0
    np.testing.assert_allclose(rolled.input_power, rolled.dissipated_power, rtol=1e-9,
                               atol=1e-12 * rolled.dissipated_power.max())
    # and from the element forces and the belt's velocity under each element (not from the modal forces)
    result = coarse_roll.result
    s = result.setup
    x, y = patch_coordinates(s.G.shape, s.dx, s.dy)
    forces = np.fft.rfft(result.frames(0, result.kinematics.steps) * s.area, axis=0)[: rolled.frequency.size]
    amplitude = forces * (2.0 / result.kinematics.steps)
    amplitude[0] = 0.0
    shapes = rolled.modes.shapes(np.repeat(x, y.size), np.tile(y, x.size))  # (elements, L, C)
    velocity = rolled.modal_velocity.reshape(rolled.frequency.size, -1) @ shapes.reshape(shapes.shape[0], -1).T
    element_power = 0.5 * np.real(np.conj(-amplitude.reshape(amplitude.shape[0], -1)) * velocity).sum(axis=1)
    np.testing.assert_allclose(element_power, rolled.dissipated_power, rtol=1e-8,
                               atol=1e-10 * rolled.dissipated_power.max())


def test_a_single_harmonic_patch_force_responds_only_at_its_frequency():
    steps, dt, line = 512, 1 / 10240.0, 23  # 460 Hz, on a line
    t = np.arange(steps) * dt
    forces = np.zeros((steps, 3, 3))
    forces[:, 1, 2] = 40.0 * np.sin(2 * np.pi * line / (steps * dt) * t)
    x, y = np.array([0.01, 0.0, -0.01]), np.array([-0.02, 0.0, 0.02])
    belt = Belt(radius=0.3, width=0.16)
    points = {"leading": (0.06, 0.0), "centre": (0.0, 0.0)}
    response = field_response(forces, dt, x, y, belt, points, 4000.0, 2000.0)
    for name in points:
        v = np.abs(response.point_velocity[name])
        assert v[line] > 0
        assert np.delete(v, line).max() < 1e-12 * v[line]
        spectrum = response.velocity_spectrum(name)
        # the band-limited history keeps the line's amplitude (a boxcar spectrum of a line: exact)
        assert spectrum.values[line] == pytest.approx(v[line], rel=1e-9)
        assert np.delete(spectrum.values, line).max() < 1e-9 * v[line]
    # its amplitude is the point receptance times iω times the force (pressing inwards: −40 N)
    from core.response.receptance import point_receptance

    f = line / (steps * dt)
    expected = 2j * np.pi * f * point_receptance(response.modes, [f], points["leading"], (0.0, 0.02))[0] * (-40.0)
    assert abs(response.point_velocity["leading"][line]) == pytest.approx(abs(expected), rel=1e-9)
    assert np.abs(response.spindle_force).argmax() == line


def test_the_spindle_force_is_the_foundation_force_integrated_over_the_belt(rolled):
    modes, belt = rolled.modes, rolled.belt
    count = 4 * int(modes.circumferential_orders.max()) + 8
    theta = np.arange(count) * 2 * math.pi / count
    nodes, weights = np.polynomial.legendre.leggauss(80)
    y, wy = nodes * belt.width / 2, weights * belt.width / 2
    X, Y = modes.circumferential_shapes(theta * belt.radius), modes.lateral_shapes(y)
    w = np.einsum("flc,gc,hl->fgh", rolled.modal_displacement, X, Y, optimize=True)  # displacement on the belt
    area = belt.radius * (2 * math.pi / count) * wy[None, :]
    stiffness = belt.foundation * (1 + 1j * belt.loss(rolled.frequency))
    vertical = stiffness * np.einsum("fgh,gh->f", w, np.cos(theta)[:, None] * area)
    forward = stiffness * np.einsum("fgh,gh->f", w, np.sin(theta)[:, None] * area)
    scale = np.abs(vertical).max()
    np.testing.assert_allclose(rolled.spindle_force, vertical, atol=1e-9 * scale)
    np.testing.assert_allclose(rolled.spindle_force_longitudinal, forward, atol=1e-9 * scale)
    assert rolled.spindle_force_peak == float(rolled.frequency[np.abs(vertical[1:]).argmax() + 1])


def test_the_radiated_power_proxy_is_the_squared_velocity_near_the_patch(rolled):
    modes, belt = rolled.modes, rolled.belt
    x = (np.arange(1200) + 0.5) / 1200 * 0.3 - 0.15  # midpoints of the 0.3 m arc
    nodes, weights = np.polynomial.legendre.leggauss(80)
    y, wy = nodes * belt.width / 2, weights * belt.width / 2
    v = np.einsum("flc,gc,hl->fgh", rolled.modal_velocity, modes.circumferential_shapes(x), modes.lateral_shapes(y),
                  optimize=True)
    mean_square = 0.5 * np.einsum("fgh,h->f", np.abs(v) ** 2, wy) * (0.3 / 1200)
    expected = AIR_DENSITY * SOUND_SPEED * 0.8 * 10 ** 0.3 * mean_square
    np.testing.assert_allclose(rolled.radiated_power, expected, rtol=1e-4)
    assert rolled.radiated_power_level == pytest.approx(10 * math.log10(expected.sum() / 1e-12), abs=1e-3)


def test_levels_are_the_band_sums_of_the_point_velocity(rolled):
    levels = rolled.velocity_levels("leading")
    assert levels.centre.max() == 2000.0 and levels.reference == 1e-9
    line_power = 0.5 * np.abs(rolled.point_velocity["leading"]) ** 2  # mean square of each line
    assert levels.mean_square.sum() == pytest.approx(line_power[rolled.frequency >= levels.centre[0] / 2**(1/6)].sum(),
                                                     rel=1e-9)
    overall = np.mean([rolled.velocity_levels(p).mean_square.sum() for p in rolled.points])
    assert rolled.overall_velocity_level == pytest.approx(10 * math.log10(overall / 1e-18))


def test_the_outputs_converge_with_the_mode_count(coarse_roll):
    pattern = coarse_roll.pattern
    belt = Belt(radius=pattern.circumferential_length / (2 * np.pi), width=0.16)
    outputs = []
    for cutoff in (2000.0, 4000.0, 8000.0):
        r = belt_response(coarse_roll.result, belt, cutoff, 2000.0)
        outputs.append((r.overall_velocity_level, r.radiated_power_level, r.modes.count))
    assert outputs[0][2] < outputs[1][2] < outputs[2][2]
    # the patch spreads the load: doubling the default cutoff (4 kHz) changes the outputs by less than 0.1 dB
    assert abs(outputs[2][0] - outputs[1][0]) < 0.1
    assert abs(outputs[2][1] - outputs[1][1]) < 0.1
