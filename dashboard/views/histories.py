"""The Histories tab: zone, rib and probe forces, P_avg, centre of pressure and moments.

Each axis of each plot follows the data (a new load, an added zone or probe is in view at
once) and keeps a user's zoom through the changes that leave the data's extent on it alone
(a time window survives a new load or road): see :mod:`dashboard.views.zoom`.
"""

import holoviews as hv
import panel as pn
import param

from .. import figures, plots
from .base import TabView
from .zoom import KeptZoom


class HistoryView(TabView):
    """Zone, rib and probe force histories, P_avg, CoP and moments."""

    zones = param.ListSelector(default=["leading", "trailing"], objects=["leading", "trailing"], precedence=1,
                               doc="Zones, ribs and probes to plot.")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._zoom = KeptZoom()
        self._follow(state)
        self._sync_zones()
        self.param.watch(lambda e: self._sync_zones(), "run")  # before the plots below: choices first
        chooser = pn.widgets.MultiChoice.from_param(self.param.zones, sizing_mode="stretch_width")
        units = self.param.units
        zone_plot = hv.DynamicMap(pn.bind(self._zones, self.param.run, units, self.param.zones))
        # one DynamicMap per plot: drawn only while the tab shows, updated in place
        global_plots = [hv.DynamicMap(pn.bind(self._global, self.param.run, units, which))
                        for which in plots.GLOBAL_HISTORIES]
        self._layout = pn.Column(chooser, pn.pane.HoloViews(zone_plot, linked_axes=False, sizing_mode="stretch_width"),
                                 *(pn.pane.HoloViews(plot, linked_axes=False, sizing_mode="stretch_width")
                                   for plot in global_plots),
                                 sizing_mode="stretch_width")

    def _names(self):
        result = self.run.result
        return list(result.zone_force) + [f"probe {i},{j}" for i, j in result.setup.probes]

    def _sync_zones(self):
        if self.run is None:
            return
        names = self._names()
        if list(self.param.zones.objects) != names:  # unchanged widgets cause no page re-layout
            self.param.zones.objects = names
        kept = [z for z in self.zones if z in names]
        new_probes = [n for n in names if n.startswith("probe ") and n not in self.zones]
        zones = (kept or names[:2]) + new_probes
        if zones != list(self.zones):
            self.zones = zones

    def _zones(self, run, units, zones):
        names = figures.history_names(run)
        return figures.histories(run, units, [z for z in zones if z in names]).opts(hooks=[self._zoom.hook])

    def _global(self, run, units, which):
        return figures.global_history(run, units, which).opts(hooks=[self._zoom.hook])

    def __panel__(self):
        return self._layout
