"""The Tire response tab's belt calibration: upload measured modes and/or a mobility, fit the belt, apply it.

The fit is :func:`core.response.calibration.fit_design` (the command line's ``treadex
response fit``), run as a job of the session's runner; *Apply* makes
:meth:`~core.response.calibration.fit.BeltFit.apply`'s design the session's. A bad
file or a refused fit is a notification, and the panel keeps what it had.
"""

import io

import numpy as np
import panel as pn
import param
from panel.viewable import Viewer

from core.errors import TreadexError
from core.response.calibration import fit_design, read_mobility, read_modes
from core.response.calibration.model import SYMBOLS, UNITS

from ..literal import markdown_text
from ..upload import SizedFileInput

#: Largest measured file the panel takes [byte] (a modal table or an FRF is a few kB).
MAX_FILE_BYTES = 2 * 2**20


class BeltFitPanel(Viewer):
    """Measured modes and mobility, *Fit belt* (a job), the fitted table and *Apply*."""

    modes = param.Parameter(default=None, precedence=-1, doc="The uploaded ModalData (or None).")
    mobility = param.Parameter(default=None, precedence=-1, doc="The uploaded MobilityData (or None).")
    fit = param.Parameter(default=None, precedence=-1, doc="The last BeltFit (or None).")
    belt_mass = param.Number(default=None, allow_None=True, bounds=(0, 1e3), inclusive_bounds=(False, True),
                             label="Belt mass [kg]", doc="The belt's weighed mass (held in the fit); empty: fitted "
                             "from a mobility's level.")
    drive_mm = param.Number(default=0.0, bounds=(-500.0, 500.0), label="Drive position [mm]",
                            doc="Lateral position of the mobility's drive from the centre line.")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.job = None
        self.modes_upload = SizedFileInput(self._take_modes, self._too_large, label="Measured modes (CSV)",
                                           accept=".csv", max_bytes=MAX_FILE_BYTES, sizing_mode="stretch_width",
                                           css_classes=["w-upload-belt-modes"])
        self.mobility_upload = SizedFileInput(self._take_mobility, self._too_large, label="Measured mobility (CSV)",
                                              accept=".csv", max_bytes=MAX_FILE_BYTES, sizing_mode="stretch_width",
                                              css_classes=["w-upload-belt-mobility"])
        self.fit_button = pn.widgets.Button(label="Fit belt", color="primary", disabled=True,
                                            css_classes=["w-belt-fit"])
        self.apply_button = pn.widgets.Button(label="Apply", color="success", disabled=True,
                                              css_classes=["w-belt-apply"])
        self.fit_button.on_click(lambda event: self.start_fit())
        self.apply_button.on_click(lambda event: self.apply())
        self.progress = pn.indicators.Progress(value=0, max=100, visible=False, sizing_mode="stretch_width")
        self.message = pn.pane.Markdown("Upload the modes of your tire (n, m, frequency_hz) and/or its drive-point "
                                        "mobility to fit the belt (docs/response.md, Calibrating to your tire).",
                                        sizing_mode="stretch_width", css_classes=["w-belt-fit-message"])
        self.table = pn.pane.Markdown("", sizing_mode="stretch_width", css_classes=["w-belt-fit-table"])
        self._layout = pn.Card(
            self.modes_upload, self.mobility_upload,
            pn.Param(self.param, parameters=["belt_mass", "drive_mm"], show_name=False,
                     widgets={"belt_mass": {"type": pn.widgets.FloatInput, "css_classes": ["w-belt-mass"]},
                              "drive_mm": pn.widgets.FloatInput}),
            pn.Row(self.fit_button, self.apply_button), self.progress, self.message, self.table,
            title="Calibrate the belt to a measured tire", collapsed=False, sizing_mode="stretch_width")

    # ------------------------------------------------------------------ the files
    def _too_large(self, name, size):
        self.state.reject(f"{name}: {size / 2**20:.1f} MB is larger than {MAX_FILE_BYTES // 2**20} MB")

    def _take(self, reader, name, data, target):
        try:
            value = reader(io.BytesIO(data), name=name)
        except TreadexError as exc:
            return self.state.reject(exc)  # the panel keeps its previous file
        setattr(self, target, value)
        self.fit = None
        self.apply_button.disabled = True
        self.fit_button.disabled = False
        self.message.object = f"{markdown_text(name)}: {value.count} {'modes' if target == 'modes' else 'lines'}."
        return True

    def _take_modes(self, name, data):
        return self._take(read_modes, name, data, "modes")

    def _take_mobility(self, name, data):
        return self._take(read_mobility, name, data, "mobility")

    # ------------------------------------------------------------------ the fit
    def start_fit(self):
        """Fit the design's belt to the files, as a job; the table shows the result, a refusal notifies."""
        design, modes, mobility = self.state.design, self.modes, self.mobility
        if modes is None and mobility is None:
            return self.state.reject("belt fit: upload measured modes or a mobility first")
        mass, lateral = self.belt_mass, self.drive_mm * 1e-3
        self.state.jobs.drop(self.job)
        self.fit_button.disabled = True
        self.progress.param.update(visible=True, value=0)
        self.message.object = "Fitting the belt…"

        def compute(job):
            return fit_design(design, modes=modes, mobility=mobility, lateral=lateral, belt_mass=mass,
                              progress=job.report)  # a cancelled job stops the fit at its next evaluation

        self.job = self.state.jobs.job("belt fit", compute)
        self.state.jobs.start(self.job, progress=self._progress, done=self._finished)
        return True

    def _progress(self, job):
        self.progress.value = int(100 * job.progress)
        self.message.object = job.message or "Fitting the belt…"

    def _finished(self, job):
        if job is not self.job:
            return
        self.progress.visible = False
        self.fit_button.disabled = False
        if job.status != "done":
            self.message.object = "The fit was refused; the belt is unchanged."
            error = job.exception if isinstance(job.exception, TreadexError) else job.error
            self.state.reject(error or "belt fit: failed")
            return
        self.fit = job.result
        self.apply_button.disabled = False
        self.message.object = f"Fitted to {markdown_text(self.fit.description)}; *Apply* puts it in the design."
        self.table.object = fit_markdown(self.fit)

    def apply(self):
        """Make the design with the fitted belt the session's; False (design kept) when refused."""
        if self.fit is None:
            return self.state.reject("belt fit: fit the belt first")
        try:
            design = self.fit.apply(self.state.design)
        except TreadexError as exc:
            return self.state.reject(exc)
        applied = self.state.apply(design)
        if applied:
            self.message.object = f"Applied: the belt is fitted to {markdown_text(self.fit.description)}."
        return applied

    def cancel(self):
        self.state.jobs.drop(self.job)

    def __panel__(self):
        return self._layout


def fit_markdown(fit):
    """The fitted parameters with their standard errors, and the modes with the largest errors, as Markdown."""
    lines = ["| parameter | fitted | ± 1 σ | unit |", "| --- | --- | --- | --- |"]
    for name in fit.free:
        value, error = getattr(fit.belt, name), fit.standard_errors[name]
        lines.append(f"| {SYMBOLS[name]} | {value:.5g} | {error:.2g} | {UNITS[name]} |")
    for name, value in fit.fixed.items():
        lines.append(f"| {SYMBOLS.get(name, name)} | {value:.5g} (held) | | {UNITS.get(name, '')} |")
    text = "\n".join(lines)
    if fit.modes:
        worst = sorted(fit.modes, key=lambda row: -abs(row["relative_error"]))[:5]
        text += ("\n\n| (n, m) | measured [Hz] | fitted [Hz] | error |\n| --- | --- | --- | --- |\n"
                 + "\n".join(f"| ({r['n']}, {r['m']}) | {r['measured_hz']:.1f} | {r['fitted_hz']:.1f} | "
                             f"{100 * r['relative_error']:+.2f} % |" for r in worst))
    if fit.warnings:
        text += "\n\n" + "\n\n".join(f"⚠ {markdown_text(w)}" for w in fit.warnings)
    return text


def measured_modes(panel):
    """(n, f) of the uploaded modes to draw over the dispersion curves: the labelled ones, and after a fit the
    unlabelled ones at the orders they were matched to; (m) beside."""
    modes = panel.modes
    if modes is None:
        return None
    if panel.fit is not None and panel.fit.modes:
        rows = panel.fit.modes
        return (np.array([r["n"] for r in rows]), np.array([r["m"] for r in rows]), modes.frequency)
    keep = modes.labelled
    return modes.n[keep], modes.m[keep], modes.frequency[keep]
