"""The Tread tab: the tread image with its groove regions (tap to pick one), T and IT, land/sea and pitches."""


import holoviews as hv
import numpy as np
import panel as pn

from .. import plots
from .. import units as du
from ..literal import markdown_text
from .base import TabView


class TreadView(TabView):
    """Tread image with region outlines (tap to pick a groove), T and IT maps, land/sea and pitches."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._follow(state)
        self.param.watch(self._new_tread, "tread_result")  # before the maps' own streams: new sizes first
        self._sizes, self._streams = None, []
        # sizing from the plots (see plots)
        self._panes = [pn.pane.HoloViews(dmap, linked_axes=False) for dmap in self._maps()]
        self._layout = pn.Column(
            self._panes[0],
            pn.Row(*self._panes[1:], sizing_mode="stretch_width"),
            self._text(pn.pane.Markdown, self._summary, self.param.tread_result, self.param.design, self.param.units,
                       sizing_mode="stretch_width", height=100),
            sizing_mode="stretch_width",
        )

    @staticmethod
    def _window(pattern):
        """Rows of the band shown in the T and IT maps: a square stretch, or the whole of a shorter band."""
        return min(pattern.shape[0], int(np.ceil(pattern.width / pattern.dx)))

    def _sizes_of(self, tread_result):
        rows, cols = tread_result.pixel_t.shape
        pattern = tread_result.pattern
        return (round(plots.band_aspect(rows, cols, *tread_result.pixel_size), 6),
                round(plots.band_aspect(self._window(pattern), pattern.shape[1], pattern.dx, pattern.dy), 6))

    def _maps(self):
        """The tread image (with its own tap stream), T and IT as DynamicMaps sized for the tread shown now."""
        for stream in self._streams:  # the streams of the maps these replace
            stream.unwatch()
        self._sizes = self._sizes_of(self.tread_result)
        # a tap stream must be one of the DynamicMap's own streams to reach an overlay's plot
        self.tap = hv.streams.SingleTap(transient=True)
        self.tap.add_subscriber(self._tapped)
        self._streams = [hv.streams.Params(parameterized=self, parameters=["tread_result", "selected_region", "units"]),
                         hv.streams.Params(parameterized=self, parameters=["tread_result", "units"]),
                         hv.streams.Params(parameterized=self, parameters=["tread_result", "units"])]
        return (hv.DynamicMap(self._image, streams=[self._streams[0], self.tap]),
                hv.DynamicMap(self._t_map, streams=[self._streams[1]]),
                hv.DynamicMap(self._it_map, streams=[self._streams[2]]))

    def _new_tread(self, event):
        # HoloViews keeps a plot's frame size through its updates: maps of another aspect need new plots
        if self._sizes_of(event.new) != self._sizes:
            for pane, dmap in zip(self._panes, self._maps()):
                pane.object = dmap

    def _image(self, tread_result, selected_region, units, x=None, y=None):
        return plots.tread_image(tread_result, units, selected_region)

    def _t_map(self, tread_result, units):
        return self._grid(tread_result, units, "T")

    def _it_map(self, tread_result, units):
        return self._grid(tread_result, units, "IT")

    def _tapped(self, x=None, y=None):
        if x is None or y is None:
            return
        units = self.units  # as drawn
        self.state.select_point(along=du.to_si(units, "small_length", y), across=du.to_si(units, "small_length", x))

    def _grid(self, tread_result, units, which):
        pattern = tread_result.pattern
        window = self._window(pattern)
        array = (pattern.T if which == "T" else pattern.IT)[:window]
        title = "T (Eq. 4-7)" if which == "T" else "IT (contact)"
        return plots.band_image(array, pattern.dx, pattern.dy, units,
                                f"{title}: first {window} of {pattern.shape[0]} rows", f"{which} [-]", cmap="viridis")

    def _summary(self, tread_result, design, units):
        pattern = tread_result.pattern
        tread = design.tread
        file = tread.image or tread.saved
        source = ("a library pattern: its own size, band and pitches unless changed in the sidebar"
                  if tread.pattern is not None else f"from file <code>{markdown_text(file.filename)}</code>")
        mm = du.label(units, "small_length")
        length = du.from_si(units, "small_length", pattern.circumferential_length)
        lengths = du.from_si(units, "small_length", np.asarray(pattern.pitch_lengths or [pattern.circumferential_length]))
        sequence = markdown_text(pattern.pitch_sequence[:80] + ("…" if len(pattern.pitch_sequence) > 80 else ""))
        return (
            f"**{markdown_text(pattern.name or 'tread')}**, {source}. Land/sea ratio "
            f"**{pattern.contact_ratio:.3f} : {1 - pattern.contact_ratio:.3f}**, mean T {pattern.t_mean:.4f}, "
            f"grid {pattern.shape[0]} × {pattern.shape[1]} elements of "
            f"{du.from_si(units, 'small_length', pattern.dx):.4g} × {du.from_si(units, 'small_length', pattern.dy):.4g} {mm}; "
            f"row 0 enters the patch first (top). T is the tread pattern matrix (Eq. 4-7), IT its contact "
            f"(integer) pattern.\n\n"
            f"Band {length:.5g} {mm} around, **{pattern.pitch_count} pitches** "
            f"(length {lengths.min():.4g}–{lengths.max():.4g} {mm}); sequence <code>{sequence or '—'}</code>"
        )

    def __panel__(self):
        return self._layout
