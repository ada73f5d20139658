"""R under the two contact models side by side: the Winkler bedding and the elastic half-space, on one patch.

:func:`compare_contact_models` places a footprint on a road and computes the
texture pressure R both ways at one nominal pressure p0; the ``contact comparison``
stage of :mod:`core.simulation` (:attr:`core.simulation.Simulation.contact_comparison`)
calls it for a design's own footprint and road (the app's side-by-side view), and
``treadex road --contact halfspace`` reports the same figures
(:meth:`ContactComparison.figures`). The figures of each model:

- ``contact_fraction``: the half-space's share of the contact-grid cells in contact at
  p0; the bedding is in contact everywhere (P = p0 − mean R + R > 0) and its "contact"
  is where the texture presses beyond h_ref (R > 0);
- ``pressure_max_kpa``: the largest contact pressure (the bedding's p0 − mean R + max R);
- ``mean_gap_um`` (0 for the bedding), ``solver_iterations`` (0), ``solve_s``;
- ``r_max_kpa``, ``r_mean_kpa`` over the contact elements and ``texture_load_n`` = ΣR·A;
  with a load also Eq. 8's ``p_avg_kpa`` and ``texture_share`` (uniform tread, T = IT = 1).
"""

import time
from dataclasses import dataclass

import numpy as np

from ..errors import TextureOverloadError
from .halfspace import DEFAULT_POISSON, patch_halfspace_pressure
from .pressure import DEFAULT_PERCENTILE, patch_road_pressure, texture_excitation


@dataclass(frozen=True, eq=False)
class ContactComparison:
    """R of one patch position under the Winkler bedding and the elastic half-space (SI)."""

    footprint: object  #: the patch (:class:`~core.contact.footprint.Footprint`)
    winkler: object  #: :class:`~core.road.pressure.RoadPressure`
    halfspace: object  #: :class:`~core.road.halfspace.HalfspacePressure`
    nominal_pressure: float  #: p0 [Pa]
    winkler_s: float  #: wall time of the bedding's R [s]

    def figures(self, load=None):
        """``{"winkler": {...}, "halfspace": {...}}``: each model's figures (see the module), in kPa, µm and N."""
        fp = self.footprint
        return {"winkler": winkler_figures(fp, self.winkler, self.nominal_pressure, self.winkler_s)
                | r_figures(fp, self.winkler, load, strict=False),
                "halfspace": halfspace_figures(self.halfspace) | r_figures(fp, self.halfspace, load, strict=False)}


def winkler_figures(footprint, pressure, nominal_pressure, solve_s):
    """The half-space's figures for a Winkler R at the nominal pressure p0 (uniform patch, T = IT = 1).

    The bedding is in contact everywhere (P = p0 − mean R + R > 0: no gap); its
    "contact" is where the texture presses beyond h_ref (R > 0).

    Parameters
    ----------
    footprint : core.contact.footprint.Footprint
        The patch.
    pressure : core.road.pressure.RoadPressure
        The bedding's R [Pa].
    nominal_pressure : float
        p0 [Pa].
    solve_s : float
        Wall time of R [s].

    Returns
    -------
    dict
        ``contact_fraction``, ``pressure_max_kpa``, ``mean_gap_um`` (0), ``solver_iterations`` (0), ``solve_s``.
    """
    R = pressure.R[footprint.mask]
    return {"contact_fraction": float(np.mean(R > 0)),
            "pressure_max_kpa": (nominal_pressure - float(R.mean()) + float(R.max())) / 1e3,
            "mean_gap_um": 0.0, "solver_iterations": 0, "solve_s": float(solve_s)}


def halfspace_figures(texture):
    """A half-space solve's figures: ``contact_fraction``, ``pressure_max_kpa``, ``mean_gap_um``,
    ``solver_iterations`` and ``solve_s`` (of a :class:`~core.road.halfspace.HalfspacePressure`)."""
    return {"contact_fraction": texture.contact_fraction, "pressure_max_kpa": texture.pressure_max / 1e3,
            "mean_gap_um": texture.mean_gap * 1e6, "solver_iterations": texture.iterations,
            "solve_s": texture.solve_s}


def r_figures(footprint, pressure, load=None, strict=True):
    """R's figures over the contact elements and, with a load, Eq. 8's (uniform tread, T = IT = 1).

    Parameters
    ----------
    footprint : core.contact.footprint.Footprint
        The patch.
    pressure : RoadPressure or HalfspacePressure
        R on the patch [Pa].
    load : float, optional
        Wheel load F_t [N].
    strict : bool, default True
        Raise when R alone would carry more than the load; False gives ``p_avg_kpa``
        None instead (a comparison's figures).

    Returns
    -------
    dict
        ``r_max_kpa``, ``r_mean_kpa``, ``texture_load_n`` and, with a load, ``load_n``,
        ``p_avg_kpa`` (None when R alone would carry more than the load) and ``texture_share``.
    """
    R = pressure.R[footprint.mask]
    texture_load = pressure.texture_load(footprint.element_area)
    out = {"r_max_kpa": float(R.max()) / 1e3, "r_mean_kpa": float(R.mean()) / 1e3, "texture_load_n": texture_load}
    if load is None:
        return out
    ones = np.ones(footprint.shape)
    try:
        p_avg = texture_excitation(load, footprint, ones, ones, pressure).p_avg / 1e3
    except TextureOverloadError:
        if strict:
            raise
        p_avg = None
    return out | {"load_n": load, "p_avg_kpa": p_avg, "texture_share": texture_load / load}


def compare_contact_models(footprint, road, pressure, modulus, depth, stiffness=None, percentile=DEFAULT_PERCENTILE,
                           poisson=DEFAULT_POISSON, contact_road=None, start_row=0, progress=None):
    """R under a footprint placed on a road, from the Winkler bedding and from a half-space solve.

    Parameters
    ----------
    footprint : core.contact.footprint.Footprint
        The patch.
    road : core.road.RoadSurface
        The road on the footprint's element grid (the bedding's).
    pressure : float
        Nominal pressure p0 of the half-space solve [Pa] (:func:`~core.road.halfspace.nominal_pressure`).
    modulus : float
        Young's modulus E of the tread rubber [Pa].
    depth : float
        Tread depth h [m] (the bedding's default k = E/h).
    stiffness : float, optional
        Bedding stiffness k [Pa/m] (default E/h).
    percentile : float, default 75
        Percentile [%] of the heights under the patch that sets the bedding's h_ref.
    poisson : float, default 0.49
        Poisson's ratio ν of the rubber [-].
    contact_road : core.road.RoadSurface, optional
        The same road on the finer contact grid of the half-space (default ``road``).
    start_row : int, default 0
        Road element row under the trailing edge.
    progress : callable, optional
        ``progress(iterations)`` during the half-space solve.

    Returns
    -------
    ContactComparison
    """
    start = time.perf_counter()
    winkler = patch_road_pressure(footprint, road, start_row, stiffness, percentile, modulus, depth)
    winkler_s = time.perf_counter() - start
    halfspace = patch_halfspace_pressure(footprint, road if contact_road is None else contact_road, start_row,
                                         pressure, modulus, poisson, progress=progress)
    return ContactComparison(footprint=footprint, winkler=winkler, halfspace=halfspace,
                             nominal_pressure=float(pressure), winkler_s=winkler_s)
