"""Sidebar sections: one :class:`panel.viewable.Viewer` each, widgets made from the settings' params.

Basic settings show at once; advanced ones (precedence >= ``ADVANCED``) sit in a
collapsed card. Sliders are throttled: the core runs when the slider is released
(or on Enter in its box). Widgets follow the SI/US switch (:mod:`dashboard.forms`).
"""

import io

import panel as pn
import param
from panel.viewable import Viewer

from .forms import SettingsForm
from .literal import markdown_text
from .state import MAX_UPLOAD_BYTES
from .upload import SizedFileInput
from .views.regions import RegionTable


def collapsed_card(content, title):
    """A collapsed card that renders ``content`` when first opened.

    A collapsed card's widgets would still be models of the page, and every plot
    update makes Bokeh walk all of them; most advanced settings are never opened.
    ``content`` may also be a function returning it, called when the card is first
    opened: a form's widgets cost a session about 10 ms each to build
    (docs/performance.md), and a session that never opens the card builds none.
    """
    card = pn.Card(title=title, collapsed=True, sizing_mode="stretch_width")

    def opened(event):
        if not event.new and not card.objects:
            card.objects = [content() if callable(content) else content]

    card.param.watch(opened, "collapsed")
    return card


def settings_panel(settings, notify=None):
    """Basic widgets, then an "Advanced" card, of one settings object (see :class:`SettingsForm`)."""
    basic, advanced = settings.basic_names(), settings.advanced_names()
    parts = [SettingsForm(settings, basic, notify=notify)]
    if advanced:
        parts.append(collapsed_card(lambda: SettingsForm(settings, advanced, notify=notify), "Advanced"))
    return pn.Column(*parts, sizing_mode="stretch_width")


def _upload(label, accept, received, too_large, css):
    """A file upload that refuses, in the browser, a file above the app's limit (:class:`SizedFileInput`)."""
    return SizedFileInput(received, too_large, label=label, accept=accept, max_bytes=MAX_UPLOAD_BYTES,
                          sizing_mode="stretch_width", margin=(5, 10), css_classes=[css])


class TreadPanel(Viewer):
    """Library pattern or uploaded image, scale, threshold, mode, element size and band."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.upload = _upload("Tread image", ".png,.jpg,.jpeg,.tif,.tiff,.bmp,.npz,.dxf,.svg", state.upload_tread_image,
                              state.refuse_large_upload, "w-upload-tread")
        self._layout = pn.Column(
            pn.pane.Markdown(f"Upload a tread image (PNG, JPEG, TIFF, BMP; at most "
                             f"{MAX_UPLOAD_BYTES // 2**20} MB), a saved pattern (.npz) or a CAD drawing (.dxf, "
                             ".svg: its outlines by layer, one pitch repeated by the sequence), or pick a library "
                             "pattern: its own size, band and pitches are shown, and an edit overrides one. Image "
                             "rows are the rolling direction; the top row enters the patch first."),
            self.upload, settings_panel(state.tread, state.reject), sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout


class RegionEdit(param.Parameterized):
    """Rib-height ratio of the picked groove region."""

    ratio = param.Number(default=0.0, bounds=(0.0, 1.0), step=0.05, precedence=1,
                         label="Rib-height ratio of the picked region", doc="Rib height / tread height, in [0, 1].")


class AnnotationPanel(Viewer):
    """Pick a groove on the tread image (tap), set its rib-height ratio; the region table is editable."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.edit = RegionEdit()
        self.apply = pn.widgets.Button(label="Apply ratio", color="primary", disabled=True,
                                       css_classes=["w-apply-ratio"])
        self.apply.on_click(lambda event: self._apply())
        self.picked = pn.pane.Markdown("Tap a groove on the tread image to pick it.", sizing_mode="stretch_width",
                                       height=40)
        self.table = RegionTable(state)
        state.param.watch(lambda *events: self._picked(), ["selected_region", "tread_result"])
        self._layout = pn.Column(self.picked, pn.widgets.EditableFloatSlider.from_param(self.edit.param.ratio,
                                                                                css_classes=["w-region-ratio"]),
                                 self.apply, self.table, sizing_mode="stretch_width")

    def _picked(self):
        region_id = self.state.selected_region
        result = self.state.tread_result
        if region_id is None or result is None or result.regions is None:
            self.picked.object = "Tap a groove on the tread image to pick it."
            self.apply.disabled = True
            return
        region = result.regions.regions[region_id - 1]
        self.picked.object = f"Picked region **{region_id}**: ratio {region.rib_height_ratio:g}, T {region.t:.3f}"
        self.edit.ratio = region.rib_height_ratio
        self.apply.disabled = False

    def _apply(self):
        if self.state.selected_region is not None:
            self.state.set_region_ratio(self.state.selected_region, self.edit.ratio)

    def __panel__(self):
        return self._layout


def _file_line(state, what, file_of, css):
    """A line naming the input file of the design in force (or that there is none)."""

    def line(design):
        file = file_of(design)
        return f"{what}: <code>{markdown_text(file.filename)}</code>" if file is not None else f"{what}: none uploaded"

    return pn.pane.Markdown(pn.bind(line, state.param.design), sizing_mode="stretch_width", margin=(0, 10),
                            css_classes=[css])


class FootprintPanel(Viewer):
    """Parametric footprint shape, or an uploaded measured pressure map."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.upload = _upload("Measured pressure map", ".csv,.png,.tif,.tiff,.jpg,.jpeg,.bmp",
                              state.upload_footprint_map, state.refuse_large_upload, "w-upload-footprint")
        map_line = _file_line(state, "Measured map", lambda design: design.footprint.map, "w-footprint-file")
        self._layout = pn.Column(settings_panel(state.footprint, state.reject), self.upload, map_line,
                                 sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout


class RoadPanel(Viewer):
    """Road texture kind and parameters or a height file; bedding stiffness and reference percentile."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.upload = _upload("Road height file", ".csv,.npy,.crg", state.upload_road_file, state.refuse_large_upload,
                              "w-upload-road")
        self._layout = pn.Column(settings_panel(state.road, state.reject), self.upload,
                                 _file_line(state, "Road file", lambda design: design.road.file, "w-road-file"),
                                 sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout


class OperatingPanel(Viewer):
    """Load, speed, revolutions and the unit system (all labels and axes follow)."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.units = pn.widgets.RadioButtonGroup.from_param(
            state.param.units, label="Units", sizing_mode="stretch_width", css_classes=["w-operating-units"])
        self._layout = pn.Column(pn.pane.Markdown("Units (labels, axes and values follow)", margin=(0, 10)),
                                 self.units, settings_panel(state.operating, state.reject), sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout


class ProjectPanel(Viewer):
    """Save and load a ``.treadex.json`` project; download the HTML report."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.save = pn.widgets.FileDownload(callback=self._project_bytes, filename="design.treadex.json",
                                            label="Save project", color="success", sizing_mode="stretch_width",
                                            css_classes=["w-project-save"])
        self.load = _upload("Load project", ".json", self._load, state.refuse_large_upload, "w-project-load")
        self.report = pn.widgets.FileDownload(callback=self._report_bytes, filename="treadex-report.html",
                                              label="Download report", color="primary",
                                              sizing_mode="stretch_width", css_classes=["w-report-download"])
        self._layout = pn.Column(self.save, self.load, self.report, sizing_mode="stretch_width")

    def _project_bytes(self):
        return io.BytesIO(self.state.project_json().encode("utf-8"))

    def _load(self, filename, data):
        return self.state.open_project(filename, data)

    def _report_bytes(self):
        from .report import report_html

        return io.BytesIO(report_html(self.state.simulation, baseline=self.state.baseline).encode("utf-8"))

    def __panel__(self):
        return self._layout
