"""A design's pitch sequence: its rules, a search under them, a new sequence applied, and the excitation compared.

The analysis and the search are in :mod:`core.tread.pitch_design` and
:mod:`core.tread.pitch_search`; this module ties them to a
:class:`~core.design.Design`: the sequence it lays out, the ratios of its
letters, a search with progress and a stop (:func:`search_sequence`, what the app
runs), the same design with another sequence, and the figures of the rolled
excitation of both (:class:`PitchComparison`, the value of the ``pitch comparison``
stage of :mod:`core.simulation`: :meth:`core.simulation.Simulation.pitch_comparison`).
"""

from dataclasses import dataclass

import numpy as np

from .design import Design
from .errors import TreadexError
from .tread.pitch_constraints import ENUMERATION_LIMIT, PitchRules, sequence_count
from .tread.pitch_design import decode
from .tread.pitch_search import exhaustive_search, tabu_search


def design_sequence(design):
    """The pitch sequence a design lays out (letters), resolved as the simulation lays it out."""
    if not isinstance(design, Design):
        raise TreadexError(f"design: expected a Design, got {type(design).__name__}")
    tread = design.tread.resolved()
    sequence = (tread.pitch_sequence or "").strip()
    if not sequence:
        raise TreadexError(f"tread {design.tread.name or ''!s}: lays out no pitch sequence (its image is repeated); "
                           "give tread.pitch_sequence first")
    return sequence


def rules_of(design, max_run=None, min_run=1, forbid=()):
    """:class:`PitchRules` with the counts of the design's own sequence and the ratios it lays its letters out at."""
    sequence = design_sequence(design)
    counts = {letter: sequence.count(letter) for letter in sorted(set(sequence))}
    return PitchRules(counts=counts, max_run=max_run, min_run=min_run, forbid=forbid)  # its default: PITCH_RATIOS


def apply_sequence(design, sequence):
    """The design with ``sequence`` as its tread's pitch sequence (checked as any design change).

    The new sequence must keep the letter counts of the old one: the band's
    circumference, and so the rolling kinematics, stay the same.
    """
    old = design_sequence(design)
    new = str(sequence).strip().upper()
    if sorted(new) != sorted(old):
        counts = {letter: new.count(letter) for letter in sorted(set(new) | set(old))}
        wanted = {letter: old.count(letter) for letter in sorted(set(new) | set(old))}
        raise TreadexError(f"pitch_sequence: counts {counts} differ from the design's {wanted}")
    return design.replace("tread.pitch_sequence", new)


@dataclass(frozen=True)
class PitchComparison:
    """The excitation of a design before and after a new pitch sequence."""

    before: object  #: Simulation
    after: object  #: Simulation
    analysis_before: object  #: PitchAnalysis
    analysis_after: object

    def summary(self, zone="leading"):
        """Figures of both: the order-spectrum tonal peak, and the rolled zone force's strongest line over the same
        orders (its order, frequency [Hz] and amplitude [N]) and pitch tone."""
        out = {}
        for name, simulation, analysis in (("before", self.before, self.analysis_before),
                                           ("after", self.after, self.analysis_after)):
            order, frequency, amplitude = rolled_peak(simulation.run, analysis.orders, zone)
            tone = simulation.run.pitch_tone(zone)
            out[name] = {"sequence": analysis.sequence, "tonal_peak": analysis.tonal_peak,
                         "tonal_peak_order": analysis.tonal_peak_order, "rolled_peak_order": order,
                         "rolled_peak_hz": frequency, "rolled_peak_n": amplitude,
                         "pitch_tone_hz": tone.frequency, "pitch_tone_n": tone.amplitude}
        return out

    @property
    def notes(self):
        """The runs' notes to the engineer (each once)."""
        return list(dict.fromkeys([*self.before.notes, *self.after.notes]))


def rolled_peak(run, orders, zone="leading"):
    """The strongest spectral line of a run's zone force between two orders: ``(order, frequency [Hz], amplitude [N])``.

    The order of a line is its frequency over the rotation frequency; a run of one
    revolution has one line per order.
    """
    spectrum = run.spectrum(zone, window="boxcar")
    line_orders = spectrum.frequency / run.kinematics.rotation_frequency
    inside = (line_orders >= orders[0] - 1e-9) & (line_orders <= orders[1] + 1e-9)
    if not inside.any():
        return None, None, None
    index = np.flatnonzero(inside)[int(np.argmax(spectrum.values[inside]))]
    return float(line_orders[index]), float(spectrum.frequency[index]), float(spectrum.values[index])


@dataclass(frozen=True)
class SearchOutcome:
    """The best sequence a search found under its rules."""

    sequence: str  #: letters
    objective: float  #: its objective value
    exact: bool  #: every sequence was tried (the global optimum)
    stopped: bool  #: stopped early (the best of what it ran)


def search_sequence(rules, objective, restarts, iterations, seed, progress=None):
    """The best sequence under ``rules``: every one when few enough, else ``restarts`` tabu searches.

    Parameters
    ----------
    rules : PitchRules
    objective : core.tread.pitch_search.Objective
    restarts, iterations : int
        Tabu searches and the iterations of each.
    seed : int
        The same seed gives the same sequence (as :func:`core.tread.pitch_search.optimise`'s restarts).
    progress : callable, optional
        ``progress(done, total, best)`` every 50 iterations and after each restart
        (``done`` of ``total`` iterations, ``best`` the lowest objective seen); a true
        return stops the search at once, with the best of what it ran.

    Returns
    -------
    SearchOutcome
    """
    total = restarts * iterations
    report = progress or (lambda done, total, best: False)
    if sequence_count(rules) <= ENUMERATION_LIMIT:
        codes, value, _ = exhaustive_search(rules, objective)
        report(total, total, value)
        return SearchOutcome(decode(codes, rules.sizes), value, exact=True, stopped=False)
    best, best_codes, stopped, live = None, None, False, [None]
    for restart in range(restarts):
        def step(iteration, value, restart=restart):
            live[0] = value if live[0] is None else min(live[0], value)
            return bool(report(restart * iterations + iteration, total, live[0]))

        codes, value, _, _ = tabu_search(rules, objective, seed, restart, iterations, progress=step)
        if best is None or value < best - 1e-15:
            best, best_codes = value, codes
        live[0] = best if live[0] is None else min(live[0], best)
        stopped = bool(report((restart + 1) * iterations, total, live[0]))
        if stopped:
            break
    return SearchOutcome(decode(best_codes, rules.sizes), best, exact=False, stopped=stopped)
