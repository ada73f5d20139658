"""The modal sum's point receptances against the closed form of a tensioned beam on a foundation; reciprocity.

The closed form: per lateral order l, the plate equation is a beam equation around
the circumference, A·g'''' − C·g'' + E·g = δ, with A = (1 + iη)·B_x,
C = (1 + iη)·(T_x + 2·B_xy·k_y²), E = (1 + iη)·(B_y·k_y⁴ + T_y·k_y² + s) − m''·ω².
Its Green's function on the infinite line is ``g(x) = i·Σ e^{iκ|x|}/D'(κ)`` over the
two roots of D(k) = A·k⁴ + C·k² + E in the upper half plane; on the periodic belt
of length L the images sum to ``i·Σ (e^{iκx} + e^{iκ(L−x)}) / ((1 − e^{iκL})·D'(κ))``.
The plate's point receptance is Σ_l Y_l(y)·Y_l(y0)/∫Y_l²dy · g_l(x − x0).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.response.belt import Belt
from core.response.modes import belt_modes
from core.response.receptance import point_receptance
from core.response.response import field_response

BELT = Belt(radius=0.3, width=0.16, loss_factor=0.08)


def periodic_green(belt, frequency, ky, x):
    """Closed-form periodic Green's function of the tensioned beam on a foundation [m/N per m of width]."""
    damping = 1 + 1j * belt.loss_factor
    a = damping * belt.bending_x
    c = damping * (belt.tension_x + 2 * belt.bending_xy * ky**2)
    e = damping * (belt.bending_y * ky**4 + belt.tension_y * ky**2 + belt.foundation) \
        - belt.mass_per_area * (2 * math.pi * frequency) ** 2
    squares = np.roots([a, c, e])  # κ² of A·κ⁴ + C·κ² + E = 0
    total = 0.0
    length = 2 * math.pi * belt.radius
    for square in squares:
        kappa = np.sqrt(complex(square))
        kappa = kappa if kappa.imag > 0 else -kappa
        slope = 4 * a * kappa**3 + 2 * c * kappa
        total += 1j * (np.exp(1j * kappa * x) + np.exp(1j * kappa * (length - x))) / (
            (1 - np.exp(1j * kappa * length)) * slope)
    return total


@pytest.mark.parametrize("model", ["ring", "plate"])
@pytest.mark.parametrize("frequency", [60.0, 95.0, 430.0, 1210.0])
def test_driving_point_receptance_converges_to_the_closed_form(model, frequency):
    belt = Belt(**{**BELT.__dict__, "model": model})
    point = (0.021, 0.013)
    errors = []
    for cutoff in (1e4, 3e4, 1e5):  # the modes above the cutoff add a quasi-static tail: it shrinks with the cutoff
        modes = belt_modes(belt, cutoff)
        summed = point_receptance(modes, [frequency], point, point)[0]
        ky = np.pi * modes.lateral_orders / belt.width if model == "plate" else np.zeros(1)
        lateral = modes.lateral_shapes([point[1]])[0] ** 2 / modes.lateral_norm
        closed = sum(w * periodic_green(belt, frequency, k, 0.0) for w, k in zip(lateral, ky))
        errors.append(abs(summed - closed) / abs(closed))
    assert errors[-1] < 5e-3
    assert errors[0] > 2 * errors[1] > 4 * errors[2]


def test_transfer_receptance_is_the_closed_form_away_from_the_force():
    modes = belt_modes(BELT, 3e4)
    force, response = (0.0, 0.0), (0.35, -0.04)  # 0.35 m along the arc, 40 mm to the side
    summed = point_receptance(modes, [310.0], response, force)[0]
    ky = np.pi * modes.lateral_orders / BELT.width
    lateral = modes.lateral_shapes([response[1]])[0] * modes.lateral_shapes([force[1]])[0] / modes.lateral_norm
    closed = sum(w * periodic_green(BELT, 310.0, k, 0.35) for w, k in zip(lateral, ky))
    assert summed == pytest.approx(closed, rel=1e-4)


@settings(max_examples=15, deadline=None)
@given(xa=st.floats(-0.06, 0.06), ya=st.floats(-0.07, 0.07), xb=st.floats(-0.06, 0.06), yb=st.floats(-0.07, 0.07),
       line=st.integers(3, 40))
def test_reciprocity_force_at_a_seen_at_b_is_force_at_b_seen_at_a(xa, ya, xb, yb, line):
    # through the whole forced-response path: a harmonic force on a 2 x 2 grid of points, read at the other one
    steps, dt = 256, 1 / 12800.0
    t = np.arange(steps) * dt
    tone = 25.0 * np.cos(2 * np.pi * line / (steps * dt) * t + 0.3)
    points = {"a": (xa, ya), "b": (xb, yb)}
    responses = []
    for where in ((0, 0), (1, 1)):
        forces = np.zeros((steps, 2, 2))
        forces[:, where[0], where[1]] = tone
        responses.append(field_response(forces, dt, [xa, xb], [ya, yb], BELT, points, 3000.0, 2000.0))
    at_b = responses[0].point_velocity["b"][line]
    at_a = responses[1].point_velocity["a"][line]
    assert at_b == pytest.approx(at_a, rel=1e-9, abs=1e-15)
