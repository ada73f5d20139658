"""The Compare part of the Sweep tab: the design in force (B) against a pinned baseline (A).

*Pin as baseline* keeps the design in force on the state (the report compares with it
too); every change after that is compared with it through :func:`core.sweep.compare`,
the function the command line's and the report's comparisons use: the fields that
differ, each metric's A, B and B − A, the zone force's spectra overlaid and the change
of its 1/3-octave levels. *Clear baseline* removes it.
"""


import holoviews as hv
import numpy as np
import panel as pn
import param

from core.errors import TreadexError
from core.paper import UPPER_FREQUENCY
from core.sweep import compare
from core.sweep.metrics import band_centres

from .. import plots
from ..literal import html_text
from ..report import comparison_html
from .base import TabView
from .listening import compare_player

#: The tables' look: compact rows, numbers to the right, a long value (a file name) wrapped.
TABLE_CSS = """
table { border-collapse: collapse; margin-bottom: 0.5em; }
th, td { padding: 2px 10px; border-bottom: 1px solid #e5e5e5; overflow-wrap: anywhere; max-width: 360px; }
th { text-align: left; }
h4 { font-size: 1.05em; margin: 0.8em 0 0.3em 0; }
td { text-align: right; font-variant-numeric: tabular-nums; }
"""


class CompareView(TabView):
    """The design in force (B) against the pinned baseline (A): fields, metrics, spectra, band changes."""

    zone = param.Selector(default="leading", objects=["leading"], label="Zone",
                          doc="Zone whose force is compared (the zones both designs have).")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._compared = (None, {})  # (baseline key, design key), {zone: its comparison}
        self._follow(state)
        self.pin_button = pn.widgets.Button(label="Pin as baseline", color="primary", css_classes=["w-compare-pin"])
        self.clear_button = pn.widgets.Button(label="Clear baseline", disabled=self.baseline is None,
                                              css_classes=["w-compare-clear"])
        self.pin_button.on_click(lambda event: state.pin_baseline())
        self.clear_button.on_click(lambda event: state.clear_baseline())
        self.param.watch(self._baseline_changed, "baseline")
        self.param.watch(lambda event: self._sync(), ["baseline", "simulation"])  # before the figures: zones first
        self._sync()
        note = self._text(pn.pane.Markdown, self._note, self.param.baseline, self.param.simulation,
                          sizing_mode="stretch_width", css_classes=["w-compare-note"])
        tables = self._text(pn.pane.HTML, self._tables, self.param.baseline, self.param.simulation, self.param.zone,
                            sizing_mode="stretch_width", css_classes=["w-compare-tables"], stylesheets=[TABLE_CSS])
        spectra = hv.DynamicMap(pn.bind(self._spectra, self.param.baseline, self.param.simulation, self.param.zone,
                                        self.param.units))
        bands = hv.DynamicMap(pn.bind(self._bands, self.param.baseline, self.param.simulation, self.param.zone))
        self._layout = pn.Column(
            pn.FlexBox(self.pin_button, self.clear_button,
                       pn.widgets.Select.from_param(self.param.zone, width=170, css_classes=["w-compare-zone"]),
                       align_items="end", sizing_mode="stretch_width"),
            note,
            pn.Row(tables, sizing_mode="stretch_width"),
            pn.pane.HoloViews(spectra, sizing_mode="stretch_width", linked_axes=False),
            pn.pane.HoloViews(bands, sizing_mode="stretch_width", linked_axes=False),
            compare_player(state), sizing_mode="stretch_width")

    def _baseline_changed(self, event):
        self.clear_button.disabled = event.new is None

    # ------------------------------------------------------------------ the comparison
    def comparison(self, baseline, simulation, zone):
        """The :func:`core.sweep.compare` dataset of A and B (made once per pair and zone), or None."""
        if baseline is None or simulation is None:
            return None
        pair = (baseline.key, simulation.design.key)
        if self._compared[0] != pair:
            self._compared = (pair, {})
        made = self._compared[1]
        if zone not in made:
            try:
                made[zone] = compare(baseline, simulation.design, zone=zone)  # quiet: the runs' notes hold them
            except TreadexError as exc:
                self.state.reject(f"compare: {exc}")
                made[zone] = None
        return made[zone]

    def _sync(self):
        """The zones both designs have (the scalar metrics need the zone in both)."""
        comparison = self.comparison(self.baseline, self.simulation, "leading")
        if comparison is None:
            names = ["leading"]
        else:
            levels = comparison["band_level"]
            names = [str(z) for z in comparison["zone"].values
                     if all(levels.sel(design=d, zone=z).notnull().any() for d in ("A", "B"))]
        if list(self.param.zone.objects) != names:
            self.param.zone.objects = names
        if self.zone not in names:
            self.zone = "leading"

    def _note(self, baseline, simulation):
        if baseline is None:
            return ("**Pin as baseline** keeps the design in force as A; change anything after that and this tab "
                    "compares the new design (B) with it. The downloaded report compares with it too.")
        if simulation is not None and baseline.key == simulation.design.key:
            return "The baseline (A) is the design in force: change a setting to compare (B)."
        return ("B (the design in force) against A (the baseline): B − A of each metric, the spectra overlaid, "
                "and the change of each 1/3-octave level.")

    def _tables(self, baseline, simulation, zone):
        comparison = self.comparison(baseline, simulation, zone)
        if comparison is None:
            return ""
        return (comparison_html(comparison, baseline, simulation.design, heading="h4")
                + f"<p>Baseline design key <code>{html_text(baseline.key[:16])}…</code></p>")

    def _spectra(self, baseline, simulation, zone, units):
        comparison = self.comparison(baseline, simulation, zone)
        if comparison is None:
            # the comparison's layers and log axes: a plot keeps the layers and axes of its first drawing
            return hv.Overlay([hv.Curve([], "frequency", "amplitude", label=label) for label in plots.COMPARED]).opts(
                hv.opts.Curve(responsive=True, height=320, framewise=True, logx=True, logy=True,
                              xlabel="frequency [Hz]", ylabel="amplitude"),
                hv.opts.Overlay(title="Amplitude spectra: A and B (pin a baseline to compare)",
                                legend_position="right"))
        return plots.compared_spectra(comparison, zone, units)

    def _bands(self, baseline, simulation, zone):
        comparison = self.comparison(baseline, simulation, zone)
        if comparison is None:  # the bands at no change: a plot keeps the kind of axis of its first drawing
            upper = simulation.design.analysis.top_frequency if simulation is not None else UPPER_FREQUENCY
            centres = [f"{c:g}" for c in band_centres(upper)]
            return hv.Bars((centres, np.zeros(len(centres))), "band [Hz]", "B − A").opts(
                responsive=True, height=300, ylabel="B − A [dB]", xrotation=60, framewise=True,
                title="1/3-octave level change B − A")
        return plots.band_difference_plot(comparison, zone)

    def __panel__(self):
        return self._layout
