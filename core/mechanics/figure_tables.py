"""The paper's Fig. 8 and Fig. 9-11 figures from the finite-strain model with friction, as tables.

:func:`edge_ratio_table` gives Fig. 8's edge-to-centre ratio over μ, compression and undertread;
:func:`rib_factor_table` the rib factors of Fig. 9-11 over μ at one compression. Both put the
linear model's grip and slip values beside them. ``docs/make_validation_tables.py`` prints them as
the tables of docs/validation.md; the tests rerun them on a coarse mesh.
"""

import dataclasses
import math

import pandas as pd

from ..errors import TreadexError
from ..units import INCH
from . import fe_static
from . import finite_strain as fs
from .section import TreadSection

#: Coulomb coefficients of the tables, from no slip to frictionless [-].
FRICTIONS = (math.inf, 1.0, 0.6, 0.3, 0.0)
#: Compressions: road displacement over the tread height [-].
COMPRESSIONS = (0.05, 0.10, 0.20)
#: Undertread depths [m]: none and the paper's 0.08 in.
UNDERTREADS = (0.0, 0.08 * INCH)
#: Rib ratios of Fig. 9, 10 and 11 [-].
RIB_RATIOS = (0.25, 0.5, 0.75)


def _label(mu):
    return "inf" if math.isinf(mu) else f"{mu:g}"


def _solved(function, *args, **kwargs):
    """The result, or None where Newton did not converge (the table shows NaN: no figure is made up)."""
    try:
        return function(*args, **kwargs).result
    except TreadexError as error:
        if "did not converge" not in str(error):
            raise
        return None


def edge_ratio_table(section=None, element_size=fs.STATIC_ELEMENT_SIZE, frictions=FRICTIONS,
                     compressions=COMPRESSIONS, undertreads=UNDERTREADS):
    """Fig. 8's edge-to-centre ratio [-] by undertread, compression and μ, with the linear bounds.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound; its undertread is replaced.
    element_size : float
        Element size [m].
    frictions, compressions, undertreads : sequences
        μ [-], compression over H [-] and undertread depth d [m].

    Returns
    -------
    pandas.DataFrame
        Rows (undertread_in, compression); columns ``mu=...`` (finite strain), ``linear grip`` and
        ``linear slip``.
    """
    section = TreadSection() if section is None else section
    rows = []
    for depth in undertreads:
        case = dataclasses.replace(section, undertread_depth=float(depth))
        grip, slip = (fe_static.single_block(case, element_size, grip=g).edge_to_centre_ratio for g in (True, False))
        for compression in compressions:
            row = {"undertread_in": round(depth / INCH, 4), "compression": compression}
            for mu in frictions:
                result = _solved(fs.single_block, case, element_size, compression=compression, friction=mu)
                row[f"mu={_label(mu)}"] = math.nan if result is None else result.edge_to_centre_ratio
            row["linear grip"], row["linear slip"] = grip, slip
            rows.append(row)
    return pd.DataFrame(rows).set_index(["undertread_in", "compression"])


def rib_factor_table(section=None, element_size=fs.STATIC_ELEMENT_SIZE, frictions=FRICTIONS, compression=0.10,
                     ratios=RIB_RATIOS, spacing=0.2 * INCH):
    """Fig. 9-11's rib factors [-] by rib ratio and μ at one compression, with the linear bounds.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound; its rib ratio and groove spacing are replaced.
    element_size : float
        Element size [m].
    frictions : sequence of float
        μ [-].
    compression : float
        Road displacement over H [-].
    ratios : sequence of float
        Rib ratios r [-].
    spacing : float
        Groove spacing s [m].

    Returns
    -------
    pandas.DataFrame
        Rows: rib ratio; columns ``mu=...``, ``linear grip``, ``linear slip``.
    """
    section = TreadSection() if section is None else section
    rows = []
    for ratio in ratios:
        case = dataclasses.replace(section, rib_ratio=float(ratio), groove_spacing=float(spacing))
        row = {"rib_ratio": ratio}
        for mu in frictions:
            result = _solved(fs.rib_analysis, case, element_size, compression=compression, friction=mu)
            row[f"mu={_label(mu)}"] = math.nan if result is None else result.rib_factor
        row["linear grip"], row["linear slip"] = (fe_static.rib_analysis(case, element_size, grip=g).rib_factor
                                                  for g in (True, False))
        rows.append(row)
    return pd.DataFrame(rows).set_index("rib_ratio")


def markdown(table, digits=2):
    """A table as Markdown, its numbers to ``digits`` decimals."""
    frame = table.reset_index()
    header = "| " + " | ".join(str(c) for c in frame.columns) + " |"
    rule = "|" + "---|" * len(frame.columns)
    lines = [header, rule]
    for _, row in frame.iterrows():
        cells = [f"{v:.{digits}f}" if isinstance(v, float) and c not in table.index.names else f"{v:g}"
                 for c, v in row.items()]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
