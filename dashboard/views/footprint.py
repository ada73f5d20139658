"""The Footprint tab: G, R and P on the patch at a time step, animated by a Player; a tap adds a probe; R under
both contact models side by side (:mod:`dashboard.views.contact`).

The maps change with every Player step and every new road, so they are
:class:`~dashboard.live_plot.LivePlot` figures: drawn by HoloViews once, then updated in place.
"""

import panel as pn
import param

from core.roundoff import relative_error_relation

from .. import figures, plots
from ..live_plot import LivePlot, show_together
from .base import TabView
from .contact import ContactView

#: Frame sizes of the maps [px] (see dashboard.figures).
P_HEIGHT, P_WIDTH, MAP_HEIGHT, MAP_WIDTH = figures.P_HEIGHT, figures.P_WIDTH, figures.MAP_HEIGHT, figures.MAP_WIDTH


class FootprintView(TabView):
    """G, R and P on the patch at a time step, animated by a Player; tap the P map to add a probe."""

    step = param.Integer(default=0, bounds=(0, 1), precedence=1, doc="Time step shown.")
    fixed_colours = param.Boolean(default=True, precedence=2,
                                  doc="Keep the P colour range fixed over the run (max of the run).")

    updates_in_place = True

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._follow(state)
        self._sync_steps()
        self.param.watch(lambda e: self._sync_steps(), "run")  # before the plots below: bounds first
        # in place: a new step or road changes only arrays, the colour range and the title (see live_plot)
        self.p_map = LivePlot(on_tap=self._tapped)
        self.g_map, self.r_map = LivePlot(), LivePlot()
        self.param.watch(lambda *events: self._draw("run"), ["run", "units", "step", "fixed_colours"])
        self.param.watch(lambda *events: self._draw("footprint"), ["footprint_result", "units"])
        self._owed = set()  # maps whose inputs changed while hidden (a playing Player keeps stepping)
        self.param.watch(lambda event: self._draw(*self._owed), "shown")  # and a first draw when first shown
        self._draw()
        # 110 px: Panel's default 80 px clips the loop-policy buttons under the value label
        self.contact = ContactView(state)  # R under both contact models, solved on request
        self.player = pn.widgets.Player.from_param(self.param.step, interval=80, loop_policy="loop", height=110,
                                                   sizing_mode="stretch_width", show_value=True)
        self._layout = pn.Column(
            pn.Row(self.player, pn.widgets.Checkbox.from_param(self.param.fixed_colours)),
            self.p_map.pane,
            pn.Row(self.g_map.pane, self.r_map.pane, sizing_mode="stretch_width"),
            self._text(pn.pane.Markdown, self._notes, self.param.run, self.param.step, sizing_mode="stretch_width",
                       height=50),
            self.contact,
            sizing_mode="stretch_width",
        )

    def _draw(self, *maps):
        """Show the maps of the ``"run"`` and/or the ``"footprint"``; all of them on the first call while shown."""
        if not self.shown:  # a session need not draw a tab it never opens
            self._owed.update(maps)
            return
        self._owed.clear()
        if self.p_map.figure is None:
            maps = ("run", "footprint")
        shown = []
        if "run" in maps and self.run is not None:
            shown += [(self.p_map, self._p_map(self.run, self.units, self.step, self.fixed_colours)),
                      (self.r_map, self._r_map(self.run, self.units, self.step))]
        if "footprint" in maps and self.footprint_result is not None:
            shown.append((self.g_map, self._g_map(self.footprint_result, self.units)))
        show_together(*shown)

    def _sync_steps(self):
        if self.run is None:
            return
        last = self.run.kinematics.steps - 1
        if tuple(self.param.step.bounds) != (0, last):  # unchanged widgets cause no page re-layout
            self.param.step.bounds = (0, last)
        if self.step > last:
            self.step = last

    def _p_map(self, run, units, step, fixed_colours):
        return figures.pressure(run, units, min(step, run.kinematics.steps - 1), fixed_colours)

    def _g_map(self, fp, units):
        return figures.footprint(fp, units)

    def _r_map(self, run, units, step):
        return figures.road(run, units, min(step, run.kinematics.steps - 1))

    def _tapped(self, x=None, y=None):
        run = self.run  # as drawn
        if run is None or x is None:
            return
        cell = plots.patch_cell(y, x, run.footprint.shape, run.footprint.dx, run.footprint.dy, self.units)
        if cell is not None:
            self.state.add_probe(*cell)

    def _notes(self, run, step):
        k = run.kinematics
        step = min(step, k.steps - 1)
        error = run.result.equilibrium_errors(step)[0]  # of the frame shown: one frame, not the run's 65
        return (f"dt = {k.time_step * 1e6:.3g} µs (one element per step), {k.steps} steps, Nyquist "
                f"{k.nyquist:.4g} Hz, resolution {k.frequency_resolution:.3g} Hz. Equilibrium at step {step}: "
                f"|ΣP·A − F|/F {relative_error_relation(error)}. Row 0 of every map is the leading edge (top).")

    def cancel(self):
        """Stop the contact comparison's solve (the session is ending)."""
        self.contact.cancel()

    def __panel__(self):
        return self._layout
