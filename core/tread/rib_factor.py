"""Rib factor: the tread-pattern value T of a non-contacting rib.

A non-contacting rib (tie-bar, shallow groove) between two contacting tread
elements still carries carcass-line stress. The paper's static FE study gives
its contribution as a fraction of the average stress under contact, set by the
rib-height to tread-height ratio and the spacing of the tread elements the rib
connects (the groove width). A *rib-factor law* maps (ratio, spacing) → T.

Three laws are provided, all behind :class:`RibFactorLaw`:

* :class:`PaperRibFactorLaw` (``"paper"``, the default): the paper's rule for
  spacing ≤ 0.2 in (5.08 mm) — 0.95 for a ratio ≥ 0.5 and 0.6 below; a ratio
  of 0 (plain groove) gives 0 and a ratio of 1 (full height, i.e. contacting
  surface) gives 1. **At exactly 0.5 the factor is 0.95**: the paper states that
  "at rib height to tread height ratios of 0.50 and greater" the rib stress is
  "practically equal to the average stress". For wider spacing the paper only
  says the values are lower; this law falls linearly to the *estimated* values
  of :data:`ANCHORED_TABLE` at 0.4 in (10.16 mm) and stays there beyond (no data).
* :data:`ANCHORED_TABLE` (``"table"``): a monotone ratio × spacing table
  anchored on the paper's points, interpolated bilinearly
  (:class:`TableRibFactorLaw`); entries the paper does not give are marked
  estimated.
* ``"fe"``: the table the FE rib analysis computes (:mod:`core.mechanics.rib_table`,
  shipped as ``core/data/rib_factor_fe.json``), loaded with :meth:`TableRibFactorLaw.from_json`.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), section
   "Static tread response", Figures 9-11, and "Development of tread-induced
   contact forces" (the 0.95 / 0.6 scale factors).
"""

from pathlib import Path

import numpy as np

from .. import _checks
from ..errors import TreadexError, describe
from ..units import INCH

#: Spacing up to which the paper's 0.95 / 0.6 rule holds: 0.2 in [m].
PAPER_SPACING_M = 0.2 * INCH
#: The paper's second (wider) FE spacing: 0.4 in [m].
WIDE_SPACING_M = 0.4 * INCH
#: Ratio at and above which the paper's high factor applies [-].
PAPER_RATIO_SPLIT = 0.5
#: Factor of a rib with ratio ≥ 0.5 at spacing ≤ 0.2 in (paper) [-].
PAPER_HIGH_FACTOR = 0.95
#: Factor of a rib with 0 < ratio < 0.5 at spacing ≤ 0.2 in (paper) [-].
PAPER_LOW_FACTOR = 0.6

#: Path of the FE-computed table written by the FE issue.
FE_TABLE_PATH = Path(__file__).resolve().parents[1] / "data" / "rib_factor_fe.json"


def _ratio_spacing(ratio, spacing_m):
    """Validate and broadcast (ratio, spacing) for a law."""
    ratio = _checks.as_finite_array("rib_height_ratio", ratio)
    _checks.in_range("rib_height_ratio", ratio, 0.0, 1.0)
    spacing = _checks.as_finite_array("spacing_m", spacing_m)
    bad = spacing <= 0
    if bad.any():
        raise TreadexError(f"spacing_m: must be > 0, got {spacing[bad][0]!r} m")
    return np.broadcast_arrays(ratio, spacing)


class RibFactorLaw:
    """A law T = factor(rib-height ratio, spacing); subclasses implement ``_factor``.

    Every law returns 0 at ratio 0 (a plain groove) and must be non-decreasing
    in the ratio.
    """

    #: Short name of the law (used in reports and on the CLI).
    name = "law"

    def factor(self, ratio, spacing_m):
        """Tread-pattern value T of a non-contacting rib.

        Parameters
        ----------
        ratio : float or array_like
            Rib height / tread height [-], in [0, 1].
        spacing_m : float or array_like
            Spacing of the contacting tread elements the rib connects (the
            groove width) [m], > 0. Broadcast against ``ratio``.

        Returns
        -------
        numpy.ndarray
            T [-], in [0, 1], with the broadcast shape.
        """
        ratio, spacing = _ratio_spacing(ratio, spacing_m)
        return np.asarray(self._factor(ratio, spacing), dtype=float)

    def _factor(self, ratio, spacing):  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self):
        """One-line description for reports."""
        return self.name

    def __repr__(self):
        return f"{type(self).__name__}(name={self.name!r})"


class PaperRibFactorLaw(RibFactorLaw):
    """The paper's rule: 0 / 0.6 / 0.95 / 1 by ratio class, lower for wide spacing.

    ======================  ====================  =====================
    ratio                   spacing ≤ 5.08 mm     spacing ≥ 10.16 mm
    ======================  ====================  =====================
    0 (plain groove)        0                     0
    0 < ratio < 0.5         0.6 (paper)           0.4 (estimated)
    0.5 ≤ ratio < 1         0.95 (paper)          0.75 (estimated)
    1 (contact surface)     1                     1
    ======================  ====================  =====================

    Between 5.08 and 10.16 mm the factor is linear in spacing.

    Examples
    --------
    >>> law = PaperRibFactorLaw()
    >>> law.factor([0.0, 0.25, 0.5, 0.75], 0.004).tolist()
    [0.0, 0.6, 0.95, 0.95]
    """

    name = "paper"
    #: Estimated factors at 0.4 in spacing for the (low, high) ratio classes.
    WIDE_FACTORS = (0.4, 0.75)

    def _factor(self, ratio, spacing):
        # 0 at s <= 0.2 in, 1 at s >= 0.4 in: the weight of the estimated wide values
        wide = np.clip((spacing - PAPER_SPACING_M) / (WIDE_SPACING_M - PAPER_SPACING_M), 0, 1)
        low = PAPER_LOW_FACTOR + wide * (self.WIDE_FACTORS[0] - PAPER_LOW_FACTOR)
        high = PAPER_HIGH_FACTOR + wide * (self.WIDE_FACTORS[1] - PAPER_HIGH_FACTOR)
        return np.select(
            [ratio <= 0, ratio < PAPER_RATIO_SPLIT, ratio < 1],
            [0.0, low, high],
            default=1.0,
        )

    def describe(self):
        return "paper rule: 0.6 (ratio < 0.5) / 0.95 (ratio >= 0.5) at spacing <= 5.08 mm"


class TableRibFactorLaw(RibFactorLaw):
    """Bilinear interpolation of a ratio × spacing table of rib factors.

    Outside the spacing range the nearest column is used (no extrapolation);
    the ratio axis must cover [0, 1].

    Parameters
    ----------
    ratios : array_like
        Increasing rib-height ratios [-], from 0 to 1.
    spacings_m : array_like
        Increasing spacings [m], > 0 (one or more).
    factors : array_like
        T [-], shape (len(ratios), len(spacings_m)), in [0, 1], 0 in the
        ratio-0 row and non-decreasing along the ratio axis.
    name : str
        Law name.
    estimated : array_like of bool, optional
        Same shape as ``factors``: True marks entries that are estimates.
    provenance : dict, optional
        Where the table comes from.

    Examples
    --------
    >>> law = TableRibFactorLaw([0, 1], [0.005], [[0.0], [1.0]], name="linear")
    >>> float(law.factor(0.3, 0.005))
    0.3
    """

    def __init__(self, ratios, spacings_m, factors, name="table", estimated=None, provenance=None):
        ratios = _checks.as_finite_array(f"{name}.ratios", ratios)
        spacings = _checks.as_finite_array(f"{name}.spacings_m", spacings_m)
        factors = _checks.as_finite_array(f"{name}.factors", factors)
        if ratios.ndim != 1 or ratios.size < 2 or np.any(np.diff(ratios) <= 0):
            raise TreadexError(f"{name}.ratios: must be >= 2 increasing values, got {describe(ratios.tolist())}")
        if ratios[0] != 0 or ratios[-1] != 1:
            raise TreadexError(f"{name}.ratios: must run from 0 to 1, got {ratios[0]:g}..{ratios[-1]:g}")
        if spacings.ndim != 1 or spacings.size < 1 or np.any(np.diff(spacings) <= 0) or spacings[0] <= 0:
            raise TreadexError(
                f"{name}.spacings_m: must be increasing values > 0, got {describe(spacings.tolist())}"
            )
        if factors.shape != (ratios.size, spacings.size):
            raise TreadexError(
                f"{name}.factors: shape {factors.shape} must be (ratios, spacings) = "
                f"({ratios.size}, {spacings.size})"
            )
        _checks.in_range(f"{name}.factors", factors, 0.0, 1.0)
        if np.any(factors[0] != 0):
            raise TreadexError(f"{name}.factors: the ratio-0 row must be 0, got {factors[0].tolist()}")
        if np.any(np.diff(factors, axis=0) < 0):
            raise TreadexError(f"{name}.factors: must not decrease with the ratio")
        if estimated is None:
            estimated = np.zeros(factors.shape, dtype=bool)
        else:
            estimated = np.asarray(estimated)
            if estimated.shape != factors.shape or estimated.dtype != bool:
                raise TreadexError(
                    f"{name}.estimated: must be booleans of shape {factors.shape}, got {describe(estimated.tolist())}"
                )
        self.name = str(name)
        self.ratios, self.spacings_m, self.factors, self.estimated = ratios, spacings, factors, estimated
        for array in (self.ratios, self.spacings_m, self.factors, self.estimated):
            array.setflags(write=False)
        self.provenance = dict(provenance or {})

    def _factor(self, ratio, spacing):
        from scipy.interpolate import RegularGridInterpolator

        if self.spacings_m.size == 1:
            return np.interp(ratio, self.ratios, self.factors[:, 0])
        grid = RegularGridInterpolator((self.ratios, self.spacings_m), self.factors, method="linear")
        clipped = np.clip(spacing, self.spacings_m[0], self.spacings_m[-1])
        points = np.stack([ratio.ravel(), clipped.ravel()], axis=-1)
        return grid(points).reshape(ratio.shape)

    def is_monotone(self):
        """True when T rises with the ratio and does not rise with the spacing."""
        return bool(np.all(np.diff(self.factors, axis=0) >= 0) and np.all(np.diff(self.factors, axis=1) <= 0))

    def to_dict(self):
        """The table in the JSON layout read by :meth:`from_json`."""
        return {
            "law": self.name,
            "ratios": self.ratios.tolist(),
            "spacings_m": self.spacings_m.tolist(),
            "factors": self.factors.tolist(),
            "estimated": self.estimated.tolist(),
            "provenance": self.provenance,
        }

    @classmethod
    def from_dict(cls, data, source="table"):
        """Build from ``{"law", "ratios", "spacings_m", "factors", "estimated"?, "provenance"?}``."""
        if not isinstance(data, dict):
            raise TreadexError(f"{source}: expected a JSON object, got {describe(data)}")
        missing = [key for key in ("ratios", "spacings_m", "factors") if key not in data]
        if missing:
            raise TreadexError(f"{source}: missing key(s) {missing}")
        estimated = data.get("estimated")
        if estimated is not None:
            estimated = np.asarray(estimated, dtype=object)
            if not all(isinstance(v, bool) for v in estimated.ravel()):
                raise TreadexError(f"{source}: 'estimated' must hold only true/false")
            estimated = estimated.astype(bool)
        return cls(
            data["ratios"],
            data["spacings_m"],
            data["factors"],
            name=str(data.get("law", "table")),
            estimated=estimated,
            provenance=data.get("provenance"),
        )

    @classmethod
    def from_json(cls, path):
        """Load a table law from a JSON file (layout of :meth:`to_dict`)."""
        from ..jsonfile import read_json

        data = read_json(path, "rib factor table", max_nesting=4, kind="rib factor table")
        return cls.from_dict(data, source=str(path))

    def describe(self):
        marked = int(self.estimated.sum())
        return f"table {self.name!r} ({self.ratios.size} ratios x {self.spacings_m.size} spacings, {marked} estimated)"


#: The documented monotone ratio × spacing table anchored on the paper's points.
#: Column 0.2 in: paper values (0.25 → 0.6, 0.5 and 0.75 → 0.95); the rows 0
#: and 1 hold by definition. Column 0.4 in: the paper says only "lower at each
#: ratio", so its entries between 0 and 1 are estimates.
ANCHORED_TABLE = TableRibFactorLaw(
    ratios=[0.0, 0.25, 0.5, 0.75, 1.0],
    spacings_m=[PAPER_SPACING_M, WIDE_SPACING_M],
    factors=[
        [0.0, 0.0],
        [PAPER_LOW_FACTOR, PaperRibFactorLaw.WIDE_FACTORS[0]],
        [PAPER_HIGH_FACTOR, PaperRibFactorLaw.WIDE_FACTORS[1]],
        [PAPER_HIGH_FACTOR, 0.8],
        [1.0, 1.0],
    ],
    name="table",
    estimated=[
        [False, False],
        [False, True],
        [False, True],
        [False, True],
        [False, False],
    ],
    provenance={
        "source": "paper, Figures 9-11 and the 0.95/0.6 rule (0.2 in spacing)",
        "estimated": "0.4 in column: the paper gives no numbers, only 'lower at each ratio'",
    },
)

LAW_NAMES = ("paper", "table", "fe")


def rib_factor_law(law=None):
    """The rib-factor law called ``law`` (``"paper"``, ``"table"``, ``"fe"``), or ``law`` itself.

    Parameters
    ----------
    law : str or RibFactorLaw or None
        ``None`` or ``"paper"`` → :class:`PaperRibFactorLaw`; ``"table"`` →
        :data:`ANCHORED_TABLE`; ``"fe"`` → the FE-computed table in
        ``core/data/rib_factor_fe.json``; a :class:`RibFactorLaw` is returned
        unchanged.

    Returns
    -------
    RibFactorLaw

    Raises
    ------
    TreadexError
        For an unknown name, or ``"fe"`` before the FE table file exists.

    Examples
    --------
    >>> rib_factor_law().name
    'paper'
    """
    if law is None:
        return PaperRibFactorLaw()
    if isinstance(law, RibFactorLaw):
        return law
    if not isinstance(law, str):
        raise TreadexError(f"rib_factor_law: expected a name or a RibFactorLaw, got {describe(law)}")
    key = law.strip().lower()
    if key == "paper":
        return PaperRibFactorLaw()
    if key == "table":
        return ANCHORED_TABLE
    if key == "fe":
        if not FE_TABLE_PATH.exists():
            raise TreadexError(
                f"rib_factor_law: 'fe' needs the FE-computed table {FE_TABLE_PATH}, which is missing "
                "(make it with patterns/make_rib_factor_table.py)"
            )
        return TableRibFactorLaw.from_json(FE_TABLE_PATH)
    raise TreadexError(f"rib_factor_law: unknown law {law!r}; valid: {', '.join(LAW_NAMES)}")

