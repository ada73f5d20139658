"""The Pitches tab: the design's sequence, its order and modulation spectra, a search, and before/after.

The search (:func:`core.pitch.search_sequence`) is a job of the session's runner
(:mod:`dashboard.background`): one restart after another, it reports its best
objective every 50 iterations, and a periodic callback of the session draws the
progress; *Cancel* stops it at the next report, with the best of what it ran.
*Apply to design* makes the best sequence the design's (through the state's one
guarded path) and overlays the zone-force spectra and 1/3-octave levels of the
design before and after.
"""


import holoviews as hv
import numpy as np
import panel as pn
import param

from core import spectra
from core.errors import TreadexError
from core.pitch import design_sequence, rules_of, search_sequence
from core.tread.pitch_design import analyse, tonal_orders
from core.tread.pitch_search import Objective

from .. import units as du
from ..literal import markdown_text
from .base import TabView
from .listening import pitch_player

#: Colour (and its name, for the strip's title) of each pitch size, in ascending order of ratio.
SIZE_COLOURS = (("#4c78a8", "blue"), ("#f2cf5b", "yellow"), ("#e45756", "red"), ("#72b7b2", "teal"),
                ("#b279a2", "purple"))


class PitchRulesForm(param.Parameterized):
    """The mould's rules and the search's budget, as the designer sets them.

    The boxes carry no hard bounds (a browser would keep a value typed outside them
    and send nothing); :meth:`checked` refuses a bad one aloud when the search starts.
    """

    max_run = param.Integer(default=4, label="Longest run", doc="Longest run of equal pitches.")
    min_run = param.Integer(default=1, label="Shortest run", doc="Shortest run of equal pitches.")
    forbid = param.String(default="", label="Forbidden neighbours",
                          doc="Pairs of sizes that may not be neighbours, e.g. 'SL' or 'SL,ML'.")
    modulation_weight = param.Number(default=0.0, label="Modulation weight",
                                     doc="Weight of the modulation peak in the objective.")
    restarts = param.Integer(default=2, label="Restarts", doc="Independent tabu searches.")
    iterations = param.Integer(default=300, label="Iterations a restart", doc="Tabu iterations of each restart.")
    seed = param.Integer(default=1, label="Seed", doc="The same seed gives the same sequence.")

    #: What the search accepts of each budget box (the rules' own are checked by PitchRules).
    RANGES = {"restarts": (1, 64), "iterations": (1, 100_000), "seed": (0, 2**31 - 1), "modulation_weight": (0, 1000)}

    def checked(self, design):
        """The rules for ``design`` and the budget; a TreadexError naming the box and its value when one is bad."""
        for name, (low, high) in self.RANGES.items():
            value = getattr(self, name)
            if value is None or not np.isfinite(value) or not low <= value <= high:
                raise TreadexError(f"{self.param[name].label}: {value} refused: it must be between {low} and {high}")
        pairs = tuple(p for p in (part.strip() for part in self.forbid.replace(" ", ",").split(",")) if p)
        return rules_of(design, max_run=self.max_run, min_run=1 if self.min_run is None else self.min_run,
                        forbid=pairs)  # an emptied box: no such rule


class PitchView(TabView):
    """The design's pitch sequence analysed, optimised under the rules, and applied."""

    best_sequence = param.String(default="", precedence=-1, doc="Best sequence of the last search.")
    searching = param.Boolean(default=False, precedence=-1, doc="A search is running.")
    before = param.Parameter(default=None, precedence=-1, doc="The simulation before the last applied sequence.")

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.form = PitchRulesForm()
        self._follow(state)
        self.job = None  # the search running (a core.jobs.Job)
        self._analysed = (None, None)  # (design, its analysis)
        self.optimise_button = pn.widgets.Button(label="Optimise", color="primary", css_classes=["w-pitch-optimise"])
        self.cancel_button = pn.widgets.Button(label="Cancel", disabled=True, css_classes=["w-pitch-cancel"])
        self.apply_button = pn.widgets.Button(label="Apply to design", color="success", disabled=True,
                                              css_classes=["w-pitch-apply"])
        self.optimise_button.on_click(lambda event: self.optimise())
        self.param.watch(lambda event: self._enable(), "design")
        self._enable()
        self.cancel_button.on_click(lambda event: self.job is not None and self.job.cancel())
        self.apply_button.on_click(lambda event: self.apply())
        self.bar = pn.indicators.Progress(value=0, max=1, sizing_mode="stretch_width", bar_color="primary")
        self.live = pn.pane.Markdown("", css_classes=["w-pitch-live"], sizing_mode="stretch_width")
        inputs = {name: pn.widgets.IntInput for name in ("max_run", "min_run", "restarts", "iterations", "seed")}
        inputs |= {"modulation_weight": pn.widgets.FloatInput, "forbid": pn.widgets.TextInput}
        form = pn.Column(*[kind.from_param(self.form.param[name], css_classes=[f"w-pitch-{name.replace('_', '-')}"],
                                           width=280) for name, kind in inputs.items()])
        summary = self._text(pn.pane.Markdown, self._summary, self.param.design, sizing_mode="stretch_width",
                             css_classes=["w-pitch-summary"])
        self._layout = pn.Row(
            pn.Column("### Rules and search", form, pn.Row(self.optimise_button, self.cancel_button),
                      self.bar, self.live, self.apply_button, width=320),
            pn.Column(summary, pn.pane.HoloViews(hv.DynamicMap(pn.bind(self._strip, self.param.design)),
                                                 sizing_mode="stretch_width"),
                      pn.pane.HoloViews(hv.DynamicMap(pn.bind(self._orders, self.param.design)),
                                        sizing_mode="stretch_width"),
                      pn.pane.HoloViews(hv.DynamicMap(pn.bind(self._modulation, self.param.design)),
                                        sizing_mode="stretch_width"),
                      pn.Column(*[pn.pane.HoloViews(hv.DynamicMap(pn.bind(self._compared, self.param.simulation,
                                                                       self.param.before, self.param.units, which)),
                                                 sizing_mode="stretch_width") for which in ("spectrum", "levels")],
                             sizing_mode="stretch_width", css_classes=["w-pitch-compared"]),
                      pitch_player(self), sizing_mode="stretch_width"),
            sizing_mode="stretch_width")

    def _enable(self):
        """Optimise only a design that lays out a sequence, and not twice at once."""
        self.optimise_button.disabled = self.searching or self._analysis(self.design) is None

    # ------------------------------------------------------------------ the design's sequence
    def _analysis(self, design):
        """The analysis of the design's sequence (None without one), made once per design for every figure."""
        if self._analysed[0] is not design:
            try:
                sequence = design_sequence(design)
                analysis = analyse(sequence, rules_of(design).ratios)
            except TreadexError:
                analysis = None
            self._analysed = (design, analysis)
        return self._analysed[1]

    def _summary(self, design):
        analysis = self._analysis(design)
        if analysis is None:
            return ("This tread lays out no pitch sequence (its image is repeated round the band). Pick the "
                    "*variable-pitch* library pattern, or give the tread a pitch sequence, to design one.")
        counts = ", ".join(f"{size} {count}" for size, count in analysis.counts.items())
        return (f"**{analysis.n_pitches} pitches** ({markdown_text(counts)}); tonal peak "
                f"**{analysis.tonal_peak:.4f}** at order {analysis.tonal_peak_order} (orders {analysis.orders[0]}-"
                f"{analysis.orders[1]}; a constant pitch gives 1); modulation peak {analysis.modulation_peak:.3f} "
                f"pitches at order {analysis.modulation_peak_order}; longest run {analysis.max_run}.\n\n"
                f"<code>{markdown_text(analysis.sequence)}</code>")

    def _strip(self, design):
        """The sequence as a strip of pitches, each as long as its ratio, coloured by size."""
        analysis = self._analysis(design)
        if analysis is None:
            return hv.Rectangles([]).opts(height=90, responsive=True, title="Pitch sequence: none")
        ratios = np.array([analysis.ratios[s] for s in analysis.sequence])
        starts = np.concatenate([[0.0], np.cumsum(ratios)[:-1]]) / ratios.sum()
        ends = starts + ratios / ratios.sum()
        sizes = list(analysis.sizes)
        data = [(a, 0, b, 1, s) for a, b, s in zip(starts, ends, analysis.sequence)]
        colours = {s: SIZE_COLOURS[i % len(SIZE_COLOURS)][0] for i, s in enumerate(sizes)}
        key = ", ".join(f"{s} {SIZE_COLOURS[i % len(SIZE_COLOURS)][1]}" for i, s in enumerate(sizes))
        return hv.Rectangles(data, vdims="size").opts(
            color="size", cmap=colours, line_color="white", height=110, responsive=True, yaxis=None,
            xlabel="position round the band [fraction of the circumference]", show_legend=False,
            title=f"Pitch sequence: {analysis.n_pitches} pitches ({key})", tools=["hover"])

    def _orders(self, design):
        analysis = self._analysis(design)
        if analysis is None:
            return hv.Spikes([]).opts(height=260, responsive=True, title="Order coefficients")
        n = analysis.n_pitches
        every = analyse(analysis.sequence, analysis.ratios, (1, 4 * n))
        spikes = hv.Spikes((np.arange(1, 4 * n + 1), every.amplitudes), "order", "c_h").opts(
            responsive=True, height=260, xlabel="order [1/rev]", ylabel="c_h [-]", tools=["hover"],
            title=f"Order coefficients c_h (tonal band {analysis.orders[0]}-{analysis.orders[1]} shaded)")
        return hv.VSpan(*analysis.orders).opts(color="#fdd49e", alpha=0.4) * spikes

    def _modulation(self, design):
        analysis = self._analysis(design)
        if analysis is None or not analysis.modulation.size:
            return hv.Spikes([]).opts(height=200, responsive=True, title="Modulation spectrum")
        return hv.Spikes((np.arange(1, analysis.modulation.size + 1), analysis.modulation), "order", "m_q").opts(
            responsive=True, height=200, xlabel="modulation order q [1/rev]", ylabel="m_q [pitches]",
            title="Modulation spectrum of the accumulated arc-length deviation", tools=["hover"], line_width=3)

    def _compared(self, simulation, before, units, which):
        """The leading-zone force's amplitude spectrum (``which`` "spectrum") or 1/3-octave levels ("levels")
        before and after the last applied sequence (empty until one is applied)."""
        force = du.label(units, "force")
        if which == "spectrum":
            dims, opts = ("frequency", "amplitude"), dict(logy=True, ylabel=f"amplitude [{force}]",
                                                            xlabel="frequency [Hz]",
                                                            title="Leading-zone force before and after")
        else:
            dims, opts = ("band centre", "level"), dict(ylabel=f"level [dB re 1 {force}]", xlabel="band centre [Hz]",
                                                        title="1/3-octave levels before and after")
        curves = []
        if before is not None and simulation is not None and before is not simulation:
            for label, sim in (("before", before), ("after", simulation)):
                run = sim.run
                signal = du.from_si(units, "force", run.result.zone_force["leading"])
                if which == "spectrum":
                    spectrum = spectra.amplitude_spectrum(signal, run.kinematics.time_step, unit=force,
                                                           periodic=run.periodic)
                    keep = spectrum.frequency > 0
                    x, y = spectrum.frequency[keep], spectrum.values[keep]
                else:
                    bands = spectra.third_octave_levels(signal, run.kinematics.time_step, unit=force)
                    keep = np.isfinite(bands.level_db)
                    x, y = bands.centre[keep], bands.level_db[keep]
                curves.append(hv.Curve((x, y), *dims, label=label))
        else:
            curves.append(hv.Curve([], *dims, label="apply a sequence to compare"))
        return hv.Overlay(curves).opts(hv.opts.Curve(logx=True, responsive=True, height=280, framewise=True,
                                                     tools=["hover"], **opts), hv.opts.Overlay(legend_position="right"))

    # ------------------------------------------------------------------ the search
    def optimise(self):
        """Start a search of the design's sequence under the form's rules (a job; its progress drawn here)."""
        if self.searching:
            return False
        try:
            rules = self.form.checked(self.design)
            objective = Objective(rules, tonal_orders(rules.n_pitches), float(self.form.modulation_weight))
        except TreadexError as exc:
            return self.state.reject(f"pitch: {exc}")
        restarts, iterations, seed = self.form.restarts, self.form.iterations, self.form.seed
        self.searching, self.best_sequence = True, ""
        self.optimise_button.disabled, self.cancel_button.disabled, self.apply_button.disabled = True, False, True
        self.bar.max, self.bar.value = restarts * iterations, 0

        def search(job):
            def progress(done, total, best):
                job.update(done / total, done=done, best=best)  # a cancel stops the search with its best so far
                return job.stopping()

            return search_sequence(rules, objective, restarts, iterations, seed, progress=progress)

        self.job = self.state.jobs.job("pitch search", search)
        self.state.jobs.start(self.job, progress=self._report, done=self._finished)
        return True

    def _report(self, job):
        self.bar.value = min(int(job.detail.get("done", 0)), self.bar.max)
        best = job.detail.get("best")
        if best is not None:  # the best of the finished restarts and of the one running
            cancelled = " (cancelled)" if job.stopping() else ""
            self.live.object = f"Best objective **{best:.4f}**{cancelled}"

    def _finished(self, job):
        self._report(job)
        self.searching = False
        self.cancel_button.disabled = True
        self._enable()
        if job.status == "failed":
            self.state.reject(f"pitch: {job.error}")
            return
        if job.status == "done":
            self.best_sequence = job.result.sequence
            self.live.object += f"<br><code>{markdown_text(self.best_sequence)}</code>"
            self.apply_button.disabled = False

    def apply(self):
        """Make the best sequence the design's; the spectra before and after are overlaid."""
        if not self.best_sequence:
            return False
        before = self.state.simulation
        if self.state.edit({"tread.pitch_sequence": self.best_sequence}):
            self.before = before
            self.apply_button.disabled = True
            return True
        return False

    def cancel(self):
        """Stop a running search (the session is ending)."""
        self.state.jobs.drop(self.job)

    def __panel__(self):
        return self._layout
