"""The treadless tire's belt: Kropp's tensioned orthotropic plate on an elastic foundation, and the ring.

The belt is unrolled into a plate of length 2πR (periodic) and width b (simply
supported at the lateral edges). Its radial displacement w obeys Kropp's plate
equation [1]_

    m''·∂²w/∂t² + B_x·∂⁴w/∂x⁴ + 2·B_xy·∂⁴w/∂x²∂y² + B_y·∂⁴w/∂y⁴ − T_x·∂²w/∂x² − T_y·∂²w/∂y² + s·w = p(x, y, t),

with every stiffness term multiplied by (1 + iη) in the frequency domain (a
hysteretic loss factor η). The ring is the laterally uniform belt: one lateral
shape, k_y = 0.

The default parameters of :class:`core.design.BeltDesign` are *not* a published
parameter set: the published tables (Kropp 1989 [1]_, Le Bot et al. 2018 [2]_)
could not be read here. They are chosen so that the lowest mode lies at 80-100 Hz,
where passenger tires are measured (see docs/response.md).

References
----------
.. [1] W. Kropp, "Structure-borne sound on a smooth tyre", Applied Acoustics 26 (1989)
   181-192, doi:10.1016/0003-682X(89)90051-0.
.. [2] A. Le Bot, G. Duval, P. Klein, J. Lelong, "Analytical solution for bending
   vibration of a thin-walled cylinder rolling on a time-varying force", R. Soc. open
   sci. 5 (2018) 180639, doi:10.1098/rsos.180639 (the same plate, closed-form modes).
"""

import math
from dataclasses import dataclass, fields

import numpy as np

from ..errors import TreadexError

#: Belt models: the orthotropic plate and the laterally uniform ring.
MODELS = ("plate", "ring")


@dataclass(frozen=True)
class Belt:
    """The parameters of the belt model, SI.

    Attributes
    ----------
    model : str
        "plate" (lateral modes sin(mπy/b), m = 1, 2, …) or "ring" (one uniform lateral shape, k_y = 0).
    radius : float
        Belt radius R [m]; the circumference 2πR is the plate's periodic length.
    width : float
        Belt width b [m] (simply supported lateral edges).
    mass_per_area : float
        Mass per area m'' [kg/m²].
    bending_x, bending_y, bending_xy : float
        Bending stiffnesses B_x (circumferential), B_y (lateral) and B_xy [N·m].
    tension_x, tension_y : float
        Membrane tensions T_x, T_y from the inflation pressure [N/m].
    foundation : float
        Foundation stiffness per area s (sidewalls and air) [N/m³].
    loss_factor : float
        Loss factor η at ``loss_reference_frequency`` [-].
    loss_exponent : float
        η(f) = η·(f / f_ref)^exponent; 0 keeps η constant [-].
    loss_reference_frequency : float
        f_ref of the loss law [Hz].
    """

    model: str = "plate"
    radius: float = 0.316
    width: float = 0.16
    mass_per_area: float = 12.0
    bending_x: float = 5.0
    bending_y: float = 1.0
    bending_xy: float = 1.0
    tension_x: float = 3.0e4
    tension_y: float = 7.3e3
    foundation: float = 1.0e6
    loss_factor: float = 0.1
    loss_exponent: float = 0.0
    loss_reference_frequency: float = 1000.0

    def __post_init__(self):
        if self.model not in MODELS:
            raise TreadexError(f"belt.model: {self.model!r} is not one of {', '.join(MODELS)}")
        positive = ("radius", "width", "mass_per_area", "loss_factor", "loss_reference_frequency")
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "model":
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise TreadexError(f"belt.{f.name}: expected a finite number, got {value!r}")
            if f.name in positive and value <= 0:
                raise TreadexError(f"belt.{f.name}: must be > 0, got {value!r}")
            if f.name not in positive and f.name != "loss_exponent" and value < 0:  # stiffnesses and tensions
                raise TreadexError(f"belt.{f.name}: must be >= 0, got {value!r}")

    @property
    def circumference(self):
        """2πR [m]."""
        return 2 * math.pi * self.radius

    def loss(self, frequency):
        """Loss factor η(f) [-] at ``frequency`` [Hz] (η at f = 0 is η(f_ref) when the exponent is 0, else 0 or ∞)."""
        f = np.asarray(frequency, float)
        if self.loss_exponent == 0:
            return np.full_like(f, self.loss_factor)
        with np.errstate(divide="ignore"):
            return self.loss_factor * (f / self.loss_reference_frequency) ** self.loss_exponent

    def as_dict(self):
        """Every parameter in SI under the command line's JSON keys."""
        return {
            "radius_m": self.radius, "width_m": self.width, "mass_per_area_kg_m2": self.mass_per_area,
            "bending_x_nm": self.bending_x, "bending_y_nm": self.bending_y, "bending_xy_nm": self.bending_xy,
            "tension_x_n_m": self.tension_x, "tension_y_n_m": self.tension_y, "foundation_n_m3": self.foundation,
            "loss_factor": self.loss_factor,
        }


def circumferential_wavenumber(belt, n):
    """k_x = n / R [rad/m] of circumferential order n (n = 0, 1, …) [1]_."""
    return np.asarray(n, float) / belt.radius


def lateral_wavenumber(belt, m):
    """k_y [rad/m] of lateral order m: m·π/b for the plate (m = 1, 2, …), 0 for the ring (m = 0)."""
    m = np.asarray(m, float)
    if belt.model == "ring":
        return np.zeros_like(m)
    return m * math.pi / belt.width


def plate_stiffness(belt, kx, ky):
    """The belt's stiffness per area at wavenumbers (k_x, k_y), Kropp's plate [1]_ [N/m³].

    ``B_x·k_x⁴ + 2·B_xy·k_x²·k_y² + B_y·k_y⁴ + T_x·k_x² + T_y·k_y² + s``.

    Parameters
    ----------
    belt : Belt
    kx, ky : array_like
        Circumferential and lateral wavenumbers [rad/m].

    Returns
    -------
    numpy.ndarray
        Stiffness per area [N/m³], broadcast over ``kx`` and ``ky``.
    """
    kx2, ky2 = np.asarray(kx, float) ** 2, np.asarray(ky, float) ** 2
    return (belt.bending_x * kx2**2 + 2 * belt.bending_xy * kx2 * ky2 + belt.bending_y * ky2**2
            + belt.tension_x * kx2 + belt.tension_y * ky2 + belt.foundation)


def natural_frequency(belt, n, m):
    """Natural frequency of mode (n, m) [Hz], Kropp's plate [1]_.

    ``m''·ω² = B_x·k_x⁴ + 2·B_xy·k_x²·k_y² + B_y·k_y⁴ + T_x·k_x² + T_y·k_y² + s``.

    Parameters
    ----------
    belt : Belt
    n : array_like of int
        Circumferential orders (k_x = n/R).
    m : array_like of int
        Lateral orders (k_y = mπ/b; 0 for the ring).

    Returns
    -------
    numpy.ndarray
        f = ω / 2π [Hz].

    Examples
    --------
    >>> belt = Belt(model="ring", foundation=4e6, mass_per_area=10.0, tension_x=0.0, bending_x=0.0)
    >>> round(float(natural_frequency(belt, 0, 0)), 3)    # sqrt(s / m'') / 2π
    100.658
    """
    stiffness = plate_stiffness(belt, circumferential_wavenumber(belt, n), lateral_wavenumber(belt, m))
    return np.sqrt(stiffness / belt.mass_per_area) / (2 * math.pi)
