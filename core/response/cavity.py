"""The tire's air cavity: the frequency of its first acoustic mode around the circumference.

The air in the torus between the rim and the belt has its first resonance where a sound
wave fits once around the mean circumference of the cavity, L = π·(R_o + R_i): f = c/L
[1]_. It lies at some 200-230 Hz for a passenger tire and shows in its spindle forces;
the belt model of :mod:`core.response` has no cavity (docs/response.md).

References
----------
.. [1] T. Sakata, H. Morimura, H. Ide, "Effects of tire cavity resonance on vehicle road
   noise", *Tire Science and Technology* 18 (1990) 68-79.
"""

import math

from .._checks import positive_scalar
from ..errors import TreadexError
from .radiation import SOUND_SPEED


def cavity_frequency(outer_radius, inner_radius, sound_speed=SOUND_SPEED):
    """First circumferential acoustic mode of the tire cavity: f = c / (π·(R_o + R_i)) [Hz].

    Parameters
    ----------
    outer_radius : float
        Outer radius R_o of the cavity, the belt's inner surface [m].
    inner_radius : float
        Inner radius R_i of the cavity, the rim's [m]; below ``outer_radius``.
    sound_speed : float, default :data:`core.response.radiation.SOUND_SPEED`
        Speed of sound in the cavity's air c [m/s] (343.2 m/s: air at 20 °C).

    Returns
    -------
    float
        The frequency whose wavelength is the cavity's mean circumference [Hz].

    Examples
    --------
    >>> round(cavity_frequency(0.3159, 16 * 0.0254 / 2), 1)   # 205/55R16: the belt radius and the 16 in rim
    210.4
    """
    outer = positive_scalar("outer_radius", outer_radius, "m")
    inner = positive_scalar("inner_radius", inner_radius, "m")
    if inner >= outer:
        raise TreadexError(f"inner_radius: must lie below the outer radius {outer:g} m, got {inner!r} m")
    return positive_scalar("sound_speed", sound_speed, "m/s") / (math.pi * (outer + inner))
