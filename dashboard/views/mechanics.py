"""The Tread mechanics tab: the plane-strain FE tread section (issue 7), the core's ``mechanics`` stage drawn.

:func:`core.simulation.solve_mechanics` solves the design's ``mechanics`` section
through the shared cache, so a second session's solve of the same section is a cache
hit. The solve is a job of the session's runner (:mod:`dashboard.background`); one
that is not cached is built in a child process (:meth:`core.jobs.Job.in_child`:
spawned, so it imports the core only), because the core has no point at which a
solve could stop and a process can be stopped: :meth:`MechanicsView.cancel`, which
the app calls when the session ends. It also leaves the server's interpreter free
for the other sessions while it runs (docs/performance.md).
"""

import panel as pn

from core.simulation import solve_mechanics

from .. import plots
from ..forms import SettingsForm
from ..literal import markdown_text
from .base import TabView


class MechanicsView(TabView):
    """Mesh and stress, carcass-line stress, stress histories and FRF of the design's tread section."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        m = state.mechanics
        self.solve_button = pn.widgets.Button(label="Solve", color="primary", width=120)
        self.solve_button.on_click(self._clicked)
        inputs = SettingsForm(m, m.basic_names(), notify=state.reject)
        advanced = pn.Card(SettingsForm(m, m.advanced_names(), notify=state.reject), title="Advanced",
                           collapsed=True)
        self._plots = pn.Column(pn.pane.Markdown("Press **Solve** (about 5 s)."), sizing_mode="stretch_width")
        self.progress = pn.indicators.Progress(active=False, width=150, visible=False)
        self._layout = pn.Row(pn.Column("### Section", inputs, advanced, pn.Row(self.solve_button, self.progress),
                                        width=300),
                              self._plots, sizing_mode="stretch_width")
        self._job = None  # the last solve started (a core.jobs.Job)
        self._follow(state)
        self.param.watch(lambda *events: self._draw(), ["mechanics_result", "units"])  # while shown (see TabView)
        self._draw()  # a section solved before this view was built

    def _clicked(self, event):
        self.solve()

    def solve(self):
        """Solve the design's section as a job (a child process if not cached; the page stays live).

        Returns True when a result was published by the time it returns (unserved),
        False when the section was refused or the solve still runs.
        """
        if self._job is not None and self.state.jobs.polling(self._job):
            return False
        mechanics = self.state.design.mechanics
        self.progress.param.update(visible=True, active=True)
        self.solve_button.disabled = True
        self._plots.loading = True

        def done(job):
            self._plots.loading = False
            self.solve_button.disabled = False
            self.progress.param.update(visible=False, active=False)
            if job.status == "done":
                self.state.apply_mechanics(job.result)
            elif job.status == "failed":
                self.state.reject(job.error)

        self._job = self.state.jobs.job("FE solve", lambda job: solve_mechanics(mechanics, elsewhere=job.in_child))
        self.state.jobs.start(self._job, done=done)
        return self._job.status == "done"

    def cancel(self):
        """Stop the solve this view started, if it still runs (its child process is ended)."""
        self.state.jobs.drop(self._job)

    def _draw(self):
        result = self.mechanics_result
        if result is None:
            return
        units = self.units
        rib, single, frf = result.rib, result.single, result.frf
        notes = "; ".join(markdown_text(n) for n in result.notes) or "none"
        # one plot per row: side by side, their titles would be cut at the narrow widths of a laptop
        self._plots.objects = [
            pn.pane.HoloViews(plots.mesh_plot(rib.field, units, f"Rib cell (r = {result.section.rib_ratio:g}): "
                                                                "mesh and −σ_yy"), linked_axes=False),
            pn.pane.HoloViews(plots.carcass_stress(rib, units), linked_axes=False, sizing_mode="stretch_width"),
            pn.pane.HoloViews(plots.single_block(single, units), linked_axes=False, sizing_mode="stretch_width"),
            pn.pane.HoloViews(plots.stress_histories(frf, units), linked_axes=False, sizing_mode="stretch_width"),
            pn.pane.HoloViews(plots.frf_plot(frf, "magnitude"), linked_axes=False, sizing_mode="stretch_width"),
            pn.pane.HoloViews(plots.frf_plot(frf, "phase"), linked_axes=False, sizing_mode="stretch_width"),
            pn.pane.Markdown(
                f"Rib factor **{rib.rib_factor:.3f}** (paper: 0.95 for closely spaced elements, 0.6 for low ribs); "
                f"edge/centre **{single.edge_to_centre_ratio:.3f}** (paper ~1.25, square edges, no undertread); FRF "
                f"peak {frf.peak_frequency:.0f} Hz vs rod {frf.rod_frequency:.0f} Hz (resolution "
                f"{frf.frequency_resolution:.0f} Hz). Static model: {result.static_model}. Solver notes: {notes}.",
                sizing_mode="stretch_width"),
        ]

    def __panel__(self):
        return self._layout
