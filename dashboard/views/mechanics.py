"""The Tread mechanics tab: the plane-strain FE tread section (issue 7), solved by the core and cached.

:func:`core.simulation.solve_mechanics` solves the design's ``mechanics`` section; its
result is kept in the process's shared cache, so a second session's solve of the same
section is a cache hit. A solve that is not cached runs in a child process (spawned,
so it imports the core only): the core has no point at which a solve could stop, and
a process can be stopped — :meth:`MechanicsView.cancel`, which the app calls when the
session ends. It also leaves the server's interpreter free for the other sessions
while it runs (docs/performance.md).
"""

import asyncio
import logging
import multiprocessing
import threading

import panel as pn

from core.cache import RESULTS
from core.errors import TreadexError
from core.simulation import solve_mechanics

from .. import plots
from ..forms import SettingsForm
from ..literal import markdown_text
from .base import TabView

#: The app's logger (dashboard/app.py sets its level when a served session starts).
log = logging.getLogger("treadex.app.mechanics")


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
        self._cancel = None  # the threading.Event of the last solve started
        self._follow(state)
        self.param.watch(lambda *events: self._draw(), ["mechanics_result", "units"])  # while shown (see TabView)
        self._draw()  # a section solved before this view was built

    async def _clicked(self, event):
        await self.solve()

    async def solve(self):
        """Solve the design's section (a child process if not cached; the page stays live) with a progress indicator.

        Returns True when a result was published, False when the section was refused
        or the solve was cancelled.
        """
        self.progress.param.update(visible=True, active=True)
        self.solve_button.disabled = True
        self._plots.loading = True
        cancel = self._cancel = threading.Event()
        try:
            result = await asyncio.to_thread(solve_elsewhere, self.state.design.mechanics, cancel)
        except SolveCancelled:
            return False  # the session has ended: nothing to show it on
        except TreadexError as exc:
            self.state.reject(str(exc).splitlines()[0])
            return False
        finally:
            self._plots.loading = False
            self.solve_button.disabled = False
            self.progress.param.update(visible=False, active=False)
        self.state.apply_mechanics(result)
        return True

    def cancel(self):
        """Stop the solve this view started, if it still runs (its child process is ended)."""
        if self._cancel is not None:
            self._cancel.set()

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
                f"{frf.frequency_resolution:.0f} Hz). Solver notes: {notes}.", sizing_mode="stretch_width"),
        ]

    def __panel__(self):
        return self._layout


class SolveCancelled(Exception):
    """A solve stopped by :meth:`MechanicsView.cancel` before it ended."""


def solve_elsewhere(mechanics, cancel):
    """:func:`core.simulation.solve_mechanics` of ``mechanics`` through the shared cache, built in a child process.

    A cached section returns at once (no process). Otherwise the core's own
    ``solve_mechanics`` runs in a spawned child, and the cache keeps what it returns
    under the core's key, so concurrent sessions asking for the same section wait for
    this one solve. When ``cancel`` (a :class:`threading.Event`) is set first, the child
    is terminated, nothing is cached and :class:`SolveCancelled` is raised (a session
    waiting for the same section then solves it itself).
    """

    class BuiltInChild:  # the cache interface solve_mechanics calls, with the build moved to a child
        def get(self, key, build):
            return RESULTS.get(key, solve_in_child)

    def solve_in_child():
        with multiprocessing.get_context("spawn").Pool(1) as pool:  # leaving the block terminates the child
            pending = pool.apply_async(solve_mechanics, (mechanics,))
            log.info("FE solve started in a child process")
            while not pending.ready():
                if cancel.wait(0.1):
                    log.info("FE solve cancelled: its child process is ended")
                    raise SolveCancelled("FE solve cancelled")
            return pending.get()

    return solve_mechanics(mechanics, cache=BuiltInChild())
