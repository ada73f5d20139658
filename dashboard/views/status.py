"""The status line above the tabs: what the run gives, and machine-readable data attributes.

Browser tests and ``tests/benchmarks/bench_dashboard.py`` read the attributes:
``data-revision``, ``data-peak`` and ``data-pitch-hz`` [Hz] (empty when there is
no such line), ``data-t-mean``, ``data-regions``, ``data-units``, ``data-error`` and
``data-window`` (the window of the figures: "boxcar" for the exact lines of whole revolutions).
"""

from .. import units as du
from ..literal import html_text


def _attributes(**values):
    return " ".join(f'data-{name.replace("_", "-")}="{html_text(str(value))}"' for name, value in values.items())


def _analysis(run):
    """How the status line's figures were analysed, in a few words (:attr:`RollingRun.spectrum_note` in full)."""
    if run.periodic:
        plural = "" if run.revolutions == 1 else "s"
        return f"exact lines ({run.revolutions:g} whole revolution{plural})"
    return f"{run.spectrum_window} window ({run.revolutions:.3g} revolutions)"


def status_html(state):
    """The status line of a state: the dominant leading-zone peak and the pitch tone, or why there is none.

    It says how the figures were analysed: "exact lines" for a run of whole revolutions,
    else the window (Hann) that a partial revolution takes.

    A force that does not change over the run (a slick on a smooth road) has an
    all-zero spectrum: no peak and no pitch level are given, only the reason.
    """
    simulation = state.simulation
    if simulation is None:
        return '<span class="treadex-status" data-revision="0">computing…</span>'
    run, tread = simulation.run, simulation.tread
    units = state.units
    peak = run.dominant_peak("leading")
    regions = 0 if tread.regions is None else len(tread.regions)
    parts = [f"run {state.revision}: {tread.pattern.name or 'tread'}", f"T mean {tread.pattern.t_mean:.4f}",
             f"{run.kinematics.steps} steps", _analysis(run)]
    data_peak = data_pitch = ""
    if peak.frequency is None:
        parts.append(f"no leading-zone peak: {peak.reason}")
    else:
        data_peak = f"{peak.frequency:.6g}"
        parts.append(f"leading-zone peak {peak.frequency:.1f} Hz")
        tone = run.pitch_tone("leading")
        if tone.frequency is None:
            parts.append(f"no pitch tone: {tone.reason}")
        else:
            data_pitch = f"{tone.frequency:.6g}"
            level = du.from_si(units, "force", tone.amplitude)
            parts.append(f"pitch tone {tone.frequency:.1f} Hz at {level:.3g} {du.label(units, 'force')}")
    attributes = _attributes(revision=state.revision, peak=data_peak, pitch_hz=data_pitch,
                             t_mean=f"{tread.pattern.t_mean:.8g}", regions=regions, units=units,
                             error=state.last_error, window=run.spectrum_window)
    return f'<span class="treadex-status" {attributes}>{html_text(" · ".join(parts))}</span>'
