"""A radiated-power proxy: the squared belt velocity near the patch times a radiation efficiency.

The sound power a vibrating surface radiates is ``P = ρ0·c0·σ·∫⟨v²⟩ dA`` [1]_, with
⟨v²⟩ the time mean square of the normal velocity and σ the radiation efficiency
(σ → 1 above the coincidence frequency). treadex takes the belt's radial velocity
over an arc of the belt centred on the patch, the whole width, and σ as a design
setting; the horn that the tire and the road form near the contact edges may add a
gain G_h [dB]. It is a proxy to rank treads, not a prediction of the sound field: the
radiation of a tire near the road is a boundary-element problem (docs/response.md).

References
----------
.. [1] L. Cremer, M. Heckl, B. A. T. Petersson, *Structure-Borne Sound*, 3rd ed.,
   Springer, 2005, the chapter on sound radiation from structures (radiation efficiency).
"""

import math

import numpy as np

#: Density of air at 20 °C and 101.325 kPa [kg/m³].
AIR_DENSITY = 1.204
#: Speed of sound in air at 20 °C, 331.3·sqrt(1 + 20/273.15) [m/s].
SOUND_SPEED = 343.2
#: Reference sound power of the level [W].
REFERENCE_POWER = 1e-12


def near_patch_velocity_integral(modes, velocity, length):
    """∫⟨v²⟩ dA over the arc |x| ≤ length/2 and the belt's width, at each line [m⁴/s²], (F,).

    Parameters
    ----------
    modes : core.response.modes.BeltModes
    velocity : numpy.ndarray
        Complex modal velocity amplitudes (peak), (F, L, C) [m/s per unit shape].
    length : float
        Arc length of the belt counted, centred on the patch [m].

    Notes
    -----
    The lateral shapes are orthogonal over the width, so the integral is
    ``Σ_l ∫Y_l²dy · ∫ ½|Σ_c X_c(x)·v_lc|² dx``; the arc integral is a Gauss-Legendre
    rule of enough points for the highest circumferential order kept.
    """
    length = min(float(length), modes.belt.circumference)
    arc_waves = modes.circumferential_orders.max() * length / modes.belt.circumference
    nodes, weights = np.polynomial.legendre.leggauss(int(4 * arc_waves) + 16)
    x = nodes * length / 2
    shapes = modes.circumferential_shapes(x)  # (G, C)
    along = velocity @ shapes.T  # (F, L, G)
    arc = 0.5 * (np.abs(along) ** 2 @ (weights * length / 2))  # (F, L)
    return arc @ modes.lateral_norm


def radiated_power(velocity_integral, efficiency=1.0, horn_gain_db=0.0):
    """Sound power P = ρ0·c0·σ·10^(G_h/10)·∫⟨v²⟩dA [W] [1]_.

    Parameters
    ----------
    velocity_integral : array_like
        ∫⟨v²⟩ dA [m⁴/s²].
    efficiency : float
        Radiation efficiency σ [-].
    horn_gain_db : float
        Horn-effect gain G_h [dB].
    """
    return AIR_DENSITY * SOUND_SPEED * efficiency * 10 ** (horn_gain_db / 10) * np.asarray(velocity_integral)


def coincidence_frequency(mass_per_area, bending_stiffness, sound_speed=SOUND_SPEED):
    """Coincidence frequency of a plate: f_c = c²/(2π)·sqrt(m''/B) [Hz] [1]_.

    There the free bending wave, of wavenumber k_B = (ω²·m''/B)^¼, travels at the speed
    of sound: k_B = ω/c. Well below it a plate radiates inefficiently (σ ≪ 1); σ tends to 1
    above it.

    Parameters
    ----------
    mass_per_area : float
        Mass per area m'' [kg/m²].
    bending_stiffness : float
        Bending stiffness B in the direction of the wave [N·m].
    sound_speed : float, default :data:`SOUND_SPEED`
        Speed of sound c [m/s].

    Returns
    -------
    float
        f_c [Hz].

    Examples
    --------
    >>> round(coincidence_frequency(12.0, 5.0)), round(coincidence_frequency(12.0, 1.0))  # the default belt
    (29042, 64939)
    """
    from .._checks import positive_scalar

    mass = positive_scalar("mass_per_area", mass_per_area, "kg/m^2")
    stiffness = positive_scalar("bending_stiffness", bending_stiffness, "N m")
    c = positive_scalar("sound_speed", sound_speed, "m/s")
    return c**2 / (2 * math.pi) * math.sqrt(mass / stiffness)


def power_level_db(power):
    """10·log10(P / 1 pW) [dB re 1e-12 W]; -inf for no power."""
    return 10 * math.log10(power / REFERENCE_POWER) if power > 0 else -math.inf
