"""Texture-induced pressure R from road heights: a Winkler bedding (for Eq. 7-8).

The tread is a bed of independent springs of stiffness k per unit area
(Winkler foundation). The smooth-road pressure G·T·P_avg already carries the
tire on the mean road plane; the texture *adds* deformation only where the road
stands above a reference level h_ref, so

    R = k · max(h − h_ref, 0)          [Pa]

with, by default, k = E_tread / tread depth (a rubber column of height d
compressed by δ carries E·δ/d) and h_ref the 75th percentile of the heights
under the contact patch: the highest quarter of the road under the patch is
pressed into the tread. With the paper's compound (E = 520 psi, 0.3 in tread)
on MPD 0.8 mm surfaces and a 150 x 160 mm patch, R (with IT = 1) carries about
18 % (random macrotexture) and 11 % (chip seal) of a 4 kN load — measured, see
docs/contact-and-road.md — the order of the 12 % that R·IT carries in the paper's
Table 1. R enters Eq. 7 multiplied by IT, and the average pressure follows from
Eq. 8 (:func:`core.contact.excitation.solve_excitation`).

Limits: a Winkler bed has no shear coupling between neighbouring elements, so
R follows the heights element by element; the tread's envelopment (bridging of
narrow valleys) is represented only by the percentile level.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Eq. 7-8, Table 1
   ("R contains pressure information only at locations where the texture
   produces additional tire deformation").
.. [2] K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985,
   sec. 4.3 (the Winkler elastic foundation, p = K·u with K = E/h for a thin layer).
"""

from dataclasses import dataclass

import numpy as np

from .. import _checks, paper
from ..contact.excitation import solve_excitation
from ..errors import TextureOverloadError, TreadexError

#: Default reference percentile of the heights under the patch [%].
DEFAULT_PERCENTILE = 75.0


def bedding_stiffness(tread_modulus=paper.MODULUS, tread_depth=paper.TREAD_DEPTH):
    """Winkler stiffness of the tread, ``k = E / d`` [Pa/m].

    Parameters
    ----------
    tread_modulus : float, default 520 psi
        Modulus E of the tread compound [Pa].
    tread_depth : float, default 0.3 in
        Tread depth d [m].

    Returns
    -------
    float
        k [Pa/m].

    Examples
    --------
    >>> round(bedding_stiffness() / 1e6, 2)  # the paper's compound and tread height, MPa/m
    470.51
    """
    modulus = _checks.positive_scalar("tread_modulus", tread_modulus, "Pa")
    depth = _checks.positive_scalar("tread_depth", tread_depth, "m")
    return modulus / depth


def reference_height(heights, percentile=DEFAULT_PERCENTILE, mask=None):
    """Reference level h_ref: a percentile of the heights under the patch [m].

    Parameters
    ----------
    heights : array_like
        Road heights under the patch [m].
    percentile : float, default 75
        Percentile [%], in [0, 100].
    mask : array_like of bool, optional
        Contact elements; default all.

    Returns
    -------
    float
        h_ref [m].

    Examples
    --------
    >>> reference_height([0.0, 1.0, 2.0, 3.0, 4.0], 50)
    2.0
    """
    heights = _checks.as_finite_array("heights", heights)
    percentile = check_percentile(percentile)
    values = heights if mask is None else heights[np.asarray(mask, dtype=bool)]
    if values.size == 0:
        raise TreadexError("mask: no contact element to take the reference height from")
    return float(np.percentile(values, percentile))


def check_percentile(percentile):
    """``percentile`` as a float in [0, 100] [%], else TreadexError."""
    try:
        value = float(percentile)
    except (TypeError, ValueError):
        raise TreadexError(f"percentile: expected a number, got {percentile!r}") from None
    if not 0 <= value <= 100:
        raise TreadexError(f"percentile: must lie in [0, 100], got {value!r}")
    return value


def texture_pressure(heights, stiffness, reference, mask=None):
    """Winkler texture pressure ``R = k·max(h − h_ref, 0)`` [Pa], 0 outside ``mask``.

    Parameters
    ----------
    heights : array_like
        Road heights under the patch [m].
    stiffness : float
        Bedding stiffness k [Pa/m], ≥ 0.
    reference : float
        Reference level h_ref [m].
    mask : array_like of bool, optional
        Contact elements; default all.

    Returns
    -------
    numpy.ndarray
        R [Pa], shaped like ``heights``.

    Examples
    --------
    >>> texture_pressure([0.0, 1e-3, 3e-3], 4e8, 1e-3).tolist()
    [0.0, 0.0, 800000.0]
    """
    heights = _checks.as_finite_array("heights", heights)
    k = check_stiffness(stiffness)
    reference = float(_checks.as_finite_array("reference", reference))
    R = k * np.maximum(heights - reference, 0.0)
    return R if mask is None else np.where(np.asarray(mask, dtype=bool), R, 0.0)


def check_stiffness(stiffness):
    """``stiffness`` as a finite float ≥ 0 [Pa/m], else TreadexError."""
    k = float(_checks.as_finite_array("stiffness", stiffness))
    if k < 0:
        raise TreadexError(f"stiffness: must be >= 0, got {k!r} Pa/m")
    return k


@dataclass(frozen=True, eq=False)  # holds arrays: compare fields explicitly
class RoadPressure:
    """Texture-induced pressure R over one patch position."""

    R: np.ndarray  #: texture pressure [Pa], row 0 = leading edge
    stiffness: float  #: bedding stiffness k [Pa/m]
    reference_height: float  #: h_ref [m]
    percentile: float  #: percentile of h_ref [%]

    def __post_init__(self):
        R = np.array(self.R, dtype=float, copy=True)
        R.flags.writeable = False
        object.__setattr__(self, "R", R)

    def texture_load(self, element_area, IT=None):
        """Σ R·IT·A [N]: the load R carries (IT = 1 everywhere if omitted)."""
        IT = 1.0 if IT is None else np.asarray(IT, dtype=float)
        return float(np.sum(self.R * IT) * element_area)


def road_pressure(heights, mask=None, stiffness=None, percentile=DEFAULT_PERCENTILE,
                  tread_modulus=paper.MODULUS, tread_depth=paper.TREAD_DEPTH):
    """R over a patch from the road heights under it (Winkler bedding).

    Parameters
    ----------
    heights : array_like
        Road heights under the patch [m], footprint orientation (see
        :func:`core.road.patch_heights`).
    mask : array_like of bool, optional
        Contact elements (``Footprint.mask``); h_ref is taken over them and R is 0 elsewhere.
    stiffness : float, optional
        Bedding stiffness k [Pa/m], ≥ 0; default ``tread_modulus / tread_depth``.
    percentile : float, default 75
        Percentile [%] of the heights under the patch that sets h_ref.
    tread_modulus : float, default 520 psi
        Tread modulus E [Pa] (for the default k).
    tread_depth : float, default 0.3 in
        Tread depth d [m] (for the default k).

    Returns
    -------
    RoadPressure
    """
    k = bedding_stiffness(tread_modulus, tread_depth) if stiffness is None else check_stiffness(stiffness)
    percentile = check_percentile(percentile)
    h_ref = reference_height(heights, percentile, mask)
    R = texture_pressure(heights, k, h_ref, mask)
    return RoadPressure(R=R, stiffness=k, reference_height=h_ref, percentile=percentile)


def patch_road_pressure(footprint, road, start_row=0, stiffness=None, percentile=DEFAULT_PERCENTILE,
                        tread_modulus=paper.MODULUS, tread_depth=paper.TREAD_DEPTH):
    """R under a footprint placed on a road, rows ``start_row …`` (see :func:`core.road.patch_heights`).

    Parameters
    ----------
    footprint : core.contact.footprint.Footprint
        The patch (its mask and element size).
    road : core.road.RoadSurface
        The road, on the same element size.
    start_row : int, default 0
        Road row under the trailing edge (rolled distance / dx).
    stiffness, percentile, tread_modulus, tread_depth
        As in :func:`road_pressure`.

    Returns
    -------
    RoadPressure
    """
    from .surface import patch_heights

    for name, a, b in (("dx", footprint.dx, road.dx), ("dy", footprint.dy, road.dy)):
        if abs(a - b) > 1e-9 * max(a, b):
            raise TreadexError(
                f"road: element {name} {b * 1e3:g} mm differs from the footprint's {a * 1e3:g} mm; "
                "build both on one element grid"
            )
    heights = patch_heights(road, *footprint.shape, start_row=start_row)
    return road_pressure(heights, footprint.mask, stiffness, percentile, tread_modulus, tread_depth)


def texture_excitation(load, footprint, T, IT, pressure):
    """Element pressures with road texture, Eq. 7-8: ``P = G·T·P_avg + R·IT``.

    Parameters
    ----------
    load : float
        Wheel load F_t [N].
    footprint : core.contact.footprint.Footprint
        G and the element size.
    T : array_like
        Tread pattern matrix [-], shaped like G.
    IT : array_like
        Integer tread pattern [-], 0 or 1.
    pressure : RoadPressure or core.road.halfspace.HalfspacePressure
        R from :func:`road_pressure` (Winkler) or
        :func:`~core.road.halfspace.patch_halfspace_pressure` (half-space).

    Returns
    -------
    core.contact.excitation.Excitation

    Raises
    ------
    TreadexError
        If R·IT alone would carry more than the load (P_avg < 0), with advice.
    """
    try:
        return solve_excitation(load, footprint.element_area, footprint.G, T, pressure.R, IT)
    except TextureOverloadError as exc:
        if not isinstance(pressure, RoadPressure):  # the half-space R: its excess over the nominal pressure
            raise TextureOverloadError(
                f"{exc}; to fix: the half-space R was solved at {pressure.nominal_pressure / 1e3:.4g} kPa, "
                "solve it at the load's own mean pressure (load / contact area), use a smoother road or a larger load"
            ) from None
        raise TextureOverloadError(
            f"{exc}; to fix: lower the bedding stiffness (k = {pressure.stiffness:.4g} Pa/m = "
            f"{pressure.stiffness / 1e9:.4g} N/mm³, set it or the "
            f"tread modulus/depth), raise the reference percentile (now {pressure.percentile:g}), "
            "use a smoother road or a larger load"
        ) from None
