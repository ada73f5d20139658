"""The Tread tab: the tread image and its segmentation (tap a groove to pick it; paint or erase contact with a
brush), T and IT, land/sea and pitches.

The brush is Bokeh's freehand draw tool (HoloViews ``FreehandDraw``): strokes drawn on
the image are ink until *Apply strokes* makes them ``tread.strokes`` of the design, in
millimetres converted to metres, which the core applies to the segmentation
(:mod:`core.tread.corrections`); *Undo stroke* and *Clear strokes* edit that list. The
design's strokes are drawn over the image (green paint, magenta erase) at their width.
"""


import holoviews as hv
import numpy as np
import panel as pn
import param

from core.tread.corrections import Stroke
from core.units import MILLIMETRE

from .. import figures, plots
from .. import units as du
from ..literal import markdown_text
from .base import TabView

#: Colours of the brush modes (ink and applied strokes).
BRUSH_COLOURS = figures.BRUSH_COLOURS


class TreadView(TabView):
    """Tread image and its segmentation with region outlines (tap to pick a groove) and a brush, T and IT maps,
    land/sea and pitches."""

    backdrop = param.Selector(default="image", objects=["image", "T"], label="Show under the outlines",
                              doc="The analysed image with the segmentation's boundary, or the pixel-level T.")
    brush = param.Selector(default="off", objects=["off", "paint", "erase"], label="Brush",
                           doc="Draw on the tread image to paint contact or erase it (then Apply strokes).")
    brush_width = param.Number(default=2.0, bounds=(0.05, 100.0), softbounds=(0.5, 10.0), step=0.5,
                               label="Brush width [mm]", doc="Diameter of the brush.")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._follow(state)
        self.param.watch(self._new_tread, "tread_result")  # before the maps' own streams: new sizes first
        self._sizes, self._streams = None, []
        self.ink = self.draw = None
        # sizing from the plots (see plots)
        self._panes = [pn.pane.HoloViews(dmap, linked_axes=False) for dmap in self._maps()]
        self.apply_button = pn.widgets.Button(label="Apply strokes", color="primary", css_classes=["w-brush-apply"])
        self.undo_button = pn.widgets.Button(label="Undo stroke", css_classes=["w-brush-undo"])
        self.clear_button = pn.widgets.Button(label="Clear strokes", css_classes=["w-brush-clear"])
        self.apply_button.on_click(lambda event: self.apply_strokes())
        self.undo_button.on_click(lambda event: self.undo_stroke())
        self.clear_button.on_click(lambda event: self.clear_strokes())
        self.param.watch(lambda event: self._new_ink(), ["brush", "brush_width"])
        # a wrapping row: the brush's tools take two lines in a narrow window rather than run off its edge
        tools = pn.FlexBox(
            pn.widgets.RadioButtonGroup.from_param(self.param.backdrop, css_classes=["w-tread-backdrop"]),
            pn.widgets.RadioButtonGroup.from_param(self.param.brush, css_classes=["w-tread-brush"]),
            pn.widgets.FloatInput.from_param(self.param.brush_width, width=110, css_classes=["w-tread-brush-width"]),
            self.apply_button, self.undo_button, self.clear_button, sizing_mode="stretch_width", align_items="end")
        self._layout = pn.Column(
            tools,
            self._panes[0],
            pn.Row(*self._panes[1:], sizing_mode="stretch_width"),
            self._text(pn.pane.Markdown, self._summary, self.param.tread_result, self.param.design, self.param.units,
                       sizing_mode="stretch_width", height=100),
            sizing_mode="stretch_width",
        )

    _window = staticmethod(figures.pattern_window)

    def _sizes_of(self, tread_result):
        rows, cols = tread_result.pixel_t.shape
        pattern = tread_result.pattern
        return (round(plots.band_aspect(rows, cols, *tread_result.pixel_size), 6),
                round(plots.band_aspect(self._window(pattern), pattern.shape[1], pattern.dx, pattern.dy), 6))

    def _maps(self):
        """The tread image (with its own tap stream, the strokes and the ink), T and IT as DynamicMaps sized for
        the tread shown now."""
        for stream in self._streams:  # the streams of the maps these replace
            stream.unwatch()
        self._sizes = self._sizes_of(self.tread_result)
        # a tap stream must be one of the DynamicMap's own streams to reach an overlay's plot
        self.tap = hv.streams.SingleTap(transient=True)
        self.tap.add_subscriber(self._tapped)
        self._streams = [hv.streams.Params(parameterized=self, parameters=["tread_result", "selected_region", "units",
                                                                           "backdrop", "design"]),
                         hv.streams.Params(parameterized=self, parameters=["tread_result", "units"]),
                         hv.streams.Params(parameterized=self, parameters=["tread_result", "units"])]
        return (hv.DynamicMap(self._image, streams=[self._streams[0], self.tap]) * self._ink(),
                hv.DynamicMap(self._t_map, streams=[self._streams[1]]),
                hv.DynamicMap(self._it_map, streams=[self._streams[2]]))

    def _ink(self):
        """A fresh, empty ink layer with its freehand draw stream (active while the brush is on)."""
        colour = BRUSH_COLOURS.get(self.brush, "#8e8e93")
        self.ink = hv.Path([], kdims=["across", "along"]).opts(
            color=colour, line_width=3, alpha=0.8, active_tools=["freehand_draw"] if self.brush != "off" else [])
        self.draw = hv.streams.FreehandDraw(source=self.ink, num_objects=100)
        return self.ink

    def _new_ink(self):
        """Put a fresh ink layer on the image (its plot is drawn again: a new brush, or strokes applied)."""
        self._panes[0].object = hv.DynamicMap(self._image, streams=[self._streams[0], self.tap]) * self._ink()

    def _new_tread(self, event):
        # HoloViews keeps a plot's frame size through its updates: maps of another aspect need new plots
        if self._sizes_of(event.new) != self._sizes:
            for pane, dmap in zip(self._panes, self._maps()):
                pane.object = dmap

    def _image(self, tread_result, selected_region, units, backdrop, design, x=None, y=None):
        return figures.tread(tread_result, design, units, backdrop=backdrop, selected=selected_region)

    _strokes_layer = staticmethod(figures.strokes_layer)

    # ------------------------------------------------------------------ the brush
    def drawn_strokes(self):
        """The strokes drawn on the image and not yet applied, as core Strokes (SI, from the image's top-left)."""
        data = self.draw.data if self.draw is not None else None
        if not data or not data.get("xs"):
            return []
        units, width = self.units, self.brush_width * MILLIMETRE  # the width is in mm in both unit systems
        strokes = []
        for xs, ys in zip(data["xs"], data["ys"]):
            points = tuple((float(du.to_si(units, "small_length", y)), float(du.to_si(units, "small_length", x)))
                           for x, y in zip(xs, ys) if np.isfinite(x) and np.isfinite(y))
            if points:
                strokes.append(Stroke(mode=self.brush if self.brush != "off" else "paint", width=width,
                                      points=points))
        return strokes

    def apply_strokes(self):
        """Make the drawn strokes part of the design (T follows); False if none was drawn or the core refused."""
        drawn = self.drawn_strokes()
        if not drawn:
            return self.state.reject("brush: draw on the tread image first (choose paint or erase)")
        if self.state.edit({"tread.strokes": tuple(self.state.target.tread.strokes) + tuple(drawn)}):
            self._new_ink()
            return True
        return False

    def undo_stroke(self):
        """Drop the design's last stroke."""
        strokes = tuple(self.state.target.tread.strokes)
        if not strokes:
            return self.state.reject("brush: the tread has no strokes to undo")
        done = self.state.edit({"tread.strokes": strokes[:-1]})
        self._new_ink()
        return done

    def clear_strokes(self):
        """Drop every stroke of the design."""
        if not self.state.target.tread.strokes:
            return self.state.reject("brush: the tread has no strokes to clear")
        done = self.state.edit({"tread.strokes": ()})
        self._new_ink()
        return done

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
        return figures.pattern(tread_result, units, which)

    def _summary(self, tread_result, design, units):
        pattern = tread_result.pattern
        tread = design.tread
        file = tread.image or tread.saved or tread.drawing
        source = ("a library pattern: its own size, band and pitches unless changed in the sidebar"
                  if tread.pattern is not None else f"from file <code>{markdown_text(file.filename)}</code>")
        mm = du.label(units, "small_length")
        length = du.from_si(units, "small_length", pattern.circumferential_length)
        pitches = np.asarray(pattern.pitch_lengths or [pattern.circumferential_length])
        lengths = du.from_si(units, "small_length", pitches)
        sequence = markdown_text(pattern.pitch_sequence[:80] + ("…" if len(pattern.pitch_sequence) > 80 else ""))
        return (
            f"**{markdown_text(pattern.name or 'tread')}**, {source}. Land/sea ratio "
            f"**{pattern.contact_ratio:.3f} : {1 - pattern.contact_ratio:.3f}**, mean T {pattern.t_mean:.4f}, "
            f"grid {pattern.shape[0]} × {pattern.shape[1]} elements of "
            f"{du.from_si(units, 'small_length', pattern.dx):.4g} × "
            f"{du.from_si(units, 'small_length', pattern.dy):.4g} {mm}; "
            f"row 0 enters the patch first (top). T is the tread pattern matrix (Eq. 4-7), IT its contact "
            f"(integer) pattern.\n\n"
            f"Segmentation: **{markdown_text(plots.segmentation_title(tread_result))}**"
            + (f", threshold {tread_result.threshold:.3f}" if tread_result.threshold == tread_result.threshold else "")
            + (f", {len(tread.strokes)} brush stroke{'s' if len(tread.strokes) != 1 else ''}" if tread.strokes else "")
            + ".\n\n"
            f"Band {length:.5g} {mm} around, **{pattern.pitch_count} pitches** "
            f"(length {lengths.min():.4g}–{lengths.max():.4g} {mm}); sequence <code>{sequence or '—'}</code>"
        )

    def __panel__(self):
        return self._layout
