"""Audio players: the design's excitation as sound, made on request (a button) as a job of the session's runner.

Each player renders its sounds through :func:`core.sound.render_files`, the command
line's path (so the sounds of a pair share one gain, the loudest peaking at -1 dBFS), in a
job of the session's runner, with a progress bar, and shows them in Panel's ``Audio``
panes as WAV files with their gain in the LIST/INFO chunk. Nothing is rendered on an
edit: a player is made when its button is pressed. A bad request (or a belt that cannot
be solved) is a notification, and the sounds already made stay.

The players of the tabs: :func:`spectra_players` (this design from the chosen source, and
its pass-by with the L_A(t) plot), :func:`pitch_player` (before and after an applied
sequence) and :func:`compare_player` (the baseline A and the design B).
"""

import holoviews as hv
import numpy as np
import panel as pn
import param
from panel.viewable import Viewer

from core.errors import TreadexError

#: The players' sampling rate [Hz].
RATE = 44100
#: The sources a player offers (:data:`core.sound.SOURCES`).
SOURCES = ["leading", "trailing", "velocity", "radiated"]


class SoundPlayer(Viewer):
    """A button that renders one or more sounds at one gain as a job, its progress bar and the ``Audio`` panes.

    Parameters
    ----------
    state : dashboard.state.AppState
        Its ``jobs`` run the rendering; its ``reject`` says what went wrong.
    designs : callable
        ``designs()`` → the designs to hear, or a str saying why there are none yet.
    labels : sequence of str
        One label per sound ("this design"; "before", "after"; "A", "B").
    kind : str
        Names the player's CSS classes (``w-listen-<kind>-…``).
    passing : bool
        Move the radiated pressure past an ISO 362-1 microphone and draw L_A(t).
    """

    source = param.Selector(default="leading", objects=SOURCES, label="Source",
                            doc="A zone force, the belt's radial velocity at the patch centre, or the radiated-power "
                                "proxy's pressure at 1 m.")
    seconds = param.Number(default=5.0, bounds=(0.5, 60.0), step=0.5, label="Seconds", doc="Length of each sound.")
    a_weighting = param.Boolean(default=False, label="A-weighting", doc="A-weight every line (IEC 61672-1).")
    rendering = param.Boolean(default=False, precedence=-1, doc="A rendering job is running.")

    def __init__(self, state, designs, labels, kind, passing=False, **params):
        super().__init__(**params)
        self.state, self._designs, self.labels, self.kind, self.passing = state, designs, tuple(labels), kind, passing
        if passing:
            self.source = "radiated"
        self.job = None
        self.result = None  # the last rendering (core.sound.RenderedSounds)
        self.button = pn.widgets.Button(label="Listen", color="primary", css_classes=[f"w-listen-{kind}-button"])
        self.button.on_click(lambda event: self.render())
        self.bar = pn.indicators.Progress(value=0, max=100, sizing_mode="stretch_width", visible=False,
                                          css_classes=[f"w-listen-{kind}-progress"])
        self.status = pn.pane.Markdown("", sizing_mode="stretch_width", css_classes=[f"w-listen-{kind}-status"])
        self.audio = {label: pn.pane.Audio(None, name=label, sizing_mode="stretch_width",
                                           css_classes=[f"w-listen-{kind}-audio"]) for label in self.labels}
        self.level = pn.pane.HoloViews(None, sizing_mode="stretch_width", visible=passing, linked_axes=False)
        controls = [] if passing else [pn.widgets.Select.from_param(self.param.source, width=130)]
        controls += [pn.widgets.FloatInput.from_param(self.param.seconds, width=100),
                     pn.widgets.Checkbox.from_param(self.param.a_weighting, width=110, align="end"),
                     self.button]
        players = [pn.Column(f"**{label}**", self.audio[label], sizing_mode="stretch_width") for label in self.labels]
        self._layout = pn.Column(pn.FlexBox(*controls, align_items="end", sizing_mode="stretch_width"), self.bar,
                                 self.status, pn.Row(*players, sizing_mode="stretch_width"), self.level,
                                 sizing_mode="stretch_width", css_classes=[f"w-listen-{kind}"])

    def request(self):
        """The :class:`core.sound.ListeningRequest` of the player's settings (checked)."""
        from core.sound import ListeningRequest

        return ListeningRequest(source=self.source, seconds=self.seconds, rate=RATE, a_weighting=self.a_weighting)

    def render(self):
        """Render the sounds as a job; False (and a notification) when there is nothing to render."""
        if self.rendering:
            return False
        designs = self._designs()
        if isinstance(designs, str):
            self.status.object = designs
            return False
        try:
            request = self.request()
        except TreadexError as exc:
            return self.state.reject(f"listen: {exc}")
        passing = self.passing

        def compute(job):
            from core.sound import PassBySettings, render_files

            return render_files(designs, request, [f"treadex: {label}" for label in self.labels],
                                PassBySettings() if passing else None, progress=job.report)

        self.rendering, self.button.disabled = True, True
        self.bar.value, self.bar.visible = 0, True
        self.status.object = "Rendering…"
        self.job = self.state.jobs.job(f"sound ({self.kind})", compute)
        self.state.jobs.start(self.job, progress=self._progress, done=self._done)
        return True

    def _progress(self, job):
        self.bar.value = int(round(100 * job.progress))
        if job.message:
            self.status.object = f"Rendering: {job.message}"

    def _done(self, job):
        self.rendering, self.button.disabled, self.bar.visible = False, False, False
        if job.status != "done":
            self.status.object = "No new sound: the last one made is kept." if self.result else ""
            if job.error is not None:
                self.state.reject(job.error)
            return
        self.result = result = job.result
        for label, data in zip(self.labels, result.files):
            self.audio[label].object = data
        sound = result.sounds[0]
        text = (f"{result.gain:.4g} {sound.unit} per full scale, shared; pitch tone "
                f"{sound.pitch_tone:.5g} Hz; {sound.seconds:g} s at {sound.rate} Hz")
        if result.passes:
            passing = result.passes[0]
            text += (f"; pass-by at {passing.speed * 3.6:.4g} km/h, {passing.distance:g} m: L_A,max "
                     f"{passing.la_max:.1f} dB at {passing.closest_approach:.2f} s")
            self.level.object = level_plot(result.passes, self.labels)
        self.status.object = text

    def cancel(self):
        """Stop a rendering (the session is ending)."""
        self.state.jobs.drop(self.job)

    def __panel__(self):
        return self._layout


def level_plot(passes, labels):
    """L_A(t) of the pass-bys [dB], one curve each, thinned to 50 points a second (the fast level is smooth)."""
    curves = []
    for passing, label in zip(passes, labels):
        step = max(1, passing.rate // 50)
        finite = np.isfinite(passing.la[::step])
        curves.append(hv.Curve((passing.time[::step][finite], passing.la[::step][finite]), "time [s]", "L_A [dB]",
                               label=label))
    return hv.Overlay(curves).opts(hv.opts.Curve(responsive=True, height=240, tools=["hover"]),
                                   hv.opts.Overlay(title="Pass-by: L_A(t), fast, ISO 362-1 microphone",
                                                   legend_position="right"))


class SpectraListening(Viewer):
    """The Spectra tab's players in a card: this design from the chosen source (:attr:`this`), and its pass-by
    with L_A(t) (:attr:`passing`)."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.this = SoundPlayer(state, lambda: [state.design], ["this design"], "spectra")
        self.passing = SoundPlayer(state, lambda: [state.design], ["pass-by"], "passby", passing=True)
        self._layout = pn.Card(self.this, self.passing, title="Listen", sizing_mode="stretch_width")

    def __panel__(self):
        return self._layout


def spectra_players(state):
    """The Spectra tab's players (:class:`SpectraListening`)."""
    return SpectraListening(state)


def pitch_player(view):
    """The Pitches tab's player: the design before and after the sequence applied, at one gain."""
    def designs():
        if view.before is None:
            return "Apply an optimised sequence to hear the design before and after it."
        return [view.before.design, view.state.design]

    return SoundPlayer(view.state, designs, ["before", "after"], "pitch")


def compare_player(state):
    """The Compare part's player: the baseline A and the design in force B, at one gain."""
    def designs():
        if state.baseline is None:
            return "Pin a baseline to hear A and B."
        return [state.baseline, state.design]

    return SoundPlayer(state, designs, ["A", "B"], "compare")
