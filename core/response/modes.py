"""The belt's modes: shapes, natural frequencies and modal masses, in a frame that does not rotate.

A mode is a circumferential shape X_c(x) times a lateral shape Y_l(y):

* circumferential, with x the arc length forward of the patch centre: column c = 0 is
  n = 0 (X = 1); columns 2n − 1 and 2n are cos(n·x/R) and sin(n·x/R), n = 1 … N;
* lateral, with y from the belt's centre line: the plate's sin(l·π·(y + b/2)/b),
  l = 1 … L; the ring's one uniform shape (l = 0).

The modes are orthogonal over the belt: ∫X_c² dx = 2πR (n = 0) or πR, ∫Y_l² dy = b/2
(plate) or b (ring), so the modal mass is m''·∫X_c²dx·∫Y_l²dy. A mode is kept when
its natural frequency is at most the cutoff; as the frequency grows with n and l,
the kept set is a corner of the (l, c) grid, which the arrays hold whole (masked).
"""

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import TreadexError
from .belt import natural_frequency

#: Largest circumferential and lateral orders a mode set may hold (far above a 20 kHz cutoff of any plausible belt).
MAX_CIRCUMFERENTIAL_ORDER, MAX_LATERAL_ORDER = 2000, 400


@dataclass(frozen=True, eq=False)
class BeltModes:
    """The kept modes of a belt: orders, natural frequencies [Hz] and modal masses [kg] on the (l, c) grid."""

    belt: object  #: the :class:`~core.response.belt.Belt`
    cutoff: float  #: modes with a natural frequency at most this are kept [Hz]
    circumferential_orders: np.ndarray  #: n of each column c, (C,)
    sine: np.ndarray  #: True where column c is sin(n·x/R), (C,)
    lateral_orders: np.ndarray  #: l of each row, (L,)

    @cached_property
    def frequency(self):
        """Natural frequency of mode (l, c) [Hz], (L, C)."""
        return natural_frequency(self.belt, self.circumferential_orders[None, :], self.lateral_orders[:, None])

    @cached_property
    def kept(self):
        """Mask of the modes at or below the cutoff, (L, C)."""
        return self.frequency <= self.cutoff

    @property
    def count(self):
        """Number of kept modes (a cos and a sin shape of one order count as two)."""
        return int(self.kept.sum())

    @cached_property
    def modal_mass(self):
        """m''·∫X_c²dx·∫Y_l²dy [kg], (L, C)."""
        return self.belt.mass_per_area * self.lateral_norm[:, None] * self.circumferential_norm[None, :]

    @cached_property
    def circumferential_norm(self):
        """∫X_c² dx over the circumference [m], (C,)."""
        return np.where(self.circumferential_orders == 0, 2.0, 1.0) * math.pi * self.belt.radius

    @cached_property
    def lateral_norm(self):
        """∫Y_l² dy over the width [m], (L,)."""
        half = 1.0 if self.belt.model == "ring" else 0.5
        return np.full(self.lateral_orders.size, half * self.belt.width)

    def circumferential_shapes(self, x):
        """X_c at arc positions x forward of the patch centre [m] → (len(x), C) [-]."""
        phase = np.asarray(x, float)[:, None] * (self.circumferential_orders[None, :] / self.belt.radius)
        return np.where(self.sine[None, :], np.sin(phase), np.cos(phase))

    def lateral_shapes(self, y):
        """Y_l at lateral positions y from the belt's centre line [m] → (len(y), L) [-]."""
        y = np.asarray(y, float)
        if self.belt.model == "ring":
            return np.ones((y.size, 1))
        return np.sin(np.pi * (y[:, None] + self.belt.width / 2) * self.lateral_orders[None, :] / self.belt.width)

    def shapes(self, x, y):
        """φ(l, c) at the points (x[k], y[k]) [-], (points, L, C)."""
        x, y = np.atleast_1d(np.asarray(x, float)), np.atleast_1d(np.asarray(y, float))
        return self.lateral_shapes(y)[:, :, None] * self.circumferential_shapes(x)[:, None, :]

    def natural_frequencies(self, below):
        """The modes (n, m, f) below ``below`` [Hz], one entry per order pair, sorted by f."""
        f = natural_frequency(self.belt, *np.meshgrid(np.arange(self.circumferential_orders.max() + 1),
                                                       self.lateral_orders, indexing="xy"))
        rows, cols = np.nonzero(f < below)
        table = sorted(zip(f[rows, cols].tolist(), cols.tolist(), self.lateral_orders[rows].tolist()))
        return [{"n": int(n), "m": int(m), "f": float(freq)} for freq, n, m in table]


def belt_modes(belt, cutoff, max_circumferential_order=MAX_CIRCUMFERENTIAL_ORDER,
               max_lateral_order=MAX_LATERAL_ORDER):
    """The modes of ``belt`` whose natural frequency is at most ``cutoff`` [Hz].

    Parameters
    ----------
    belt : core.response.belt.Belt
    cutoff : float
        Highest natural frequency kept [Hz].
    max_circumferential_order, max_lateral_order : int
        Caps on n and on the lateral order l (a belt below the cutoff at the cap keeps only up to it).

    Returns
    -------
    BeltModes

    Raises
    ------
    TreadexError
        When no mode lies below the cutoff.

    Examples
    --------
    >>> from core.response.belt import Belt
    >>> modes = belt_modes(Belt(model="ring"), 200.0)
    >>> modes.circumferential_orders.tolist()[:5], modes.lateral_orders.tolist()
    ([0, 1, 1, 2, 2], [0])
    """
    if not cutoff > 0:
        raise TreadexError(f"belt.mode_cutoff: must be > 0, got {cutoff!r} Hz")
    lateral = np.array([0]) if belt.model == "ring" else np.arange(1, max_lateral_order + 1)
    first = natural_frequency(belt, 0, lateral)
    lateral = lateral[first <= cutoff]
    if lateral.size == 0:
        raise TreadexError(f"belt.mode_cutoff: {cutoff:g} Hz lies below the lowest mode "
                           f"({float(first[0]):.4g} Hz); raise it")
    orders = np.arange(max_circumferential_order + 1)
    top = int(orders[natural_frequency(belt, orders, lateral[0]) <= cutoff].max())
    n = np.arange(1, top + 1)
    circumferential = np.concatenate([[0], np.repeat(n, 2)])
    sine = np.concatenate([[False], np.tile([False, True], top)])
    return BeltModes(belt=belt, cutoff=float(cutoff), circumferential_orders=circumferential, sine=sine,
                     lateral_orders=lateral)
