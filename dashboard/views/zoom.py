"""A user's zoom on a curve plot, kept through the updates that leave the data's extent on that axis alone.

What a tire engineer expects of the *Histories* and *Spectra* curves, axis by axis:

* an axis follows the data: every update sets the view, and what the Reset tool
  returns to, to the extent of the data drawn on that axis (HoloViews' ``framewise``),
  so a new load, an added zone or a probe is in view at once;
* an axis the user zoomed or panned keeps the user's window through an update that
  leaves the data's extent on that axis as it was: the time axis of the histories
  spans the run (speed, revolutions and band length set it), the frequency axis of a
  spectrum its lines up to Nyquist (speed and element size), so a window of a few
  pitch passages or around the pitch tone stays put while the load, the road, the
  tread's ratios, the zones or the markers change; the force and amplitude axis then
  follows the new values (their extent moves with nearly every new result);
* an update that moves the extent on an axis (a new speed, a unit switch, another
  spectrum kind) drops the user's window on that axis and shows the new data whole.
  Reset always shows the whole data.

:class:`KeptZoom` does this for the plots of one view: HoloViews calls its
:meth:`~KeptZoom.hook` after it has drawn or updated a plot, with the ranges already
set to the data; the hook puts a zoomed axis back to the user's window if the data's
extent on it has not moved. The user's window is what the browser reports with
Bokeh's ``RangesUpdate`` event, which only the plot tools (zoom, pan, reset) send.
"""

import weakref

from bokeh.events import RangesUpdate
from bokeh.models import Range1d

#: Relative tolerance (of the span) within which two extents are the same.
SAME = 1e-9


def _same(a, b):
    if a is None or b is None or None in a or None in b:
        return False
    span = max(abs(a[1] - a[0]), abs(b[1] - b[0]), 1e-300)
    return abs(a[0] - b[0]) <= SAME * span and abs(a[1] - b[1]) <= SAME * span


class _Axes:
    """The data's extent and the user's window, per axis, of one Bokeh figure."""

    def __init__(self):
        self.extent = {}  #: axis → (start, end) of the data, as last drawn
        self.window = {}  #: axis → (start, end) the user zoomed or panned to, or None

    def zoomed(self, event):
        """A zoom, pan or reset in the browser: the user's window on each axis (None where it is the data's)."""
        for axis, window in (("x", (event.x0, event.x1)), ("y", (event.y0, event.y1))):
            self.window[axis] = None if _same(window, self.extent.get(axis)) else window


class KeptZoom:
    """The user's zoom of the curve plots of one view (give each plot's elements ``hooks=[kept.hook]``)."""

    def __init__(self):
        self._axes = weakref.WeakKeyDictionary()  # HoloViews plot → _Axes (a new plot starts unzoomed)

    def hook(self, plot, element):
        """HoloViews' plot hook: put back the user's window on each axis whose data extent has not moved."""
        axes = self._axes.get(plot)
        if axes is None:
            axes = self._axes[plot] = _Axes()
            plot.state.on_event(RangesUpdate, axes.zoomed)
        for axis in ("x", "y"):
            span = plot.handles.get(f"{axis}_range")
            if not isinstance(span, Range1d):  # a categorical axis (band names) always follows its data
                continue
            extent = (span.reset_start, span.reset_end)  # HoloViews sets both to the data's extent
            window = axes.window.get(axis)
            if window is not None and _same(extent, axes.extent.get(axis)):
                if not _same(window, (span.start, span.end)):
                    span.update(start=window[0], end=window[1])
            else:
                axes.window[axis] = None
            axes.extent[axis] = extent
