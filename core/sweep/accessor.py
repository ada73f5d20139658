"""``dataset.treadex``: a sweep's dataset summarised (its axes, outcome, metrics and base design) in a notebook.

An xarray Dataset has its own ``repr``; the accessor gives the sweep's summary beside it
(:func:`sweep_rows`): ``ds.treadex`` as the last line of a cell shows the table.
"""

import numpy as np
import xarray as xr

from ..rich import KEY_DIGITS, html_table, number, text_table
from .dataset import NOT_RUN, OK, base_design, failures


def sweep_rows(dataset):
    """A sweep's dataset (:func:`core.sweep.run_sweep`): its axes, outcome, metrics and base design."""
    status = np.asarray(dataset["status"].values).reshape(-1)
    axes = " × ".join(f"{name} ({dataset.sizes[name]})" for name in dataset["status"].dims)
    metrics = [name for name in dataset.data_vars if dataset[name].dims == dataset["status"].dims
               and name != "status"]
    rows = [("axes", axes, ""),
            ("points ok", f"{int(np.sum(status == OK))} of {status.size}", ""),
            ("failed", number(len(failures(status))), ""),
            ("not run", number(int(np.sum(status == NOT_RUN))), ""),
            ("metrics", ", ".join(metrics), ""),
            ("workers", number(dataset.attrs.get("workers", 1)), ""),
            ("wall time", number(dataset.attrs.get("wall_s")), "s")]
    if "base_design" in dataset.attrs:
        rows.insert(0, ("base design key", base_design(dataset).key[:KEY_DIGITS], ""))
    return "Sweep", rows


@xr.register_dataset_accessor("treadex")
class SweepSummary:
    """The summary of a sweep's dataset (:func:`core.sweep.run_sweep`): ``repr`` as text, ``_repr_html_`` a table."""

    def __init__(self, dataset):
        self._dataset = dataset

    def summary(self):
        """``(title, rows)`` of the sweep (rows are ``(name, value, unit)``)."""
        return sweep_rows(self._dataset)

    def __repr__(self):
        return text_table(*self.summary())

    def _repr_html_(self):
        return html_table(*self.summary())
