"""Sweeps and comparisons: many designs, one labelled dataset.

A sweep is a base :class:`~core.design.Design` plus axes (dotted field paths → values),
combined as a product or zipped. :func:`run_sweep` simulates every point through
:func:`core.simulation.simulate`, the one path every face of treadex takes, in this
process or on ``dask.distributed`` (a local cluster, or a scheduler address), and
gives an xarray Dataset with the axes as dimensions. :func:`compare` sets two designs
side by side; :func:`campbell` reads the excitation against speed and frequency.
"""

from . import accessor as _accessor  # noqa: F401  (registers dataset.treadex)
from .axes import Axis, make_axis, parse_axis, parse_values, resolve_path
from .campbell_diagram import Campbell, campbell, speed_axis
from .comparison import changed_fields, compare
from .dataset import base_design, read_dataset, write_dataset
from .metrics import SCALARS
from .plan import SweepPlan, make_plan
from .run import run_sweep

__all__ = ["Axis", "Campbell", "SCALARS", "SweepPlan", "base_design", "campbell", "changed_fields", "compare",
           "make_axis", "make_plan", "parse_axis", "parse_values", "read_dataset", "resolve_path", "run_sweep",
           "speed_axis", "write_dataset"]
