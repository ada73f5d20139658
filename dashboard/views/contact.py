"""R under both contact models side by side, where the run starts on the current road (part of the Footprint tab).

The half-space patch solve takes a second or more, so it runs on request, as a job
of the session's runner (:mod:`dashboard.background`): the design's ``contact
comparison`` stage (:attr:`core.simulation.Simulation.contact_comparison`); the
figures are those ``treadex road --contact halfspace --json`` prints. A new design
whose stage key differs (what the comparison reads changed) clears it.
"""

import numpy as np
import pandas as pd
import panel as pn
import param
from panel.viewable import Viewer

from .. import plots
from .. import units as du

#: Frame height and largest width of each R map [px]: two side by side in a 1366 px window.
MAP_HEIGHT, MAP_WIDTH = 240, 300
MODELS = {"winkler": "Winkler bedding", "halfspace": "elastic half-space"}


class ContactView(Viewer):
    """Winkler R beside half-space R at the run's first step, with each model's figures."""

    comparison = param.Parameter(default=None, precedence=-1, doc="The core ContactComparison shown (or None).")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.job = None  # the comparison being computed (a core.jobs.Job)
        self._design = self._key = None  # the design compared and its stage's key
        self.button = pn.widgets.Button(label="Compare the contact models", color="primary",
                                        css_classes=["w-contact-compare"], width=260)
        self.button.on_click(lambda event: self.start())
        self.status = pn.pane.Markdown(self._prompt(), sizing_mode="stretch_width", css_classes=["w-contact-status"])
        # two panes, not one hv.Layout: Panel sets its design on a layout's GridPlot model, which Bokeh refuses
        self.panes = {model: pn.pane.HoloViews(None) for model in MODELS}
        self.maps = pn.Row(*self.panes.values(), sizing_mode="stretch_width", visible=False)
        self.table = pn.pane.DataFrame(None, sizing_mode="stretch_width", visible=False, index=True,
                                       css_classes=["w-contact-table"])
        state.param.watch(self._new_design, "simulation")
        state.param.watch(lambda event: self._draw(), "units")
        self._layout = pn.Column(pn.pane.Markdown("#### Texture pressure R under both contact models"),
                                 pn.Row(self.button, self.status, sizing_mode="stretch_width"), self.maps, self.table,
                                 sizing_mode="stretch_width")

    def _prompt(self):
        return ("The bedding's R beside the half-space's (Tamaas) where the patch first stands on this road, at the "
                "nominal pressure F/A. The half-space solve takes a second or more.")

    def start(self):
        """Compute the comparison of the design in force as a job; False if one is running."""
        simulation = self.state.simulation
        jobs = self.state.jobs
        if simulation is None or (self.job is not None and jobs.polling(self.job)):
            return False
        self.button.disabled = True
        self.status.object = "Solving the half-space under the patch…"

        def progress(job):
            message = job.message or "half-space under the patch…"
            self.status.object = f"Solving the {message}"

        self.job = jobs.job("contact comparison",
                            lambda job: simulation.stage("contact comparison", progress=job.report))
        jobs.start(self.job, progress=progress, done=lambda job: self._finished(job, simulation))
        return True

    def _finished(self, job, simulation):
        if job is not self.job:  # a newer comparison
            return
        self.button.disabled = False
        if job.status != "done":
            self.status.object = "The comparison failed; the design is unchanged."
            if job.error is not None:
                self.state.reject(job.error)
            return
        self._design, self._key = simulation.design, simulation.key("contact comparison")
        self.comparison = job.result
        self._draw()

    def _new_design(self, event):
        """Clear a comparison the new design would change (its stage's key: what the comparison reads)."""
        if self.comparison is None or event.new is None:
            return
        if event.new.key("contact comparison") != self._key:
            self.state.jobs.drop(self.job)
            self.job, self.comparison, self._design, self._key = None, None, None, None
            self.button.disabled = False
            self.status.object = self._prompt()
            self.maps.visible = self.table.visible = False

    def _draw(self):
        c = self.comparison
        if c is None:
            return
        units = self.state.units
        fp = c.footprint
        label = du.label(units, "pressure")
        top = float(du.from_si(units, "pressure", max(c.winkler.R.max(), c.halfspace.R.max(), 1e-12)))
        for model, pane in self.panes.items():
            pane.object = plots.patch_image(du.from_si(units, "pressure", getattr(c, model).R), fp.dx, fp.dy, units,
                                            f"R, {MODELS[model]}", f"R [{label}]", cmap="magma", clim=(0, top),
                                            height=MAP_HEIGHT, max_width=MAP_WIDTH)
        self.table.object = figures_frame(c, self._design.operating.load, units)
        self.maps.visible = self.table.visible = True
        h = c.halfspace
        self.status.object = (f"p0 = {du.from_si(units, 'pressure', c.nominal_pressure):.4g} {label}; the half-space "
                              f"E* = {du.from_si(units, 'modulus', h.effective_modulus):.4g} "
                              f"{du.label(units, 'modulus')} (ν {h.poisson:g}) on "
                              f"{du.from_si(units, 'small_length', h.contact_cell[0]):.3g} × "
                              f"{du.from_si(units, 'small_length', h.contact_cell[1]):.3g} "
                              f"{du.label(units, 'small_length')} cells.")

    def cancel(self):
        """Stop a running comparison (the session is ending)."""
        self.state.jobs.drop(self.job)

    def __panel__(self):
        return self._layout


def figures_frame(comparison, load, units):
    """Each model's figures (:meth:`core.road.comparison.ContactComparison.figures`) as a table in display units."""
    figures = comparison.figures(load)
    pressure, force = du.label(units, "pressure"), du.label(units, "force")

    def p(value_kpa):
        return None if value_kpa is None else float(du.from_si(units, "pressure", value_kpa * 1e3))

    rows = {
        "contact [% of the patch]": lambda f: 100 * f["contact_fraction"],
        f"largest pressure [{pressure}]": lambda f: p(f["pressure_max_kpa"]),
        "mean gap [µm]": lambda f: f["mean_gap_um"],
        f"R largest [{pressure}]": lambda f: p(f["r_max_kpa"]),
        f"R mean [{pressure}]": lambda f: p(f["r_mean_kpa"]),
        f"load R carries [{force}]": lambda f: float(du.from_si(units, "force", f["texture_load_n"])),
        "share of the load [%]": lambda f: 100 * f["texture_share"],
        f"P_avg, Eq. 8 [{pressure}]": lambda f: p(f["p_avg_kpa"]),
        "solver iterations": lambda f: f["solver_iterations"],
        "solve [s]": lambda f: f["solve_s"],
    }
    frame = pd.DataFrame({MODELS[m]: [row(figures[m]) for row in rows.values()] for m in MODELS}, index=list(rows))
    return frame.map(lambda v: "—" if v is None or (isinstance(v, float) and np.isnan(v)) else f"{v:.4g}")
