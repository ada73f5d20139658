"""The Tire response tab: the treadless tire's belt (Kropp's plate, or the ring) driven by the design's roll.

The design's ``response`` stage (:attr:`core.simulation.Simulation.response`, cached
on the belt, the run and the tread) gives the belt's response to the design in force;
it takes about a second, so it runs as a job of the session's runner
(:mod:`dashboard.background`) when the tab shows a design it has not drawn. The tab
shows the belt's dispersion curves with the modes the tread drives, the modal
excitation on the same frequency axis, the radial velocity at the patch (spectrum
and 1/3-octave levels), the spindle force and
:func:`core.response.summary.response_summary`'s figures; the belt's settings sit
in a card. The levels are those of an uncalibrated belt (docs/response.md):
compare treads on one belt, not absolute values.
"""

import holoviews as hv
import numpy as np
import panel as pn
import param

from core.response.belt import natural_frequency
from core.response.summary import response_summary

from ..forms import SettingsForm
from ..literal import markdown_text
from .base import TabView
from .belt_fit import BeltFitPanel, measured_modes

#: Lateral orders drawn as dispersion curves (the plate's lowest; the ring has one).
CURVES = 6
POINT_COLOURS = {"leading": "#ff3b30", "centre": "#007aff", "trailing": "#34c759"}


class ResponseView(TabView):
    """Dispersion curves and excitation, belt velocity and its 1/3-octave levels, spindle force, belt settings."""

    response = param.Parameter(default=None, precedence=-1, doc="core BeltResponse drawn (or None).")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._follow(state)
        self.job = None  # the response being computed (a core.jobs.Job)
        self._computing = None  # the design key of that job
        self._drawn_key = None  # the design key of the response drawn
        belt = state.belt
        self.fit_panel = BeltFitPanel(state)
        settings = pn.Column(
            SettingsForm(belt, belt.basic_names(), notify=state.reject),
            pn.Card(SettingsForm(belt, belt.advanced_names(), notify=state.reject), title="Belt parameters",
                    collapsed=True, sizing_mode="stretch_width"),
            self.fit_panel,
            width=340)
        self.status = pn.pane.Markdown("Computing the belt response…", sizing_mode="stretch_width",
                                       css_classes=["w-response-status"])
        self.summary = pn.pane.Markdown("", sizing_mode="stretch_width", css_classes=["w-response-summary"])
        self.panes = {name: pn.pane.HoloViews(None, sizing_mode="stretch_width", linked_axes=False)
                      for name in ("dispersion", "excitation", "velocity", "levels", "spindle", "mobility")}
        self.panes["mobility"].visible = False  # shown once a measured mobility is uploaded
        self._layout = pn.Column(
            pn.Row(settings, pn.Column(self.status, self.summary, sizing_mode="stretch_width"),
                   sizing_mode="stretch_width"),
            pn.Row(self.panes["dispersion"], self.panes["excitation"], sizing_mode="stretch_width"),
            pn.Row(self.panes["velocity"], self.panes["levels"], sizing_mode="stretch_width"),
            self.panes["spindle"],
            self.panes["mobility"],
            sizing_mode="stretch_width",
        )
        self.fit_panel.param.watch(lambda event: self._draw_measured(), ["modes", "mobility", "fit"])
        self.param.watch(lambda event: self._start(), ["simulation", "shown"])
        self.param.watch(lambda event: self._draw(), "units")
        self._start()

    # ------------------------------------------------------------------ the computation
    def _start(self):
        """Compute the response of the design shown, as a job, unless it is drawn or being computed."""
        simulation = self.simulation
        if not self.shown or simulation is None:
            return
        key = simulation.design.key
        if key == self._drawn_key or key == self._computing:
            return
        jobs = self.state.jobs
        jobs.drop(self.job)  # a newer design supersedes the one being computed (its result is dropped)
        self.status.object = "Computing the belt response…"
        self._computing = key
        self.job = jobs.job("belt response", lambda job: simulation.response)
        jobs.start(self.job, done=lambda job: self._finished(job, simulation))

    def _finished(self, job, simulation):
        if job is not self.job:
            return
        self._computing = None
        if job.status != "done":
            self.status.object = "The belt response failed; the last one drawn is kept."
            if job.error is not None:
                self.state.reject(job.error)
            return
        self._drawn_key = simulation.design.key
        self._simulation_drawn = simulation
        self.response = job.result
        self._draw()

    def cancel(self):
        """Stop a running computation (the session is ending)."""
        self.state.jobs.drop(self.job)
        self.fit_panel.cancel()

    # ------------------------------------------------------------------ drawing
    def _draw(self):
        response = self.response
        if response is None:
            return
        summary = response_summary(self._simulation_drawn, response)
        self.status.object = (f"The belt response of {markdown_text(summary['pattern'])} on the "
                              f"{summary['model']} belt{', rotating' if summary['rotation'] else ''} "
                              f"(design {summary['design_key'][:8]}).")
        self.summary.object = summary_markdown(summary)
        self.panes["excitation"].object = excitation_plot(response)
        self.panes["velocity"].object = velocity_plot(response)
        self.panes["levels"].object = levels_plot(response)
        self.panes["spindle"].object = spindle_plot(response)
        self._draw_measured()

    def _draw_measured(self):
        """The dispersion curves with the uploaded modes over them, and the uploaded mobility over the model's."""
        response = self.response
        if response is None:
            return
        self.panes["dispersion"].object = dispersion_plot(response, measured_modes(self.fit_panel))
        mobility = self.fit_panel.mobility
        self.panes["mobility"].visible = mobility is not None
        if mobility is not None:
            self.panes["mobility"].object = mobility_plot(response.belt, mobility, self.fit_panel.drive_mm * 1e-3,
                                                          self.fit_panel.fit)

    def __panel__(self):
        return self._layout


# ---------------------------------------------------------------------- the figures
def summary_markdown(summary):
    """The response's figures (:func:`core.response.summary.response_summary`) as a short text."""
    lowest = ", ".join(f"({m['n']}, {m['m']}) {m['f']:.1f} Hz" for m in summary["natural_frequencies_hz"][:4])
    peak = summary["spindle_force_peak_hz"]
    return (f"**{summary['modes_used']} modes** summed (natural frequency up to {summary['mode_cutoff_hz']:g} Hz); "
            f"lowest (n, m): {lowest or '—'}.\n\n"
            f"Overall radial velocity level **{summary['overall_velocity_level_db']:.1f} dB** re 1e-9 m/s (mean of "
            f"the three points); spindle force peak {'—' if peak is None else f'{peak:.1f} Hz'}; radiated-power "
            f"proxy **{summary['radiated_power_proxy_db']:.1f} dB** re 1 pW.\n\n"
            + (f"The belt fitted to {markdown_text(summary['calibration'])}." if summary["calibration"] else
               "The belt's default parameters are chosen, not published: compare treads on one belt, not levels "
               "with measurements (docs/response.md)."))


def _db(values, reference):
    values = np.abs(np.asarray(values))
    with np.errstate(divide="ignore"):
        return 20 * np.log10(np.maximum(values, 1e-300) / reference)


def mode_excitation(response):
    """Each kept mode's order pair (n, m), natural frequency f [Hz] and modal force at the first line at or above f [N].

    A cos and a sin shape of one order pair are one point, their amplitudes summed in power.
    """
    modes = response.modes
    frequency = modes.frequency
    upper = response.frequency[-1]
    rows, cols = np.nonzero(modes.kept & (frequency <= upper))
    lines = np.clip(np.searchsorted(response.frequency, frequency[rows, cols]), 0, response.frequency.size - 1)
    force = np.abs(response.modal_force[lines, rows, cols]) ** 2
    n, m = modes.circumferential_orders[cols], modes.lateral_orders[rows]
    pairs = {}
    for key, f, power in zip(zip(n.tolist(), m.tolist()), frequency[rows, cols].tolist(), force.tolist()):
        pairs.setdefault(key, [f, 0.0])[1] += power
    keys = sorted(pairs)
    return (np.array([k[0] for k in keys]), np.array([k[1] for k in keys]), np.array([pairs[k][0] for k in keys]),
            np.sqrt([pairs[k][1] for k in keys]))


def dispersion_plot(response, measured=None):
    """Natural frequency against circumferential order for the lowest lateral orders, the driven modes over them,
    and ``measured`` modes ((n, m, f) arrays, or None) as white-edged markers."""
    belt, modes = response.belt, response.modes
    upper = float(response.frequency[-1])
    layers = []
    for m in modes.lateral_orders[:CURVES].tolist():
        n = np.arange(int(modes.circumferential_orders.max()) + 1)
        f = natural_frequency(belt, n, m)
        keep = f <= upper * 1.05
        if keep.any():
            layers.append(hv.Curve((n[keep], f[keep]), "n", "f", label=f"m = {m}").opts(line_width=1.2))
    n, m, f, force = mode_excitation(response)
    level = _db(force, 1.0)
    layers.append(hv.Points((n, f, level, m), kdims=["n", "f"], vdims=["modal force", "m"]).opts(
        color="modal force", cmap="inferno", size=6, colorbar=True, clabel="modal force at f [dB re 1 N]",
        tools=["hover"]))
    if measured is not None:
        n, m, f = measured
        layers.append(hv.Scatter((n, f, m), "n", ["f", "m"], label="measured").opts(
            color="#00c7be", marker="diamond", size=9, line_color="white", tools=["hover"]))
    return hv.Overlay(layers).opts(
        hv.opts.Curve(color=hv.Cycle("Category10")),
        hv.opts.Overlay(title="Belt dispersion, the modes the tread drives",
                        xlabel="circumferential order n", ylabel="frequency [Hz]", ylim=(0, upper), responsive=True,
                        height=360, legend_position="right"))


def mobility_plot(belt, mobility, lateral, fit=None):
    """The measured drive-point mobility over the design's belt's (and the fitted belt's) [dB re 1 m s⁻¹ N⁻¹]."""
    from core.response.calibration.model import default_mobility_cutoff, drive_point_mobility, mobility_modes

    cutoff = default_mobility_cutoff(mobility.frequency)
    curves = [hv.Curve((mobility.frequency, _db(mobility.mobility, 1.0)), "frequency", "mobility",
                       label="measured").opts(color="#8e8e93", line_width=2)]
    lateral = float(np.clip(lateral, -0.49 * belt.width, 0.49 * belt.width))
    for label, model, colour in (("design's belt", belt, "#007aff"),
                                 ("fitted belt", None if fit is None else fit.belt, "#ff9500")):
        if model is not None:
            values = drive_point_mobility(model, mobility.frequency, lateral, mobility_modes(model, cutoff))
            curves.append(hv.Curve((mobility.frequency, _db(values, 1.0)), "frequency", "mobility",
                                   label=label).opts(color=colour, line_width=1.2))
    return hv.Overlay(curves).opts(
        hv.opts.Overlay(title="Drive-point mobility: measured and model", xlabel="frequency [Hz]",
                        ylabel="mobility [dB re 1 m/(s·N)]", logx=True, responsive=True, height=300,
                        legend_position="bottom"))


def excitation_plot(response):
    """The patch forces' drive of all modes on the frequency axis of the dispersion plot: √Σ|F_nm(f)|²."""
    total = np.sqrt((np.abs(response.modal_force) ** 2).reshape(response.frequency.size, -1).sum(axis=1))
    keep = response.frequency > 0
    return hv.Curve((_db(total[keep], 1.0), response.frequency[keep]), "level", "f").opts(
        title="Modal excitation", xlabel="√Σ|modal force|² [dB re 1 N]", ylabel="frequency [Hz]",
        ylim=(0, float(response.frequency[-1])), responsive=True, height=360, max_width=320, color="#5856d6",
        tools=["hover"])


def velocity_plot(response):
    """Radial velocity amplitude spectra at the output points [dB re 1e-9 m/s]."""
    curves = []
    upper = float(response.frequency[-1])  # the lines kept: the spectrum is 0 above them
    for point in response.points:
        spectrum = response.velocity_spectrum(point)
        keep = (spectrum.frequency > 0) & (spectrum.frequency <= upper) & (spectrum.values > 0)
        curves.append(hv.Curve((spectrum.frequency[keep], _db(spectrum.values[keep], 1e-9)), "frequency", "level",
                               label=point).opts(color=POINT_COLOURS.get(point, "#8e8e93"), line_width=1))
    return hv.Overlay(curves).opts(
        hv.opts.Overlay(title="Belt radial velocity at the patch", xlabel="frequency [Hz]",
                        ylabel="velocity [dB re 1e-9 m/s]", logx=True, responsive=True, height=320,
                        legend_position="bottom"))


def levels_plot(response):
    """1/3-octave levels of the radial velocity at the output points, at the bands' nominal centres."""
    layers = []
    for point in response.points:
        levels = response.velocity_levels(point)
        finite = np.isfinite(levels.level_db)
        data = (levels.centre[finite], levels.level_db[finite])
        colour = POINT_COLOURS.get(point, "#8e8e93")
        layers += [hv.Curve(data, "band centre", "level", label=point).opts(color=colour, line_width=1.5),
                   hv.Scatter(data, "band centre", "level", label=point).opts(color=colour, size=5)]
    return hv.Overlay(layers).opts(
        hv.opts.Overlay(title="Belt velocity, 1/3-octave bands", xlabel="band centre [Hz]",
                        ylabel="level [dB re 1e-9 m/s]", logx=True, responsive=True, height=320,
                        legend_position="bottom"),
        hv.opts.Scatter(tools=["hover"]))


def spindle_plot(response):
    """Amplitude spectra of the spindle force, vertical and fore-aft [N]."""
    curves = []
    upper = float(response.frequency[-1])
    for direction, colour in (("vertical", "#007aff"), ("longitudinal", "#ff9500")):
        spectrum = response.spindle_force_spectrum(direction)
        keep = (spectrum.frequency > 0) & (spectrum.frequency <= upper)
        curves.append(hv.Curve((spectrum.frequency[keep], spectrum.values[keep]), "frequency", "force",
                               label=direction).opts(color=colour, line_width=1))
    return hv.Overlay(curves).opts(
        hv.opts.Overlay(title="Spindle force (the foundation's force on the rim)", xlabel="frequency [Hz]",
                        ylabel="amplitude [N]", logx=True, responsive=True, height=280, legend_position="bottom"))
