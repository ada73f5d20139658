"""Contact with a rigid flat road: penalty normal pressure and Coulomb friction by return mapping.

The road is the rigid line y = y_road [m] above the body (the body lies below it), with outward
normal −y towards the body. At each quadrature point of the body's contact boundary, with current
position (x, y) = (X + u_x, Y + u_y) [m]:

- penetration g = y − y_road [m]; normal pressure t_N = ε_N ⟨g⟩ [Pa] (Macaulay bracket), acting on
  the body in −y;
- tangential traction t_T [Pa], acting on the body in −x: a trial stick state
  t_T* = t_T,n + ε_T (x − x_n) from the converged step n, then the return mapping of Coulomb's law
  |t_T| ≤ μ t_N: stick (t_T = t_T*) if |t_T*| ≤ μ t_N, else slip, t_T = μ t_N sign(t_T*). Points out of
  contact carry no traction and forget their history. μ = 0 is frictionless, μ = ∞ sticks.

ε_N and ε_T [Pa/m] are penalty stiffnesses; the penetration t_N/ε_N is the method's error and is
reported. The consistent tangent of the return mapping (Wriggers 2006, §10.3.3) is ∂t_T/∂u_x = ε_T
in stick and ∂t_T/∂u_y = μ ε_N sign(t_T*) in slip; it is not symmetric in slip.

References
----------
.. [1] P. Wriggers, *Computational Contact Mechanics*, 2nd ed., Springer 2006, §5.2 (penalty),
   §10.3 (return mapping of Coulomb friction).
.. [2] J. C. Simo, T. A. Laursen, "An augmented Lagrangian treatment of contact problems involving
   friction", Computers & Structures 42 (1992) 97-116.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError


def friction_coefficient(value):
    """μ as a float in [0, ∞] (``inf`` sticks), else TreadexError naming it."""
    try:
        mu = float(value)
    except (TypeError, ValueError):
        raise TreadexError(f"friction: expected a number >= 0 or inf, got {value!r}") from None
    if math.isnan(mu) or mu < 0:
        raise TreadexError(f"friction: must be >= 0 (inf: no slip), got {value!r}")
    return mu


@dataclass(frozen=True)
class ContactState:
    """Tractions and tangents of the road contact at the quadrature points (arrays (facets, points))."""

    normal: np.ndarray  #: t_N, normal pressure on the body, compression positive [Pa]
    tangential: np.ndarray  #: t_T, tangential traction, acting on the body in −x [Pa]
    d_normal_dy: np.ndarray  #: ∂t_N/∂u_y [Pa/m]
    d_tangential_dx: np.ndarray  #: ∂t_T/∂u_x [Pa/m]
    d_tangential_dy: np.ndarray  #: ∂t_T/∂u_y [Pa/m]
    slipping: np.ndarray  #: bool, in contact and sliding
    direction: np.ndarray  #: sign of the trial traction (the slip direction where sliding) [-]


def road_contact(x, y, road_y, previous_x, previous_tangential, friction, normal_penalty, tangential_penalty,
                 frozen=None):
    """Penalty normal pressure and Coulomb return mapping at quadrature points.

    Parameters
    ----------
    x, y : numpy.ndarray
        Current positions of the contact points [m].
    road_y : float
        Height of the road line [m].
    previous_x, previous_tangential : numpy.ndarray
        x [m] and t_T [Pa] at the last converged load step.
    friction : float
        Coulomb coefficient μ in [0, ∞] [-].
    normal_penalty, tangential_penalty : float
        ε_N and ε_T [Pa/m].
    frozen : (numpy.ndarray, numpy.ndarray), optional
        Stick/slip status (bool, slipping) and slip direction (±1) to keep instead of deciding them: the
        solver freezes them when Newton cycles between stick and slip at the slip front.

    Returns
    -------
    ContactState
    """
    gap = y - road_y
    touching = gap > 0
    normal = np.where(touching, normal_penalty * gap, 0.0)
    d_normal = np.where(touching, normal_penalty, 0.0)
    trial = np.where(touching, previous_tangential + tangential_penalty * (x - previous_x), 0.0)
    direction = np.sign(trial)
    if math.isinf(friction):
        slipping = np.zeros_like(touching)
    elif frozen is not None:
        slipping, direction = touching & frozen[0], np.where(frozen[0], frozen[1], direction)
    else:
        slipping = touching & (np.abs(trial) > friction * normal)
    mu = 0.0 if math.isinf(friction) else friction
    tangential = np.where(slipping, mu * normal * direction, trial)
    d_tx = np.where(touching & ~slipping, tangential_penalty, 0.0)
    d_ty = np.where(slipping, mu * normal_penalty * direction, 0.0)
    return ContactState(normal, tangential, d_normal, d_tx, d_ty, slipping, direction)
