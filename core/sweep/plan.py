"""A sweep's points: a base design, its axes, and how they combine (a product, or zipped)."""

import math
from dataclasses import dataclass

import numpy as np

from ..design import Design
from ..errors import TreadexError, describe
from .axes import Axis, make_axis, parse_axis

#: Most points one sweep may have.
MAX_POINTS = 100_000
#: The dimension of a zipped sweep.
POINT = "point"


@dataclass(frozen=True)
class SweepPlan:
    """The points of a sweep.

    Attributes
    ----------
    base : Design
        What every point starts from.
    axes : tuple of Axis
        The swept fields.
    zipped : bool
        False: every combination (a product, one dimension per axis); True: the
        axes advance together (one ``point`` dimension, the axes its coordinates).
    """

    base: Design
    axes: tuple
    zipped: bool = False

    @property
    def dims(self):
        return (POINT,) if self.zipped else tuple(a.name for a in self.axes)

    @property
    def shape(self):
        return (len(self.axes[0]),) if self.zipped else tuple(len(a) for a in self.axes)

    @property
    def size(self):
        return math.prod(self.shape)

    def index(self, flat):
        """The point's index along each axis."""
        if self.zipped:
            return tuple(flat for _ in self.axes)
        return tuple(int(i) for i in np.unravel_index(flat, self.shape))

    def changes(self, flat):
        """``{path: SI value}`` of a point (its design is ``base.replace(changes)``)."""
        return {axis.path: axis.si_values[i] for axis, i in zip(self.axes, self.index(flat))}

    def label(self, flat):
        """The point as typed: ``"operating.speed_kmh=80, road.seed=2"``."""
        return ", ".join(f"{a.name}={a.values[i]:g}" for a, i in zip(self.axes, self.index(flat)))


def make_plan(base, axes, zipped=False):
    """A :class:`SweepPlan`, checked: TreadexError naming the bad axis.

    Parameters
    ----------
    base : Design
    axes : sequence of Axis or str, or dict
        Axes, ``"path=values"`` texts, or ``{name: values}`` (values as text or numbers).
    zipped : bool
    """
    if not isinstance(base, Design):
        raise TreadexError(f"sweep: expected a Design as the base, got {type(base).__name__}")
    if isinstance(axes, dict):
        axes = [make_axis(name, values, base) for name, values in axes.items()]
    elif isinstance(axes, (str, Axis)):
        axes = [axes]
    else:
        axes = [a if isinstance(a, Axis) else parse_axis(a, base) for a in axes]
    if not axes:
        raise TreadexError("vary: give at least one field to sweep (e.g. --vary road.seed=1,2,3)")
    seen = {}
    for axis in axes:
        if axis.path in seen:
            raise TreadexError(f"vary: {axis.path} is swept twice ({seen[axis.path]} and {axis.name})")
        seen[axis.path] = axis.name
    if zipped and len({len(a) for a in axes}) > 1:
        sizes = ", ".join(f"{a.name} {len(a)}" for a in axes)
        raise TreadexError(f"zip: zipped axes need the same number of values, got {sizes}")
    if zipped and any(a.name == POINT for a in axes):
        raise TreadexError(f"vary: {POINT!r} is the dimension of a zipped sweep, not a field")
    plan = SweepPlan(base, tuple(axes), bool(zipped))
    if plan.size > MAX_POINTS:
        raise TreadexError(f"sweep: {plan.size} points; at most {MAX_POINTS} (zip the axes, or sweep fewer values)")
    return plan


def point_design(plan, flat):
    """The design of a point, or the one-line reason it cannot be made (a value outside its field's range)."""
    try:
        return plan.base.replace(plan.changes(flat)), None
    except TreadexError as exc:
        return None, f"{plan.label(flat)}: {exc}"
    except (TypeError, ValueError) as exc:  # a plain dataclass's own check
        return None, f"{plan.label(flat)}: {describe(str(exc), 200)}"


def roll_group(design, base):
    """Points of one group share one roll: the same design but for the speed (the method is quasi-static).

    A run given as a duration has as many steps as the speed makes, so there the
    speed is part of the group.
    """
    if design.operating.duration is not None:
        return design.key
    return design.replace("operating.speed", base.operating.speed).key
