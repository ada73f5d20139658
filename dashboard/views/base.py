"""What every main-view tab shares: it follows the state's results only while it shows."""

import panel as pn
import param
from panel.viewable import Viewer


class TabView(Viewer):
    """A main-view tab that draws only while it shows.

    Its plots and texts bind to this view's copies of the state's results (``run``,
    ``tread_result`` ...), which follow the state only while the tab is the active
    one (``shown``) and catch up when it is shown again. So a hidden tab costs
    nothing on a change. (Panel also keeps a hidden dynamic tab's rendered models:
    re-rendering a text pane there restyles the detached copy with CDN stylesheet
    links, which the page would then fetch.)
    """

    shown = param.Boolean(default=True, precedence=-1, doc="True while this view's tab is the active one.")
    design = param.Parameter(default=None, precedence=-1, doc="The state's design, as last shown.")
    simulation = param.Parameter(default=None, precedence=-1, doc="The state's simulation, as last shown.")
    run = param.Parameter(default=None, precedence=-1, doc="The state's run, as last shown.")
    tread_result = param.Parameter(default=None, precedence=-1, doc="The state's tread result, as last shown.")
    footprint_result = param.Parameter(default=None, precedence=-1, doc="The state's footprint, as last shown.")
    selected_region = param.Parameter(default=None, precedence=-1, doc="The picked groove region, as last shown.")
    mechanics_result = param.Parameter(default=None, precedence=-1, doc="The FE results, as last shown.")
    units = param.String(default="SI", precedence=-1, doc="The unit system, as last shown.")
    baseline = param.Parameter(default=None, precedence=-1, doc="The pinned baseline design, as last shown.")

    #: True if every figure of the tab updates in place (no HoloViews redraw, see live_plot).
    updates_in_place = False

    _followed = ("design", "simulation", "run", "tread_result", "footprint_result", "selected_region",
                 "mechanics_result", "units", "baseline")

    def _follow(self, state):
        """Take the state's results now, and later whenever they change while the tab shows."""
        self._pending = {}
        self.param.update(**{name: getattr(state, name) for name in self._followed})
        state.param.watch(self._source_changed, list(self._followed))
        self.param.watch(self._shown_changed, "shown")

    def _source_changed(self, *events):
        changes = {e.name: e.new for e in events}
        if self.shown:
            self.param.update(changes)
        else:
            self._pending.update(changes)

    def _shown_changed(self, event):
        if event.new and self._pending:
            pending, self._pending = self._pending, {}
            self.param.update(pending)

    def _text(self, pane, function, *dependencies, **options):
        """A text ``pane`` (Markdown, HTML) of ``function(*dependencies)``, evaluated while the tab shows."""

        def text(*values):
            *values, shown = values
            if not shown:
                raise param.Skip
            return function(*values)

        return pane(pn.bind(text, *dependencies, self.param.shown), **options)
