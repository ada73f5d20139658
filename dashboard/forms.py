"""Widgets of unit-aware settings, linked both ways, that follow a unit switch.

``pn.Param`` keeps an editable slider's hard bounds (``fixed_start``/``fixed_end``)
from the moment it builds the widget, so after an SI ↔ US switch a converted value
falls outside them and the update fails. This form links each widget itself: when a
setting's value, bounds, label or options change it moves the widget's range and
label first, then its value. Numbers are editable, throttled sliders (they act on
release, or on Enter in their box) or plain number boxes.

A widget has no hard bounds of its own: the browser would silently keep a number
typed outside them in the box and send nothing. Every value reaches the settings,
which refuse it aloud (a notification naming the setting and the value), and the
widget shows the value in force again.
"""

import math
from functools import partial

import panel as pn
import param
from panel.viewable import Viewer

from core._settings import range_rule

#: Shown digits of a number (numbro format: at most 5 decimals); typed values keep every digit.
DISPLAY_FORMAT = "0[.][00000]"


def choice_labels(objects):
    """Options of a select: {label: value}, a value's underscores shown as spaces ("tire_size" → "tire size")."""
    return {str(value).replace("_", " "): value for value in objects}


def widget_class(settings, name):
    """CSS class of the widget of one setting (stable hooks for browser tests)."""
    return f"w-{type(settings).__name__.removesuffix('Settings').lower()}-{name}"


def _number_limits(p, value):
    """Slider range of a Number parameter: its soft bounds, or a range around ``value``."""
    low, high = p.get_soft_bounds()
    if low is None:
        low = min(value, 0.0) if value is not None else 0.0
    if high is None:
        high = max(2 * abs(value), low + 1.0) if value is not None else low + 1.0
    return {"start": low, "end": high}


def refusal(p, value, error):
    """The one-line message of a value that parameter ``p`` refused with ``error``.

    A number outside the bounds is told the rule in the design's own words (core's
    :func:`~core._settings.range_rule`, with open and closed bounds), in the unit its
    label shows.
    """
    low, high = p.bounds if isinstance(p, param.Number) and p.bounds else (None, None)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(value):
            return f"{p.label}: {value:g} refused: it must be finite"
        low_open, high_open = (not i for i in getattr(p, "inclusive_bounds", (True, True)))
        rule = range_rule(value, low, high, low_open, high_open)
        if rule:
            return f"{p.label}: {value:g} refused: it {rule}"
    return f"{p.label}: {value!r} refused ({str(error).splitlines()[0]})"


def _show_number(slider, value):
    """Put ``value`` on an editable slider, its box and its slider, the throttled values included.

    The box's own throttled value starts at 0 whatever the slider shows, and a box
    whose throttled value does not change sends nothing: a 0 typed in it would
    never arrive.
    """
    for part in slider.select(pn.widgets.Widget):
        if "value_throttled" in part.param:
            with param.edit_constant(part):
                part.param.update(value=value, value_throttled=value)


class SettingsForm(Viewer):
    """One widget per named setting of a :class:`~dashboard.settings.UnitAware` object.

    Parameters
    ----------
    settings : param.Parameterized
        The settings whose parameters the widgets edit.
    names : list of str
        Parameters to show, in order.
    inputs : collection of str, optional
        Numbers shown as a plain number box instead of a slider.
    notify : callable, optional
        Called with a one-line message when a value is refused.
    """

    def __init__(self, settings, names, inputs=(), notify=None, **params):
        super().__init__(**params)
        self.settings = settings
        self._inputs = set(inputs)
        self._notify = notify or (lambda message: None)
        self._syncing = False
        self.widgets = {name: self._widget(name) for name in names}
        for what in ("value", "bounds", "label", "objects"):
            settings.param.watch(self._changed, list(names), what=what)
        self._layout = pn.Column(*self.widgets.values(), sizing_mode="stretch_width")

    def _kind(self, name):
        p = self.settings.param[name]
        if isinstance(p, param.Boolean):
            return "checkbox"
        if isinstance(p, param.Selector):
            return "select"
        if isinstance(p, param.Number):  # Integer too
            return "input" if name in self._inputs else "slider"
        if isinstance(p, param.String):
            return "text"
        raise TypeError(f"no widget for {type(p).__name__} parameter {name!r}")

    def _widget(self, name):
        p = self.settings.param[name]
        value = getattr(self.settings, name)
        kind = self._kind(name)
        integer = isinstance(p, param.Integer)
        if kind == "checkbox":
            cls, options, event = pn.widgets.Checkbox, {}, "value"
        elif kind == "select":
            cls, options, event = pn.widgets.Select, {"options": choice_labels(p.objects)}, "value"
        elif kind == "text":
            cls, options, event = pn.widgets.TextInput, {}, "value"
        elif kind == "input":
            cls = pn.widgets.IntInput if integer else pn.widgets.FloatInput
            options = {"step": p.step or (1 if integer else 0.1)}
            if not integer:
                options["format"] = DISPLAY_FORMAT  # 7.62, not 7.619999999999999 after a unit round trip
            event = "value"
        else:
            cls = pn.widgets.EditableIntSlider if integer else pn.widgets.EditableFloatSlider
            options = {"step": p.step or (1 if integer else 0.01), **_number_limits(p, value)}
            if not integer:
                options["format"] = DISPLAY_FORMAT
            event = "value_throttled"
        if "description" in cls.param:  # a tooltip, where the widget has one
            options["description"] = p.doc
        widget = cls(value=value, label=p.label, css_classes=[widget_class(self.settings, name)],
                     sizing_mode="stretch_width", **options)
        if kind == "slider":
            _show_number(widget, value)
        widget.param.watch(partial(self._edited, name), event)
        return widget

    def _edited(self, name, event):
        if self._syncing:
            return
        try:
            setattr(self.settings, name, event.new)
        except ValueError as exc:
            self._notify(refusal(self.settings.param[name], event.new, exc))
        if getattr(self.settings, name) != event.new:  # refused here, or by the design (the state put it back)
            self._sync_later(name)

    def _sync_later(self, name):
        """:meth:`_sync` now, and again once Panel has applied the browser's change, sending it to the browser.

        While Panel applies a change from the browser it sends none of that widget's
        properties back, and the rest of the change (an editable slider's box and
        slider) sets the refused value on the widget again.
        """
        self._sync(name)
        doc = pn.state.curdoc
        if doc is not None and doc.session_context is not None:
            pn.state.execute(partial(self._resend, name), schedule=True)

    def _resend(self, name):
        self._sync(name)
        self._syncing = True
        try:
            for part in self.widgets[name].select(pn.widgets.Widget):  # a box showing the refused value
                if "value" in part.param:
                    part.param.trigger("value")
        finally:
            self._syncing = False

    def _changed(self, *events):
        for name in dict.fromkeys(e.name for e in events):
            self._sync(name)

    def _sync(self, name):
        """Bounds, label and options first, then the value (which must lie within them)."""
        widget, p, value = self.widgets[name], self.settings.param[name], getattr(self.settings, name)
        kind = self._kind(name)
        self._syncing = True
        try:
            meta = {"label": p.label}
            if kind == "slider":
                meta.update(_number_limits(p, value))
                meta["step"] = p.step or widget.step
            elif kind == "input":
                meta["step"] = p.step or widget.step
            elif kind == "select":
                meta["options"] = choice_labels(p.objects)
            widget.param.update(meta)
            if kind == "slider":
                _show_number(widget, value)
            else:
                widget.value = value
        finally:
            self._syncing = False

    def __panel__(self):
        return self._layout
