"""Pitch-sequence optimisation: the tonal peak plus a weighted modulation peak, under the mould's rules.

The objective of a sequence is ``tonal_peak + w·modulation_peak``
(:mod:`core.tread.pitch_design`). The search never leaves the feasible set:

* **Exact** when the counts allow at most
  :data:`~core.tread.pitch_constraints.ENUMERATION_LIMIT` sequences (N ≤ 16 or
  so): every sequence is listed, the rules filter them, and the best is the
  global optimum.
* Otherwise a **tabu search** (Glover [1]_; for pitch sequences Chiu et al. [2]_)
  from a feasible start found by OR-Tools CP-SAT. Its moves preserve the counts:
  swap two pitches of different sizes, or take one pitch out and put it back
  elsewhere. Each iteration draws a sample of moves, keeps those whose result
  keeps the rules, evaluates them all at once, and takes the best that is not
  tabu (a position a size just left may not take that size back for a while),
  unless it beats the best found so far (aspiration). After ``patience``
  iterations without a new best it restarts from the best with a few random
  feasible moves.

Restarts (independent searches from different CP-SAT starts) run in parallel on
Dask: a ``LocalCluster`` of processes, or the scheduler given. Restart ``r`` of
seed ``s`` draws from ``numpy.random.default_rng([s, r])`` and stops after
``iterations`` iterations, so the same seed gives the same sequence; a
``time_limit`` also stops each restart after that many seconds, and then the
result depends on the machine's speed.

References
----------
.. [1] F. Glover, "Tabu search — part I", ORSA Journal on Computing 1(3),
   190-206, 1989.
.. [2] Chiu, Chou, Yang, "Optimization of tire pitch sequence by tabu search",
   2002 (tabu search over pitch arrangements for tire noise).
.. [3] Becker, Ginoux, Martin, Róka, "Tire noise optimization problem: a mixed
   integer linear programming approach", RAIRO-Operations Research 55, 2021.
"""

import time
from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError
from .pitch_constraints import (
    ENUMERATION_LIMIT,
    PitchRules,
    all_sequences,
    explain_infeasible,
    feasible_start,
    satisfied,
    sequence_count,
)
from .pitch_design import decode, modulation_spectrum, order_spectrum, tonal_orders

#: Moves drawn per tabu iteration (N = 64: 400 reached a lower peak in 8 s than 32-200 or 800).
SAMPLE = 400
#: Sequences evaluated at once when listing every sequence.
_ENUMERATION_BATCH = 50_000


@dataclass(frozen=True)
class Objective:
    """``tonal_peak + modulation_weight·modulation_peak`` of sequences under ``rules``."""

    rules: PitchRules
    orders: tuple
    modulation_weight: float = 0.0

    def parts(self, codes, modulation=True):
        """``(tonal peak, modulation peak)`` arrays of the rows of ``codes`` (zeros for the second if not
        ``modulation``)."""
        codes = np.atleast_2d(codes)
        values = self.rules.ratio_values
        tonal = order_spectrum(codes, values, self.orders).max(axis=1)
        spectrum = modulation_spectrum(codes, values) if modulation else np.zeros((len(codes), 0))
        return tonal, (spectrum.max(axis=1) if spectrum.shape[1] else np.zeros_like(tonal))

    def __call__(self, codes):
        tonal, modulation = self.parts(codes, modulation=self.modulation_weight != 0)
        return tonal + self.modulation_weight * modulation


@dataclass(frozen=True)
class SearchResult:
    """The best sequence a search found, and what it cost."""

    sequence: str
    codes: np.ndarray
    tonal_peak: float
    modulation_peak: float
    objective: float
    evaluations: int
    exact: bool
    restarts: int
    wall_s: float
    history: tuple = ()  #: (seconds, best objective) whenever a restart found a new best

    def summary(self):
        """What ``treadex pitch optimise --json`` prints."""
        return {"sequence": self.sequence, "tonal_peak": self.tonal_peak, "modulation_peak": self.modulation_peak,
                "objective": self.objective, "evaluations": self.evaluations, "exact": self.exact,
                "restarts": self.restarts, "wall_s": self.wall_s}


def _moves(rng, codes, count):
    """``count`` random count-preserving neighbours of ``codes``: swaps and re-insertions."""
    n = codes.size
    i = rng.integers(0, n, size=count)
    j = rng.integers(0, n, size=count)
    candidates = np.repeat(codes[None, :], count, axis=0)
    rows = np.arange(count)
    swap = rng.random(count) < 0.5
    a, b = candidates[rows, i], candidates[rows, j]
    candidates[rows[swap], i[swap]] = b[swap]
    candidates[rows[swap], j[swap]] = a[swap]
    for row in np.flatnonzero(~swap):  # take pitch i out, put it back at j
        candidates[row] = np.insert(np.delete(codes, i[row]), j[row], codes[i[row]])
    changed = (candidates != codes).any(axis=1)
    return candidates[changed]


def tabu_search(rules, objective, seed=0, restart=0, iterations=2000, time_limit=None, patience=100, tenure=None,
                progress=None):
    """One restart of the tabu search (module docstring); returns ``(codes, objective, evaluations, history)``.

    ``progress(iteration, best)`` is called every 50 iterations when given; it may
    return True to stop the search.
    """
    rng = np.random.default_rng([int(seed), int(restart)])
    started = time.perf_counter()
    current = feasible_start(rules, seed=int(rng.integers(0, 2**31 - 1)))
    n = current.size
    tenure = max(3, n // 12) if tenure is None else int(tenure)
    current_value = float(objective(current)[0])
    best, best_value = current.copy(), current_value
    tabu_until = np.zeros((n, len(rules.sizes)), dtype=np.int64)  # iteration until which size s may not enter j
    evaluations, stale = 1, 0
    history = [(0.0, best_value)]
    for iteration in range(1, int(iterations) + 1):
        if time_limit is not None and time.perf_counter() - started > time_limit:
            break
        if progress is not None and iteration % 50 == 0 and progress(iteration, best_value):
            break  # checked first: an iteration with no allowed move still reports
        candidates = _moves(rng, current, SAMPLE)
        candidates = candidates[satisfied(candidates, rules)]
        if len(candidates) == 0:
            continue
        values = objective(candidates)
        evaluations += len(candidates)
        entering = candidates != current
        tabu = (entering & (tabu_until[np.arange(n), candidates] > iteration)).any(axis=1)
        allowed = ~tabu | (values < best_value - 1e-15)
        if not allowed.any():
            continue
        choice = int(np.flatnonzero(allowed)[np.argmin(values[allowed])])
        left = np.flatnonzero(entering[choice])
        tabu_until[left, current[left]] = iteration + tenure  # the sizes that left these positions stay out
        current, current_value = candidates[choice], float(values[choice])
        if current_value < best_value - 1e-15:
            best, best_value, stale = current.copy(), current_value, 0
            history.append((time.perf_counter() - started, best_value))
        else:
            stale += 1
        if stale >= patience:  # restart from the best, shaken by a few feasible moves
            current, stale = best.copy(), 0
            for _ in range(max(2, n // 16)):
                kicked = _moves(rng, current, SAMPLE)
                kicked = kicked[satisfied(kicked, rules)]
                if len(kicked):
                    current = kicked[int(rng.integers(0, len(kicked)))]
            current_value = float(objective(current)[0])
            evaluations += 1
    return best, best_value, evaluations, tuple(history)


def exhaustive_search(rules, objective):
    """The global optimum over every sequence that keeps the rules: ``(codes, objective, evaluations)``.

    Ties go to the first sequence in listing order.
    """
    sequences = all_sequences(rules)
    if len(sequences) == 0:
        raise TreadexError(f"pitch rules cannot be met ({rules.describe()}): no sequence of the counts keeps them")
    best_value, best = np.inf, None
    for first in range(0, len(sequences), _ENUMERATION_BATCH):
        batch = sequences[first : first + _ENUMERATION_BATCH]
        values = objective(batch)
        index = int(np.argmin(values))
        if values[index] < best_value - 1e-15:
            best_value, best = float(values[index]), batch[index]
    return best, best_value, len(sequences)


def _restart(rules_args, orders, weight, seed, restart, iterations, time_limit):
    """One restart, as a Dask task (plain arguments travel)."""
    rules = PitchRules(**rules_args)
    objective = Objective(rules, orders, weight)
    return tabu_search(rules, objective, seed, restart, iterations, time_limit)


def _rules_args(rules):
    return {"counts": rules.counts, "ratios": rules.ratios, "max_run": rules.max_run, "min_run": rules.min_run,
            "forbid": rules.forbid}


def optimise(rules, orders=None, modulation_weight=0.0, seed=0, restarts=4, iterations=2000, time_limit=None,
             workers=None, scheduler=None, exact=None):
    """The best pitch sequence under ``rules`` (module docstring): exact when few enough, else parallel tabu search.

    Parameters
    ----------
    rules : PitchRules
        Counts, ratios and the cyclic run and neighbour rules.
    orders : tuple of int, optional
        ``(lo, hi)`` orders of the tonal peak (default ``[⌈N/2⌉, 4N]``).
    modulation_weight : float
        Weight ``w`` of the modulation peak [1/pitch] in the objective.
    seed : int
        Seed of the restarts; the same seed gives the same sequence (without ``time_limit``).
    restarts : int
        Independent tabu searches (the best is kept).
    iterations : int
        Tabu iterations per restart.
    time_limit : float, optional
        Wall time per restart [s].
    workers : int, optional
        Processes of the local Dask cluster (default: one per core; 1 runs in this process).
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``) to run the restarts on.
    exact : bool, optional
        Force (True) or refuse (False) listing every sequence; default: list them when at most
        :data:`~core.tread.pitch_constraints.ENUMERATION_LIMIT`.

    Returns
    -------
    SearchResult
    """
    started = time.perf_counter()
    lo_hi = tonal_orders(rules.n_pitches, orders)
    weight = float(modulation_weight)
    if not np.isfinite(weight) or weight < 0:
        raise TreadexError(f"modulation-weight: must be a finite number >= 0, got {modulation_weight!r}")
    objective = Objective(rules, lo_hi, weight)
    reason = explain_infeasible(rules)
    if reason is not None:
        raise TreadexError(f"pitch rules cannot be met ({rules.describe()}): {reason}")
    if exact is None:
        exact = sequence_count(rules) <= ENUMERATION_LIMIT
    if exact:
        codes, value, evaluations = exhaustive_search(rules, objective)
        history, used = ((time.perf_counter() - started, value),), 0
    else:
        restarts = int(restarts)
        if restarts < 1:
            raise TreadexError(f"restarts: must be at least 1, got {restarts}")
        args = (_rules_args(rules), lo_hi, weight, int(seed))
        outcomes = _run_restarts(args, restarts, int(iterations), time_limit, workers, scheduler)
        best = min(range(restarts), key=lambda r: (outcomes[r][1], r))
        codes, value = outcomes[best][0], outcomes[best][1]
        evaluations = sum(o[2] for o in outcomes)
        history, used = outcomes[best][3], restarts
    tonal, modulation = objective.parts(np.atleast_2d(codes))
    return SearchResult(sequence=decode(codes, rules.sizes), codes=np.asarray(codes), tonal_peak=float(tonal[0]),
                        modulation_peak=float(modulation[0]), objective=float(value), evaluations=int(evaluations),
                        exact=bool(exact), restarts=used, wall_s=time.perf_counter() - started, history=history)


def _run_restarts(args, restarts, iterations, time_limit, workers, scheduler):
    tasks = [(*args, r, iterations, time_limit) for r in range(restarts)]
    if scheduler is None and (workers == 1 or restarts == 1):
        return [_restart(*task) for task in tasks]
    from distributed import Client

    from ..cluster import local_cluster

    if scheduler is not None:
        with Client(scheduler, timeout=30) as client:
            return client.gather(client.map(_restart, *zip(*tasks), pure=False))
    import os

    n_workers = min(restarts, int(workers) if workers else (os.cpu_count() or 1))
    with local_cluster(n_workers) as cluster, Client(cluster) as client:
        return client.gather(client.map(_restart, *zip(*tasks), pure=False))
