"""The Spectra tab: amplitude, PSD, order and 1/3-octave spectra of a zone with pitch, tread and Nyquist markers.

The spectra (curves on log axes) and the 1/3-octave levels (bars over band names) are two
kinds of figure: a HoloViews plot keeps the kind of figure and axes of its first drawing, so
each is a DynamicMap of its own and the tab's pane shows the one of the kind chosen. Each
axis follows the data and keeps a user's zoom through the changes that leave the data's
extent on it alone (a window around the pitch tone survives a new load or road): see
:mod:`dashboard.views.zoom`.
"""

import holoviews as hv
import panel as pn
import param

from core import spectra

from .. import figures
from .base import TabView
from .listening import spectra_players
from .zoom import KeptZoom

#: The kind drawn as band levels; the others are spectra (curves).
BANDS = "1/3 octave"

#: The Window selector's tooltip on a run of whole revolutions, when it is disabled.
PERIODIC_WINDOW = ("A run of whole revolutions is analysed with exact lines (the rectangular window): "
                   "a window applies to a partial revolution only.")


class SpectraView(TabView):
    """Amplitude, PSD, order and 1/3-octave spectra of a zone with pitch, tread and Nyquist markers."""

    zone = param.Selector(default="leading", objects=["leading"], precedence=1, doc="Zone whose force is analysed.")
    kind = param.Selector(default="amplitude", objects=["amplitude", "PSD", "orders", "1/3 octave"], precedence=2,
                          doc="Spectrum kind.")
    a_weighted = param.Boolean(default=False, precedence=3, label="A-weighted", doc="A-weight the 1/3-octave levels.")
    window = param.Selector(default="hann", objects=["hann", "boxcar", "flattop", "blackman"], precedence=4,
                            doc="Window of the amplitude spectrum of a partial revolution "
                                "(a run of whole revolutions is analysed with exact lines).")
    harmonics = param.Integer(default=5, bounds=(0, 50), precedence=5, doc="Pitch harmonics to mark.")
    spectrum_kind = param.Selector(default="amplitude", objects=["amplitude", "PSD", "orders"], precedence=-1,
                                   doc="The spectrum kind the curve plot draws (the last kind chosen but the bands).")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._zoom = KeptZoom()
        self._follow(state)
        self._sync()
        self.param.watch(lambda e: self._sync(), "run")  # before the plots below: choices first
        # before the plots' own streams: the pane shows the plot of the new kind before any plot redraws
        self.param.watch(self._kind_chosen, "kind")
        if self.kind != BANDS:
            self.spectrum_kind = self.kind
        self._curves = hv.DynamicMap(pn.bind(self._spectrum, self.param.run, self.param.units, self.param.zone,
                                             self.param.spectrum_kind, self.param.window, self.param.harmonics))
        self._bands = hv.DynamicMap(pn.bind(self._levels, self.param.run, self.param.units, self.param.zone,
                                            self.param.a_weighted))
        self.pane = pn.pane.HoloViews(self._bands if self.kind == BANDS else self._curves, linked_axes=False,
                                      sizing_mode="stretch_width")
        self._window = pn.widgets.Select.from_param(self.param.window, width=130)
        self._window_applies()
        self.param.watch(lambda e: self._window_applies(), "run")
        # a wrapping row: the controls take two lines in a narrow window rather than run off its edge
        controls = pn.FlexBox(
            pn.widgets.Select.from_param(self.param.zone, width=170),
            pn.widgets.Select.from_param(self.param.kind, width=140),
            self._window,
            pn.widgets.IntSlider.from_param(self.param.harmonics, width=180),
            pn.widgets.Checkbox.from_param(self.param.a_weighted, width=120, align="end"),
            sizing_mode="stretch_width", align_items="end",
        )
        self._layout = pn.Column(controls, self.pane,
                                 self._text(pn.pane.Markdown, self._notes, self.param.run, height=70,
                                            sizing_mode="stretch_width"),  # fixed height: no page re-layout
                                 spectra_players(state), sizing_mode="stretch_width")

    def _sync(self):
        if self.run is None:
            return
        names = list(self.run.result.zone_force)
        if list(self.param.zone.objects) != names:
            self.param.zone.objects = names
        if self.zone not in names:
            self.zone = names[0]

    def _window_applies(self):
        """The window applies to a partial revolution only: a run of whole revolutions is analysed with exact lines."""
        periodic = self.run is not None and self.run.periodic
        self._window.disabled = periodic
        self._window.description = PERIODIC_WINDOW if periodic else self.param.window.doc

    def markers(self, maximum):
        """The markers of the run shown, up to ``maximum`` [Hz] (see :func:`core.spectra.spectrum_markers`)."""
        return spectra.spectrum_markers(self.run, maximum, self.harmonics)

    def _kind_chosen(self, event):
        if event.new != BANDS:
            self.spectrum_kind = event.new
        shown = self._bands if event.new == BANDS else self._curves
        if self.pane.object is not shown:
            # a new plot starts from the DynamicMap's cached frame, drawn before it was hidden
            self.pane.object = shown.reset()

    def _plot(self, run, units, zone, kind, a_weighted, window, harmonics):
        """The element of any kind (the tab draws the spectra and the band levels in plots of their own)."""
        if kind == BANDS:
            return self._levels(run, units, zone, a_weighted)
        return self._spectrum(run, units, zone, kind, window, harmonics)

    @staticmethod
    def _zone(run, zone):
        return zone if zone in run.result.zone_force else "leading"

    def _levels(self, run, units, zone, a_weighted):
        zone = self._zone(run, zone)
        return figures.third_octave(run, units, zone, "A" if a_weighted else "Z").opts(hooks=[self._zoom.hook])

    def _spectrum(self, run, units, zone, kind, window, harmonics):
        return self._spectrum_element(run, units, zone, kind, window).opts(hooks=[self._zoom.hook])

    def _spectrum_element(self, run, units, zone, kind, window):
        return figures.spectrum(run, units, self._zone(run, zone), kind, window, self.harmonics)

    def _notes(self, run):
        k = run.kinematics
        peak = run.dominant_peak("leading")
        peak_text = (f"leading-zone peak {peak.frequency:.4g} Hz" if peak.frequency is not None
                     else f"no leading-zone peak ({peak.reason})")
        return (f"Pitch frequency {run.pitch_frequency:.4g} Hz ({run.tread.pitch_count} pitches × "
                f"{k.rotation_frequency:.4g} Hz rotation); tread natural frequency C/(4h) "
                f"{run.tread_natural_frequency:.4g} Hz — the method is quasi-static below it; "
                f"Nyquist {k.nyquist:.4g} Hz; "
                f"resolution {k.frequency_resolution:.3g} Hz; {peak_text}.")

    def __panel__(self):
        return self._layout
