"""The Report tab: where the HTML report comes from, what it compares with, and the validation notes of the run."""

import panel as pn

from .base import TabView


class ReportView(TabView):
    """Where the report comes from, what it compares with, and the validation notes of the current run."""

    def __init__(self, state, **params):
        super().__init__(**params)
        from ..report import validation_notes

        self.state = state
        self._follow(state)
        intro = pn.pane.Markdown(
            "### Report\nThe **Download report** button (sidebar, *Project*) writes one self-contained HTML file: "
            "the design, tread maps, heatmaps, histories, spectra (interactive Bokeh) and validation notes. "
            "It opens offline. The same report comes headless from `treadex report … --out report.html`, "
            "and a saved project (`.treadex.json`) gives the same numbers there.", sizing_mode="stretch_width")

        def notes(simulation):
            return "<h4>Validation notes</h4>" + validation_notes(simulation)

        def compared(baseline):
            if baseline is None:
                return "The report compares with a baseline once one is pinned (the *Compare* part of the *Sweep* tab)."
            return ("The report has a **Compared with** section: this design (B) against the baseline pinned in the "
                    "*Compare* part of the *Sweep* tab (A), its changed fields, metrics and 1/3-octave level changes.")

        self._layout = pn.Column(intro, self._text(pn.pane.Markdown, compared, self.param.baseline,
                                                   sizing_mode="stretch_width", css_classes=["w-report-baseline"]),
                                 self._text(pn.pane.HTML, notes, self.param.simulation, sizing_mode="stretch_width"),
                                 sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout
