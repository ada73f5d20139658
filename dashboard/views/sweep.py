"""The Sweep tab: the design in force at every value of one or two of its fields, and the design against a baseline.

The tab has two parts, *Sweep* and *Compare* (:class:`~dashboard.views.compare.CompareView`:
the design in force against a pinned baseline). The sweep (:func:`core.sweep.run_sweep`)
starts from the design in force when *Run* is pressed and is a job of the session's runner
(:mod:`dashboard.background`), in this process (*Workers* 1) or on a local Dask cluster of
that many processes. It reports each finished point, and a periodic callback of the session draws the progress;
*Cancel* stops it before its next point (the points not run stay "not run"). A point that
fails is recorded and the sweep goes on: the status line counts the failures and gives the
first reason, and the line plot marks where they lie.

The chosen metric is drawn against the parameter (a line), or against both (a heatmap).
A sweep over the speed keeps the spectra, and its Campbell diagram shows the leading
zone's level against speed and frequency with the pitch harmonics h·N·V/C over it. Bad
input (values text, a field twice, too many points, the workers) is refused aloud through
the state, and the last result stays.
"""

import io
import os
import tempfile
from pathlib import Path

import holoviews as hv
import numpy as np
import panel as pn
import param

from core.errors import TreadexError
from core.sweep import SCALARS, campbell, make_axis, make_plan, run_sweep, speed_axis, write_dataset
from core.sweep.dataset import NOT_RUN, OK, failures
from core.sweep.metrics import DEFAULT_METRICS, RESPONSE_METRICS

from .. import plots
from ..literal import markdown_text
from .base import TabView
from .compare import CompareView

#: The fields a designer sweeps, by the name typed (a unit suffix gives the unit), and their first values.
PARAMETERS = {
    "operating.speed_kmh": "40:120:9",
    "operating.load_n": "3000:5000:5",
    "road.seed": "1:6:6",
    "road.mpd_mm": "0.4:1.6:4",
    "footprint.length_mm": "120:160:5",
    "footprint.width_mm": "100:140:5",
    "footprint.shoulder_ratio": "0.8:1.2:5",
    "compound.modulus_mpa": "2:6:5",
    "compound.depth_mm": "5:10:6",
    "operating.revolutions": "1:3:3",
}
#: The second parameter's choice of none.
NONE = "(none)"
#: Most points a sweep of the app may have (``treadex sweep`` runs more, and on a cluster).
MAX_POINTS = 200
#: Pitch harmonics drawn on the Campbell diagram.
HARMONICS = 4
#: Dynamic range of the Campbell diagram's colours below its highest level [dB].
CAMPBELL_RANGE_DB = 60.0
#: Zone of the metrics and of the Campbell diagram.
ZONE = "leading"


class SweepForm(param.Parameterized):
    """What to sweep, as the designer types it: up to two fields, their values, and the workers.

    The boxes carry no hard bounds (a browser would keep a value typed outside them and
    send nothing); :meth:`checked` refuses a bad one aloud when the sweep starts.
    """

    first = param.Selector(default="operating.speed_kmh", objects=list(PARAMETERS), label="Parameter",
                           doc="The design field swept (its name's suffix is the unit the values are typed in).")
    first_values = param.String(default=PARAMETERS["operating.speed_kmh"], label="Values",
                                doc="A:B:K (K values from A to B, both included) or a list a,b,c.")
    second = param.Selector(default=NONE, objects=[NONE, *PARAMETERS], label="Second parameter",
                            doc="A second field: every combination of the two is run.")
    second_values = param.String(default="", label="Second values", doc="A:B:K or a,b,c.")
    workers = param.Integer(default=1, allow_None=True, label="Workers",
                            doc="1: in the app's process; 2 or more: a local Dask cluster of that many processes.")

    @param.depends("first", watch=True)
    def _first_chosen(self):
        self.first_values = PARAMETERS[self.first]

    @param.depends("second", watch=True)
    def _second_chosen(self):
        self.second_values = PARAMETERS.get(self.second, "")

    def checked(self, design):
        """The sweep's axes and workers for ``design``; TreadexError naming the box and its value when one is bad."""
        cores = os.cpu_count() or 1
        if self.workers is None or not 1 <= self.workers <= cores:
            raise TreadexError(f"Workers: {self.workers} refused: it must be between 1 and {cores} "
                               "(the cores of this machine)")
        chosen = [(self.first, self.first_values)]
        if self.second != NONE:
            chosen.append((self.second, self.second_values))
        plan = make_plan(design, [make_axis(name, values, design) for name, values in chosen])
        if plan.size > MAX_POINTS:
            raise TreadexError(f"sweep: {plan.size} points; the app runs at most {MAX_POINTS} "
                               "(treadex sweep runs more, and on a cluster)")
        return plan.axes, int(self.workers)


def _axis_label(dataset, name):
    unit = dataset[name].attrs.get("units", "1")
    return f"{name} [{unit}]" if unit and unit != "1" else name


def summary(dataset):
    """The outcome of a sweep in one line: points ok, failed (and the first reason), not run; time and workers."""
    status = np.asarray(dataset["status"].values).reshape(-1)
    total = status.size
    ok = int(np.sum(status == OK))
    failed = failures(status)
    not_run = int(np.sum(status == NOT_RUN))
    axes = " × ".join(f"{name} ({dataset.sizes[name]})" for name in dataset["status"].dims)
    workers = dataset.attrs.get("workers", 1)
    parts = [f"{ok} of {total} points ok"]
    if failed:
        first = failed[0].removeprefix("failed: ")
        parts.append(f"{len(failed)} failed (first: {markdown_text(first)})")
    if not_run:
        parts.append(f"{not_run} not run")
    done = "Cancelled" if not_run else "Done"
    return (f"**{done}**: {', '.join(parts)}; {markdown_text(axes)}, {dataset.attrs.get('wall_s', 0.0):.1f} s on "
            f"{workers} worker{'s' if workers != 1 else ''}.")


def metric_plot(dataset, metric, units):
    """The metric against the sweep's parameter (a line, failed points marked) or both parameters (a heatmap).

    A parameter swept at one value only is held there (a line against the other).
    """
    unit, description = SCALARS[metric]
    label, shown = plots.metric_display(unit, units)
    values = dataset[metric]
    dims = list(values.dims)
    varied = [d for d in dims if dataset.sizes[d] > 1]
    title = f"{metric} ({dataset.attrs.get('zone', ZONE)} zone)"
    vdim = hv.Dimension("metric", label=f"{metric} [{label}]" if label and label != "1" else metric)
    if len(varied) == 2:
        x_name, y_name = dims
        z = shown(values.transpose(y_name, x_name).values)  # rows along y: QuadMesh takes (y, x)
        mesh = hv.QuadMesh((np.asarray(dataset[x_name].values, float), np.asarray(dataset[y_name].values, float), z),
                           kdims=[hv.Dimension("x", label=_axis_label(dataset, x_name)),
                                  hv.Dimension("y", label=_axis_label(dataset, y_name))], vdims=[vdim])
        return mesh.opts(cmap="viridis", colorbar=True, responsive=True, height=380, tools=["hover"],
                         title=title,
                         clipping_colors={"NaN": "#d9d9d9"})
    name = varied[0] if varied else dims[0]
    line = values.isel({d: 0 for d in dims if d != name})
    status = dataset["status"].isel({d: 0 for d in dims if d != name}).values
    x = np.asarray(dataset[name].values, float)
    y = shown(line.values)
    kdim = hv.Dimension("parameter", label=_axis_label(dataset, name))
    held = ", ".join(f"{d} = {dataset[d].values[0]:g}" for d in dims if d != name)
    layers = [hv.Curve((x, y), kdim, vdim), hv.Scatter((x, y), kdim, vdim).opts(size=7)]
    failed = x[(status != OK) & (status != NOT_RUN)]
    if failed.size:
        layers.append(hv.VLines(list(failed), label="failed point").opts(color="#ff3b30", line_dash="dashed",
                                                                           line_width=1.5))
    return hv.Overlay(layers).opts(
        hv.opts.Curve(responsive=True, height=380, tools=["hover"], framewise=True),
        hv.opts.Overlay(title=f"{title} against {name}" + (f" ({held})" if held else ""), legend_position="right"))


def campbell_plot(dataset, units, at=None):
    """The Campbell diagram of a speed sweep: level against speed and frequency, the pitch harmonics over it.

    With a second parameter the diagram is of one of its values: ``at``, or its first.
    """
    name = speed_axis(dataset)
    other = [d for d in dataset["status"].dims if d != name]
    chosen = dataset
    held = ""
    if other:
        values = list(dataset[other[0]].values)
        value = at if at in values else values[0]
        chosen = dataset.sel({other[0]: value})
        held = f" at {other[0]} = {value:g}"
    diagram = campbell(chosen, zone=ZONE, harmonics=HARMONICS)
    label, shown = plots.metric_display("dB re 1 N", units)
    level = shown(diagram.level.T)  # (frequency, speed): QuadMesh takes rows along y
    speed_dim = hv.Dimension("speed", label=f"{diagram.axis} [{diagram.unit}]")
    frequency_dim = hv.Dimension("frequency", label="frequency [Hz]")
    finite = level[np.isfinite(level)]
    top = float(finite.max()) if finite.size else 0.0
    mesh = hv.QuadMesh((diagram.speed, diagram.frequency, level), kdims=[speed_dim, frequency_dim],
                       vdims=[hv.Dimension("level", label=f"level [{label}]")]).opts(
        cmap="inferno", colorbar=True, clim=(top - CAMPBELL_RANGE_DB, top), tools=["hover"])
    lines = [hv.Curve((diagram.speed, diagram.orders[h]), speed_dim, frequency_dim,
                      label=f"{h}× pitch frequency").opts(line_width=1.5, line_dash="dashed")
             for h in sorted(diagram.orders)]
    return hv.Overlay([mesh, *lines]).opts(
        hv.opts.Curve(color=hv.Cycle(["#ffffff", "#4fc3f7", "#a5d6a7", "#fff176", "#ce93d8", "#ffab91"])),
        hv.opts.QuadMesh(responsive=True, height=420, ylim=(0, float(diagram.frequency[-1]))),
        hv.opts.Overlay(title=f"Campbell diagram of the {ZONE} zone{held}", legend_position="right"))


class SweepView(TabView):
    """Sweep one or two design fields from the design in force (a metric against them, Campbell, the dataset);
    its second part compares the design in force with a pinned baseline (:attr:`compare`)."""

    metric = param.Selector(default="overall_level", objects=[*DEFAULT_METRICS, *RESPONSE_METRICS], label="Metric",
                            doc="Scalar metric of the leading zone (or of the belt's response: each point then "
                                "drives the belt too, about a second more) drawn against the parameters.")
    campbell_at = param.Selector(default=None, objects=[], allow_None=True, label="Campbell diagram at",
                                 doc="Value of the second parameter the Campbell diagram is drawn at.")
    dataset = param.Parameter(default=None, precedence=-1, doc="The last sweep's xarray Dataset.")
    running = param.Boolean(default=False, precedence=-1, doc="A sweep is running.")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.form = SweepForm()
        self._follow(state)
        self.job = None  # the last sweep started (a core.jobs.Job)
        self._revision, self._drawn = None, True  # the state's revision it started from; its end drawn
        self.run_button = pn.widgets.Button(label="Run", color="primary", css_classes=["w-sweep-run"])
        self.cancel_button = pn.widgets.Button(label="Cancel", disabled=True, css_classes=["w-sweep-cancel"])
        self.run_button.on_click(lambda event: self.start())
        self.cancel_button.on_click(lambda event: self.job is not None and self.job.cancel())
        self.bar = pn.indicators.Progress(value=0, max=1, sizing_mode="stretch_width", bar_color="primary")
        self.status = pn.pane.Markdown("Choose a parameter and its values, then **Run**: the design in force is "
                                       "rolled at every value.", css_classes=["w-sweep-status"],
                                       sizing_mode="stretch_width")
        self.download = pn.widgets.FileDownload(callback=self._netcdf, filename="treadex-sweep.nc",
                                                label="Download dataset (NetCDF)", color="success", disabled=True,
                                                sizing_mode="stretch_width", css_classes=["w-sweep-download"])
        widgets = {"first": pn.widgets.Select, "first_values": pn.widgets.TextInput, "second": pn.widgets.Select,
                   "second_values": pn.widgets.TextInput, "workers": pn.widgets.IntInput}
        form = pn.Column(*[kind.from_param(self.form.param[name], width=280,
                                           css_classes=[f"w-sweep-{name.replace('_', '-')}"])
                           for name, kind in widgets.items()])
        self.metric_pane = pn.pane.HoloViews(self._empty(), sizing_mode="stretch_width", linked_axes=False)
        self.campbell_pane = pn.pane.HoloViews(None, sizing_mode="stretch_width", linked_axes=False, visible=False)
        self.campbell_select = pn.widgets.Select.from_param(self.param.campbell_at, width=280, visible=False,
                                                            css_classes=["w-sweep-campbell-at"])
        self.param.watch(lambda *events: self._draw(), ["dataset", "metric", "units", "campbell_at"])
        sweep = pn.Row(
            pn.Column(form, pn.Row(self.run_button, self.cancel_button), self.bar, self.status,
                      pn.widgets.Select.from_param(self.param.metric, width=280, css_classes=["w-sweep-metric"]),
                      self.download, width=320),
            pn.Column(self.metric_pane, self.campbell_select, self.campbell_pane, sizing_mode="stretch_width"),
            sizing_mode="stretch_width")
        self.compare = CompareView(state, shown=False)
        # two parts: a hidden part draws nothing (its text panes would take CDN stylesheets, see TabView)
        self.parts = pn.Tabs(("Sweep", sweep), ("Compare", self.compare), dynamic=True, sizing_mode="stretch_width")
        self.parts.param.watch(lambda event: self._part_shown(), "active")
        self.param.watch(lambda event: self._part_shown(), "shown")
        self._layout = self.parts

    @property
    def sweep_shown(self):
        """True while the tab shows its *Sweep* part."""
        return self.shown and self.parts.active == 0

    def _part_shown(self):
        self.compare.shown = self.shown and self.parts.active == 1
        if self.sweep_shown and self.job is not None and self.job.done and not self._drawn:
            self._report(self.job)  # a sweep that finished while the part was hidden

    # ------------------------------------------------------------------ the figures
    @staticmethod
    def _empty():
        return hv.Curve([], "parameter", "metric").opts(
            responsive=True, height=380, title="Run a sweep to draw a metric against a parameter")

    def _draw(self):
        dataset = self.dataset
        if dataset is None:
            return
        if self.metric not in dataset:  # a belt-response metric the sweep did not compute
            self.metric_pane.object = hv.Curve([], "parameter", "metric").opts(
                responsive=True, height=380,
                title=f"Run the sweep again to compute {self.metric} (the belt's response)")
        else:
            self.metric_pane.object = metric_plot(dataset, self.metric, self.units)
        speed = speed_axis(dataset)
        has_campbell = speed is not None and "amplitude" in dataset and dataset.sizes[speed] > 1
        other = [d for d in dataset["status"].dims if d != speed]
        self.campbell_select.visible = has_campbell and bool(other) and dataset.sizes[other[0]] > 1
        self.campbell_pane.visible = has_campbell
        if has_campbell:
            self.campbell_pane.object = campbell_plot(dataset, self.units, self.campbell_at)

    def _netcdf(self):
        if self.dataset is None:
            return None
        with tempfile.TemporaryDirectory(prefix="treadex-sweep-") as folder:
            path = write_dataset(self.dataset, Path(folder) / "sweep.nc")
            return io.BytesIO(path.read_bytes())

    # ------------------------------------------------------------------ the sweep
    def start(self):
        """Start a sweep of the design in force (in a thread; progress drawn here); False on bad input."""
        if self.running:
            return False
        design = self.state.design
        try:
            axes, workers = self.form.checked(design)
        except TreadexError as exc:
            return self.state.reject(str(exc))
        spectra = any(axis.path == "operating.speed" for axis in axes)
        total = int(np.prod([len(axis) for axis in axes]))
        self._revision, self._drawn = self.state.revision, False
        self.running = True
        self.run_button.disabled, self.cancel_button.disabled = True, False
        self.bar.max, self.bar.value = total, 0
        self.status.object = f"Running: 0 of {total} points…"
        metrics = (*DEFAULT_METRICS, *([self.metric] if self.metric in RESPONSE_METRICS else []))

        def sweep(job):
            def advanced(done, total):
                job.update(done / max(total, 1), done=done, total=total)

            return run_sweep(design, axes, metrics=metrics, zone=ZONE, spectra=spectra, workers=workers,
                             progress=advanced, cancel=job.stopping)

        self.job = self.state.jobs.job("sweep", sweep)
        self.job.update(0.0, done=0, total=total)
        self.state.jobs.start(self.job, progress=self._report, done=self._report)
        return True

    def _report(self, job):
        """Draw the progress; once the sweep has ended, its result (a hidden part waits until it shows)."""
        if job is not self.job or not self.sweep_shown or self._drawn:
            return
        done, total = job.detail["done"], job.detail["total"]
        self.bar.max = max(1, int(total))
        self.bar.value = min(int(done), self.bar.max)
        if not job.done:
            cancelling = " (cancelling)" if job.stopping() else ""
            self.status.object = f"Running: {done} of {total} points…{cancelling}"
            return
        self.running = False
        self._drawn = True
        self.run_button.disabled, self.cancel_button.disabled = False, True
        if job.status != "done":
            self.status.object = "The sweep stopped: the last result is kept."
            self.state.reject(job.error or "sweep: cancelled")
            return
        dataset = job.result
        other = [d for d in dataset["status"].dims if d != speed_axis(dataset)]
        with param.parameterized.batch_call_watchers(self):
            if other:
                self.param.campbell_at.objects = [float(v) if isinstance(v, float) else int(v)
                                                  for v in dataset[other[0]].values.tolist()]
                self.campbell_at = self.param.campbell_at.objects[0]
            self.dataset = dataset
        self.download.disabled = False
        self.status.object = f"{summary(dataset)} From the design of run {self._revision}."

    def cancel(self):
        """Stop a running sweep (the session is ending)."""
        self.state.jobs.drop(self.job)

    def __panel__(self):
        return self._layout
