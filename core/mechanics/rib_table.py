"""FE rib-factor table: the rib factor over a grid of rib ratio r × groove spacing s.

Each entry is :func:`core.mechanics.fe_static.rib_analysis` of the section with
that r and s. The shipped table ``core/data/rib_factor_fe.json`` (made by
``patterns/make_rib_factor_table.py``) is read by the image → T pipeline as the
``"fe"`` rib-factor law (:func:`core.tread.rib_factor.rib_factor_law`).

Two rows are conventions of the paper's tread-pattern matrix, not FE results:
r = 0 (plain groove) is T = 0, because the method puts no force under a groove;
r = 1 (a full-height rib is a contacting block) is T = 1. The FE value of a
plain groove over an undertread (> 0: the undertread spreads the block load)
is kept in the provenance as ``plain_groove_factors``.
"""

import dataclasses
import datetime
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._checks import as_finite_array
from ..errors import TreadexError
from ..units import INCH
from .fe_static import STATIC_ELEMENT_SIZE, rib_analysis
from .section import TreadSection

#: Rib ratios computed by FE (the rows 0 and 1 are added by convention) [-].
DEFAULT_RATIOS = (0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875)
#: Groove spacings: 0.1-0.5 in [m].
DEFAULT_SPACINGS_M = tuple(round(k * 0.1 * INCH, 12) for k in range(1, 6))
#: Where the shipped table lives.
TABLE_PATH = Path(__file__).resolve().parents[1] / "data" / "rib_factor_fe.json"


@dataclass(frozen=True)
class RibFactorGrid:
    """FE rib factors on a ratio × spacing grid (SI)."""

    ratios: np.ndarray  #: rib ratios r in (0, 1) [-]
    spacings_m: np.ndarray  #: groove spacings s [m]
    factors: np.ndarray  #: (ratios, spacings) rib factor [-]
    plain_groove: np.ndarray  #: (spacings,) FE factor at r = 0 [-]
    section: TreadSection  #: the section (its r and s are replaced per entry)
    element_size: float  #: mesh size [m]
    model: str = "linear"  #: "linear" or "finite-strain"
    friction: float = float("inf")  #: Coulomb μ of the finite-strain road [-] (linear: grip or slip only)
    compression: float = 0.0  #: finite-strain road displacement over the tread height [-] (linear: 0)


def _grid_axis(name, values, low, high):
    array = as_finite_array(name, values)
    if array.ndim != 1 or array.size < 1 or np.any(np.diff(array) <= 0):
        raise TreadexError(f"{name}: must be increasing values, got {array.tolist()}")
    if array[0] <= low or array[-1] >= high:
        raise TreadexError(f"{name}: must lie in ({low:g}, {high:g}), got {array.tolist()}")
    return array


def compute_rib_factor_grid(section=None, ratios=DEFAULT_RATIOS, spacings_m=DEFAULT_SPACINGS_M,
                            element_size=STATIC_ELEMENT_SIZE, grip=True, model="linear", friction=float("inf"),
                            compression=0.1):
    """Rib factor of every (r, s) of a grid by static FE (paper Fig. 9-11).

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound; its rib ratio and spacing are replaced.
    ratios : array_like
        Increasing rib ratios in (0, 1) [-].
    spacings_m : array_like
        Increasing groove spacings > 0 [m].
    element_size : float, default 0.01 in
        Element size [m].
    grip : bool, default True
        No-slip contact (linear model).
    model : {"linear", "finite-strain"}
        Linear small-strain FE, or :func:`core.mechanics.finite_strain.rib_analysis` (rigid road, Coulomb
        friction, neo-Hookean).
    friction : float, default inf
        Coulomb μ of the finite-strain model [-].
    compression : float, default 0.1
        Road displacement over the tread height of the finite-strain model [-].

    Returns
    -------
    RibFactorGrid
    """
    section = TreadSection() if section is None else section
    ratios = _grid_axis("ratios", ratios, 0.0, 1.0)
    spacings = _grid_axis("spacings_m", spacings_m, 0.0, np.inf)

    if model not in ("linear", "finite-strain"):
        raise TreadexError(f"model: must be linear or finite-strain, got {model!r}")

    def factor(r, s):
        case = dataclasses.replace(section, rib_ratio=float(r), groove_spacing=float(s))
        if model == "finite-strain":
            from . import finite_strain

            return finite_strain.rib_analysis(case, element_size, compression=compression,
                                              friction=friction).result.rib_factor
        return rib_analysis(case, element_size, grip=grip).rib_factor

    factors = np.array([[factor(r, s) for s in spacings] for r in ratios])
    plain = np.array([factor(0.0, s) for s in spacings])
    if model == "linear":
        return RibFactorGrid(ratios, spacings, factors, plain, section, float(element_size))
    return RibFactorGrid(ratios, spacings, factors, plain, section, float(element_size), model, float(friction),
                         float(compression))


def rib_factor_table_dict(grid, generated_by="core.mechanics.rib_table", date=None):
    """The grid in the JSON layout of ``core/data/rib_factor_fe.json``.

    ``{"law": "fe", "ratios", "spacings_m", "factors", "provenance"}`` with the
    convention rows r = 0 (T = 0) and r = 1 (T = 1) around the FE rows.

    Parameters
    ----------
    grid : RibFactorGrid
        FE results.
    generated_by : str
        Program that made the table.
    date : str, optional
        ISO date; default today (UTC).

    Returns
    -------
    dict
    """
    from .. import __version__

    section = grid.section
    factors = np.vstack([np.zeros(grid.spacings_m.size), grid.factors, np.ones(grid.spacings_m.size)])
    return {
        "law": "fe",
        "ratios": [0.0, *grid.ratios.tolist(), 1.0],
        "spacings_m": grid.spacings_m.tolist(),
        "factors": np.round(factors, 4).tolist(),
        "provenance": {
            "geometry": {
                "tread_height_m": section.tread_height,
                "block_width_m": section.block_width,
                "undertread_depth_m": section.undertread_depth,
                "contact": ("uniform vertical displacement, no slip; carcass line bonded" if grid.model == "linear"
                            else f"rigid flat road, Coulomb friction mu = {grid.friction:g}, compression "
                            f"{100 * grid.compression:g} % of the tread height; carcass line bonded"),
            },
            "compound": {
                "modulus_pa": section.modulus,
                "poisson_ratio": section.poisson_ratio,
                "density_kg_m3": section.density,
            },
            "mesh_size_m": grid.element_size,
            "element": ("9-node biquadratic quadrilateral (skfem ElementQuad2), plane strain, linear"
                        if grid.model == "linear" else "Taylor-Hood Q2/Q1 (skfem ElementQuad2 + ElementQuad1), "
                        "plane strain, finite strain, neo-Hookean, mixed u-p"),
            "treadex_version": __version__,
            "generated_by": generated_by,
            "date": date or datetime.datetime.now(datetime.UTC).date().isoformat(),
            "rows_by_convention": "ratio 0 (plain groove) = 0 and ratio 1 (contacting) = 1",
            "plain_groove_factors": np.round(grid.plain_groove, 4).tolist(),
        },
    }


def write_rib_factor_table(path, grid, generated_by="core.mechanics.rib_table", date=None):
    """Write :func:`rib_factor_table_dict` of ``grid`` to ``path`` as JSON; returns the dict."""
    table = rib_factor_table_dict(grid, generated_by, date)
    Path(path).write_text(json.dumps(table, indent=1) + "\n", encoding="utf-8")
    return table
