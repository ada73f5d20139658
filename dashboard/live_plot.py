"""A HoloViews image (with optional marks) drawn once into a Bokeh figure, then updated in place.

A ``hv.DynamicMap`` redraws under a Bokeh document freeze, and when the freeze
ends Bokeh walks the whole page's model graph: 30-60 ms at the app's ~300 models,
for every step the Player shows and every new road. New arrays in the figure's
data sources, a new colour range and a new title change no model reference, so
Bokeh walks nothing. Any other change (units, grid, labels, colour map, a first
mark) draws the figure afresh with HoloViews.

Only ``hv.Image`` and ``hv.Points`` layers are updated in place; they are what the
patch maps are made of (:func:`dashboard.plots.patch_image`).
"""

import holoviews as hv
import numpy as np
import panel as pn
from bokeh.events import Tap
from bokeh.models import GlyphRenderer

#: HoloViews pads a zero colour range by ± default_span / 2 (ElementPlot.default_span = 2).
_ZERO_RANGE_PAD = 1.0


def _layers(element):
    return list(element) if isinstance(element, hv.Overlay) else [element]


def _options(layer):
    return {**layer.opts.get("plot").kwargs, **layer.opts.get("style").kwargs}


def _layout(element):
    """What must match for an in-place update: layer kinds, dimensions, grids and options but title and clim."""
    signature = []
    for layer in _layers(element):
        options = _options(layer)
        fixed_range = "clim" in options
        options = sorted((k, repr(v)) for k, v in options.items() if k not in ("title", "clim"))
        grid = (layer.bounds.lbrt(), np.shape(layer.data)) if isinstance(layer, hv.Image) else None
        signature.append((type(layer), tuple(d.label for d in layer.dimensions()), grid, fixed_range, tuple(options)))
    return tuple(signature)


def _colour_range(values, clim):
    low, high = clim if clim is not None else (float(np.nanmin(values)), float(np.nanmax(values)))
    if low == high:
        low, high = low - _ZERO_RANGE_PAD, high + _ZERO_RANGE_PAD
    return low, high


class LivePlot:
    """A ``pn.pane.Bokeh`` showing HoloViews elements; ``on_tap(x, y)`` gets taps in data coordinates."""

    def __init__(self, on_tap=None, **pane_options):
        self.pane = pn.pane.Bokeh(**pane_options)
        self.figure = None  #: the Bokeh figure on the page
        self.redraws = 0  #: how many times a figure was drawn afresh (tests read it)
        self._on_tap = on_tap
        self._layout = None

    def show(self, element):
        """Show ``element``: in place if only values, colour ranges, title or marks moved, else drawn afresh."""
        layout = _layout(element)
        if layout == self._layout:
            self._update(element)
            return
        figure = hv.render(element, backend="bokeh")
        if self._on_tap is not None:
            figure.on_event(Tap, lambda event: self._on_tap(x=event.x, y=event.y))
        self.figure, self._layout = figure, layout
        self.redraws += 1
        self.pane.object = figure

    def _update(self, element):
        renderers = [r for r in self.figure.renderers if isinstance(r, GlyphRenderer)]
        layers = _layers(element)
        if len(renderers) != len(layers):  # pragma: no cover - the layout signature prevents this
            raise RuntimeError(f"live plot: {len(layers)} layers for {len(renderers)} renderers")
        for layer, renderer in zip(layers, renderers):
            if isinstance(layer, hv.Image):
                values = layer.dimension_values(2, flat=False)  # bottom row first, as Bokeh draws
                renderer.data_source.data = {**renderer.data_source.data, "image": [values]}
                low, high = _colour_range(values, _options(layer).get("clim"))
                renderer.glyph.color_mapper.update(low=low, high=high)
            else:
                x, y = (d.name for d in layer.kdims)
                renderer.data_source.data = {x: layer.dimension_values(0), y: layer.dimension_values(1)}
        titles = [t for t in (_options(layer).get("title") for layer in layers) if t]
        if titles:
            self.figure.title.text = titles[0]
