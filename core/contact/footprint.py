"""Global pressure distribution G of a rolling treadless tire over its contact patch.

G(x, y) is the normalised contact pressure of Eq. 4 and 7: a ratio to some
average pressure whose level equilibrium (Eq. 6, 8) fixes later. This module
builds G from parameters on the element grid:

* **Outline.** The local half contact length a(y) follows a Lamé (super-ellipse)
  law across the width, see :func:`contact_half_length`. The shoulder-to-centre
  length ratio s gives a rectangle (s = 1), a rounded or elliptic patch
  (s < 1; s = 0 with exponent 2 is the ellipse) or a "butterfly" patch (s > 1).
  The leading edge is the exact contour x = +a(y), the trailing edge x = −a(y).
* **Longitudinal profile** f(ξ) along each local contact length, ξ = x/a(y) in
  [−1, 1] (:func:`longitudinal_profile`), tilted by (1 + β·ξ) to move the
  centre of pressure (CoP) towards the leading edge as in a rolling tire.
* **Lateral profile** w(η), η = 2y/W (:func:`lateral_profile`).

Each element's G is the area average of the continuous pressure
p = f(ξ)(1 + βξ)w(η) over the element: exact in x (the leading and trailing
edges cut the element at their exact positions, and an 8-point Gauss-Legendre
rule integrates the smooth profile between them) and a 16-point midpoint rule
across the element width (sub-strips clipped exactly to the contact width).
The contact fraction of an element is the share of its area inside the
outline, computed the same way. Elements with a contact
fraction > 0 are the contact elements; G is scaled so that their mean is
exactly 1, and G = 0 outside.

Orientation follows the project convention: row 0 is the leading edge, x is
measured forward from the patch centre, ``x_i = (n_rows/2 − i − 0.5)·dx`` and
``y_j = (j + 0.5 − n_cols/2)·dy``.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Eq. 4-8:
   G is "the distribution of contact pressure across the length and width of
   the contact patch of a rolling treadless tire", normalised.
.. [2] H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann,
   2012, sec. 9.2 (parabolic and shifted contact pressure of a rolling tire;
   the CoP shift ahead of the wheel centre causes rolling resistance).
.. [3] G. Lamé, super-ellipse |ξ|^m + |η|^m = 1 (the outline family used here).
"""

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

import numpy as np

from .. import _checks
from ..budget import FOOTPRINT_BYTES_PER_ELEMENT
from ..errors import TreadexError, describe
from ..grid import GridCoordinates, patch_row_centres
from ..rich import html_of, text_of

LONGITUDINAL_PROFILES = ("uniform", "parabolic", "power", "half-sine", "trapezoid")
LATERAL_PROFILES = ("flat", "crowned", "saddle")

#: Allowed shoulder-to-centre contact length ratio s [-].
SHOULDER_RATIO_RANGE = (0.0, 2.0)
#: Allowed outline shape exponent m [-] (1 = straight taper, 2 = ellipse, large = square corners).
SHAPE_EXPONENT_RANGE = (1.0, 50.0)
#: Allowed power-law exponent n of 1 − |ξ|ⁿ [-].
POWER_EXPONENT_RANGE = (0.1, 50.0)

_SUBSAMPLES_Y = 16
_GAUSS_X = np.polynomial.legendre.leggauss(8)


@dataclass(frozen=True, eq=False)  # holds arrays: compare fields explicitly
class Footprint(GridCoordinates):
    """A global pressure distribution G on the element grid (row 0 = leading edge).

    Attributes are read-only arrays; everything is SI. Its coordinates (``shape``,
    ``x`` forward of the patch centre, decreasing, ``y`` lateral, ``length`` and
    ``width`` of the grid, ``element_area``) are those of :class:`~core.grid.GridCoordinates`.
    """

    grid_array = "G"
    rows_from = "patch"

    G: np.ndarray  #: normalised pressure [-], mean 1 over contact elements, 0 outside
    fraction: np.ndarray  #: share of each element's area inside the contact outline [-]
    dx: float  #: element length along the rolling direction [m]
    dy: float  #: element width [m]
    parameters: Mapping = field(default_factory=dict)  #: how G was made (SI values)

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    def __post_init__(self):
        G = _checks.as_finite_array("G", self.G)
        fraction = _checks.as_finite_array("fraction", self.fraction)
        if G.ndim != 2:
            raise TreadexError(f"G: must be a 2-D [row, column] array, got shape {G.shape}")
        _checks.same_shape(G=G, fraction=fraction)
        _checks.non_negative("G", G)
        _checks.in_range("fraction", fraction, 0.0, 1.0)
        object.__setattr__(self, "G", _checks.readonly(G))
        object.__setattr__(self, "fraction", _checks.readonly(fraction))
        object.__setattr__(self, "dx", _checks.positive_scalar("dx", self.dx, "m"))
        object.__setattr__(self, "dy", _checks.positive_scalar("dy", self.dy, "m"))
        object.__setattr__(self, "parameters", MappingProxyType(dict(self.parameters)))

    @property
    def mask(self):
        """Contact elements (fraction > 0) [bool]."""
        return self.fraction > 0

    @property
    def contact_area(self):
        """Area inside the outline, Σ fraction·dx·dy [m²]."""
        return float(self.fraction.sum() * self.element_area)

    @property
    def cop_x(self):
        """Centre of pressure along x, Σ G·x / Σ G [m]; > 0 is towards the leading edge."""
        return float(self.G.sum(axis=1) @ self.x / self.G.sum())

    @property
    def cop_y(self):
        """Centre of pressure along y, Σ G·y / Σ G [m]."""
        return float(self.G.sum(axis=0) @ self.y / self.G.sum())

    @property
    def g_mean(self):
        """Mean of G over the contact elements [-] (1 by construction)."""
        return float(self.G[self.mask].mean())

    @property
    def g_max(self):
        """Largest G [-]."""
        return float(self.G.max())


def contact_half_length(y, length, width, shoulder_ratio=1.0, shape_exponent=2.0):
    """Local half contact length a(y) of the Lamé outline.

    ``(a/a0)^m = 1 − (1 − s^m)·|η|^m`` with ``a0 = length/2`` and ``η = 2y/width``,
    so a = a0 at the centre line and a = s·a0 at the shoulders (|η| = 1); a = 0
    outside the width. s = 1 is a rectangle, s = 0 with m = 2 the ellipse
    ``(x/a0)² + η² = 1``, s > 1 a butterfly patch. The leading edge is x = +a(y).

    Parameters
    ----------
    y : array_like
        Lateral position from the patch centre [m].
    length : float
        Centre contact length L [m].
    width : float
        Contact width W [m].
    shoulder_ratio : float, default 1
        Shoulder-to-centre contact length ratio s [-], in [0, 2].
    shape_exponent : float, default 2
        Exponent m of the outline [-], in [1, 50].

    Returns
    -------
    numpy.ndarray
        Half length a(y) [m] (0 outside |y| ≤ W/2).

    Examples
    --------
    >>> round(float(contact_half_length(0.03, 0.2, 0.1, shoulder_ratio=0.0)), 12)  # ellipse
    0.08
    """
    y = np.asarray(y, dtype=float)
    eta = np.abs(2 * y / width)
    m = shape_exponent
    level = 1 - (1 - shoulder_ratio**m) * np.minimum(eta, 1.0) ** m
    half = 0.5 * length * np.maximum(level, 0.0) ** (1 / m)
    return np.where(eta <= 1, half, 0.0)


def leading_edge(y, length, width, shoulder_ratio=1.0, shape_exponent=2.0):
    """Exact leading-edge contour x_lead(y) = +a(y) [m] (see :func:`contact_half_length`)."""
    return contact_half_length(y, length, width, shoulder_ratio, shape_exponent)


def trailing_edge(y, length, width, shoulder_ratio=1.0, shape_exponent=2.0):
    """Exact trailing-edge contour x_trail(y) = −a(y) [m]."""
    return -contact_half_length(y, length, width, shoulder_ratio, shape_exponent)


def longitudinal_profile(xi, kind="parabolic", exponent=2.0, ramp=0.2):
    """Symmetric pressure profile f(ξ) along the local contact length, ξ in [−1, 1].

    * ``uniform``: f = 1
    * ``parabolic``: f = 1 − ξ² (the classic rolling-contact profile [2]_)
    * ``power``: f = 1 − |ξ|ⁿ (n = ``exponent``; n → ∞ tends to uniform)
    * ``half-sine``: f = cos(πξ/2)
    * ``trapezoid``: f = min(1, (1 − |ξ|)/r), linear edge ramps of length r·a

    f = 0 for |ξ| > 1.

    Parameters
    ----------
    xi : array_like
        Position along the local contact length, x/a(y) [-].
    kind : str
        One of :data:`LONGITUDINAL_PROFILES`.
    exponent : float, default 2
        Power-law exponent n [-] (``power`` only).
    ramp : float, default 0.2
        Edge ramp length r as a fraction of the half length [-] (``trapezoid`` only), in (0, 1].

    Returns
    -------
    numpy.ndarray
        f(ξ) [-], in [0, 1].

    Examples
    --------
    >>> longitudinal_profile([-1.0, 0.0, 0.5], "parabolic").tolist()
    [0.0, 1.0, 0.75]
    """
    xi = np.abs(np.asarray(xi, dtype=float))
    if kind == "uniform":
        f = np.ones_like(xi)
    elif kind == "parabolic":
        f = 1 - xi**2
    elif kind == "power":
        f = 1 - xi**exponent
    elif kind == "half-sine":
        f = np.cos(0.5 * np.pi * np.minimum(xi, 1.0))
    elif kind == "trapezoid":
        f = np.minimum(1.0, (1 - xi) / ramp)
    else:
        raise TreadexError(f"profile: expected one of {', '.join(LONGITUDINAL_PROFILES)}, got {describe(kind)}")
    return np.where(xi <= 1, np.clip(f, 0.0, 1.0), 0.0)


def lateral_profile(eta, kind="flat", strength=0.0):
    """Pressure variation w(η) across the width, η = 2y/W in [−1, 1].

    * ``flat``: w = 1
    * ``crowned`` (centre high): w = 1 − c·η², shoulders at 1 − c
    * ``saddle`` ("M", shoulders high): w = 1 − c·(1 − η²), centre at 1 − c

    Parameters
    ----------
    eta : array_like
        Normalised lateral position 2y/W [-].
    kind : str
        One of :data:`LATERAL_PROFILES`.
    strength : float, default 0
        Strength c [-], in [0, 1]: the relative pressure drop from the high to the low side.

    Returns
    -------
    numpy.ndarray
        w(η) [-], in [1 − c, 1].

    Examples
    --------
    >>> lateral_profile([0.0, 1.0], "crowned", 0.2).tolist()
    [1.0, 0.8]
    """
    eta2 = np.minimum(np.asarray(eta, dtype=float) ** 2, 1.0)
    if kind == "flat":
        return np.ones_like(eta2)
    if kind == "crowned":
        return 1 - strength * eta2
    if kind == "saddle":
        return 1 - strength * (1 - eta2)
    raise TreadexError(f"lateral: expected one of {', '.join(LATERAL_PROFILES)}, got {describe(kind)}")


def _bounded(name, value, low, high):
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise TreadexError(f"{name}: expected a number, got {describe(value)}") from None
    if not (low <= number <= high):
        raise TreadexError(f"{name}: must lie in [{low:g}, {high:g}], got {number!r}")
    return number


def _element_moments(n_rows, n_cols, dx, dy, half_width, half_length, profile, lateral):
    """Area averages over each element of f·w and f·ξ·w, and the contact fraction.

    ``half_length(y)``, ``profile(ξ)`` and ``lateral(y)`` are callables. Exact
    cut of each element by the outline in x, Gauss-Legendre in x, midpoint in y
    on sub-strips clipped exactly to |y| ≤ half_width.
    """
    x_hi = (n_rows / 2 - np.arange(n_rows))[:, None] * dx
    x_lo = x_hi - dx
    nodes, weights = _GAUSS_X
    fraction = np.zeros((n_rows, n_cols))
    even = np.zeros((n_rows, n_cols))
    odd = np.zeros((n_rows, n_cols))
    left = (np.arange(n_cols) - n_cols / 2) * dy
    strip = dy / _SUBSAMPLES_Y
    for k in range(_SUBSAMPLES_Y):
        y_lo = np.clip(left + k * strip, -half_width, half_width)
        y_hi = np.clip(left + (k + 1) * strip, -half_width, half_width)
        share = (y_hi - y_lo) / strip  # part of the sub-strip inside the width
        y = 0.5 * (y_lo + y_hi)
        a = np.where(share > 0, half_length(y), 0.0)[None, :]
        lo = np.maximum(x_lo, -a)
        hi = np.minimum(x_hi, a)
        cut = np.clip(hi - lo, 0.0, None)
        middle, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
        safe_a = np.where(a > 0, a, 1.0)
        strip_even = np.zeros((n_rows, n_cols))
        strip_odd = np.zeros((n_rows, n_cols))
        for node, weight in zip(nodes, weights):  # 2-D arrays only: memory stays O(elements)
            xi = np.clip((middle + half * node) / safe_a, -1.0, 1.0)
            f = profile(xi)
            strip_even += weight * f
            strip_odd += weight * f * xi
        w = (share * lateral(y))[None, :]
        fraction += cut / dx * share
        even += 0.5 * cut / dx * strip_even * w
        odd += 0.5 * cut / dx * strip_odd * w
    scale = 1.0 / _SUBSAMPLES_Y
    fraction *= scale
    tiny = fraction < 1e-12  # rounding slivers on an edge that coincides with a grid line
    fraction[tiny] = 0.0
    even[tiny] = 0.0
    odd[tiny] = 0.0
    return np.minimum(fraction, 1.0), even * scale, odd * scale


def normalise(G_raw, mask):
    """G scaled so that its mean over ``mask`` is 1, and 0 outside (Eq. 4's pressure ratio).

    Parameters
    ----------
    G_raw : array_like
        Unnormalised pressure [any unit], ≥ 0.
    mask : array_like of bool
        Contact elements.

    Returns
    -------
    numpy.ndarray
        G [-].

    Examples
    --------
    >>> normalise([2.0, 4.0, 9.0], [True, True, False]).tolist()
    [0.6666666666666666, 1.3333333333333333, 0.0]
    """
    G_raw = _checks.as_finite_array("G", G_raw)
    mask = np.asarray(mask, dtype=bool)
    _checks.non_negative("G", G_raw)
    if not mask.any() or G_raw[mask].sum() <= 0:
        raise TreadexError("G: no contact element with pressure > 0 to normalise")
    G = np.where(mask, G_raw, 0.0)
    return G / G[mask].mean()


def cop_asymmetry(even, odd, x, target):
    """Tilt β of p = f(ξ)(1 + βξ) that puts the element-grid CoP at x = target.

    G = E + β·O is linear in β, so ``Σ(E + βO)·x = target·Σ(E + βO)`` gives β in
    closed form.

    Parameters
    ----------
    even, odd : numpy.ndarray
        Element averages of f·w and f·ξ·w [-].
    x : numpy.ndarray
        Row centre coordinates [m].
    target : float
        Requested CoP position [m].

    Returns
    -------
    float
        β [-]; |β| ≤ 1 keeps the pressure ≥ 0 (checked by the caller).
    """
    rows_even, rows_odd = even.sum(axis=1), odd.sum(axis=1)
    denominator = rows_odd @ x - target * rows_odd.sum()
    numerator = target * rows_even.sum() - rows_even @ x
    if numerator == 0:
        return 0.0
    if denominator == 0:
        return np.inf
    return float(numerator / denominator)


def parametric_footprint(
    length,
    width,
    element_size,
    element_width=None,
    shoulder_ratio=1.0,
    shape_exponent=2.0,
    profile="parabolic",
    exponent=2.0,
    ramp=0.2,
    lateral="flat",
    lateral_strength=0.0,
    cop_shift=0.0,
):
    """G of a rolling treadless tire from outline and profile parameters.

    Parameters
    ----------
    length : float
        Centre contact length L [m].
    width : float
        Contact width W [m].
    element_size : float
        Element length dx along the rolling direction [m].
    element_width : float, optional
        Element width dy [m]; defaults to ``element_size``.
    shoulder_ratio : float, default 1
        Shoulder-to-centre contact length ratio s [-], in [0, 2] (1 rectangle, < 1 rounded, > 1 butterfly).
    shape_exponent : float, default 2
        Outline exponent m [-], in [1, 50] (see :func:`contact_half_length`).
    profile : str, default "parabolic"
        Longitudinal profile, one of :data:`LONGITUDINAL_PROFILES`.
    exponent : float, default 2
        Power-law exponent n of ``power`` [-], in [0.1, 50].
    ramp : float, default 0.2
        Edge ramp of ``trapezoid`` as a fraction of the half length [-], in (0, 1].
    lateral : str, default "flat"
        Lateral profile, one of :data:`LATERAL_PROFILES`.
    lateral_strength : float, default 0
        Lateral strength c [-], in [0, 1].
    cop_shift : float, default 0
        Requested CoP position as a fraction of L [-], > 0 towards the leading edge.
        Reached on the element grid to rounding by the tilt (1 + βξ), |β| ≤ 1.

    Returns
    -------
    Footprint
        G (mean 1 over contact elements), contact fractions and the parameters.

    Raises
    ------
    TreadexError
        On a non-positive size, a ratio or exponent out of range, an outline
        shorter or narrower than one element, or a CoP shift beyond what the
        profile can carry.

    Examples
    --------
    >>> fp = parametric_footprint(0.15, 0.16, 0.001, cop_shift=0.03)
    >>> fp.shape, round(fp.g_mean, 12), round(fp.cop_x / 0.15, 6)
    ((150, 160), 1.0, 0.03)
    """
    length = _checks.positive_scalar("length", length, "m")
    width = _checks.positive_scalar("width", width, "m")
    dx = _checks.positive_scalar("element_size", element_size, "m")
    dy = dx if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    shoulder_ratio = _bounded("shoulder_ratio", shoulder_ratio, *SHOULDER_RATIO_RANGE)
    shape_exponent = _bounded("shape_exponent", shape_exponent, *SHAPE_EXPONENT_RANGE)
    if profile not in LONGITUDINAL_PROFILES:
        raise TreadexError(f"profile: expected one of {', '.join(LONGITUDINAL_PROFILES)}, got {describe(profile)}")
    if lateral not in LATERAL_PROFILES:
        raise TreadexError(f"lateral: expected one of {', '.join(LATERAL_PROFILES)}, got {describe(lateral)}")
    exponent = _bounded("exponent", exponent, *POWER_EXPONENT_RANGE)
    ramp = _bounded("ramp", ramp, 0.0, 1.0)
    if ramp == 0:
        raise TreadexError("ramp: must be > 0 (a trapezoid needs edge ramps), got 0.0")
    lateral_strength = _bounded("lateral_strength", lateral_strength, 0.0, 1.0)
    cop_shift = _bounded("cop_shift", cop_shift, -0.5, 0.5)
    if length < dx:
        raise TreadexError(f"length: {length * 1e3:g} mm is shorter than one element ({dx * 1e3:g} mm)")
    if width < dy:
        raise TreadexError(f"width: {width * 1e3:g} mm is narrower than one element ({dy * 1e3:g} mm)")

    longest = length * max(1.0, shoulder_ratio)
    _checks.grid_size("footprint", longest / dx, width / dy, FOOTPRINT_BYTES_PER_ELEMENT)
    n_rows = int(np.ceil(longest / dx - 1e-9))
    n_cols = int(np.ceil(width / dy - 1e-9))
    fraction, even, odd = _element_moments(
        n_rows,
        n_cols,
        dx,
        dy,
        width / 2,
        lambda y: contact_half_length(y, length, width, shoulder_ratio, shape_exponent),
        lambda xi: longitudinal_profile(xi, profile, exponent, ramp),
        lambda y: lateral_profile(2 * y / width, lateral, lateral_strength),
    )
    x = patch_row_centres(n_rows, dx)
    beta = cop_asymmetry(even, odd, x, cop_shift * length) if cop_shift else 0.0
    if not abs(beta) <= 1:
        reach = cop_asymmetry_reach(even, odd, x) / length
        raise TreadexError(
            f"cop_shift: {cop_shift:g} of the contact length is more than the {profile} profile can "
            f"carry (at most ±{reach:.4g}); use a smaller CoP shift or a flatter profile"
        )
    G = normalise(even + beta * odd, fraction > 0)
    parameters = dict(
        model="parametric",
        length=length,
        width=width,
        shoulder_ratio=shoulder_ratio,
        shape_exponent=shape_exponent,
        profile=profile,
        exponent=exponent,
        ramp=ramp,
        lateral=lateral,
        lateral_strength=lateral_strength,
        cop_shift=cop_shift,
        asymmetry=beta,
    )
    return Footprint(G=G, fraction=fraction, dx=dx, dy=dy, parameters=parameters)


def cop_asymmetry_reach(even, odd, x):
    """Largest CoP position [m] reachable with |β| ≤ 1 (at β = 1)."""
    G = even + odd
    return float(G.sum(axis=1) @ x / G.sum())
