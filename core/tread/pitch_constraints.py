"""The mould's rules for a pitch sequence, checked on many sequences at once, and feasible sequences found.

The rules are cyclic (the tread is a ring): exact counts per pitch size, the
longest run of equal pitches, the shortest run, and pairs of sizes that may not
be neighbours (in either order). :func:`explain_infeasible` gives the counting
reason when no sequence can satisfy them; :func:`feasible_start` asks OR-Tools
CP-SAT for one sequence that does; :func:`all_sequences` lists every sequence
of the counts when there are few enough to try them all.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import TreadexError, describe
from .pitch import MAX_PITCHES
from .pitch_design import ratio_vector, sizes_of

#: Most sequences :func:`all_sequences` lists (about 0.3 GB of codes at N = 16).
ENUMERATION_LIMIT = 2_500_000


@dataclass(frozen=True)
class PitchRules:
    """Counts per size and the cyclic run and neighbour rules of a pitch sequence.

    Parameters
    ----------
    counts : dict
        Pitches of each size, e.g. ``{"S": 16, "M": 32, "L": 16}``.
    ratios : dict, optional
        Length ratio of each size [-]; default S 0.8, M 1.0, L 1.2 for those letters.
    max_run : int, optional
        Longest run of equal pitches (none if None).
    min_run : int
        Shortest run of equal pitches (1: no rule).
    forbid : tuple of str
        Pairs of sizes that may not be neighbours, e.g. ``("SL",)``.
    """

    counts: dict
    ratios: dict = None
    max_run: int = None
    min_run: int = 1
    forbid: tuple = field(default=())

    def __post_init__(self):
        if not isinstance(self.counts, dict) or not self.counts:
            raise TreadexError(f"counts: expected sizes and counts like S=16,M=32,L=16, got {describe(self.counts)}")
        counts = {}
        for size, count in self.counts.items():
            letter = str(size).upper()
            if len(letter) != 1 or not letter.isalpha():
                raise TreadexError(f"counts: a pitch size is one letter, got {size!r}")
            if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or count < 0:
                raise TreadexError(f"counts: {letter} must be a whole number >= 0, got {count!r}")
            counts[letter] = int(count)
        n = sum(counts.values())
        if not 2 <= n <= MAX_PITCHES:
            raise TreadexError(f"counts: need 2 to {MAX_PITCHES} pitches in all, got {n}")
        ratios = self.ratios
        if ratios is None:
            from .pitch import PITCH_RATIOS

            ratios = {s: PITCH_RATIOS[s] for s in counts if s in PITCH_RATIOS}
        ratios = {str(k).upper(): v for k, v in ratios.items()}
        sizes = sizes_of({s: ratios.get(s, 0) for s in counts}) if set(counts) <= set(ratios) else None
        if sizes is None:
            missing = "".join(sorted(set(counts) - set(ratios)))
            raise TreadexError(f"ratios: no length ratio for pitch size(s) {missing}; give --ratios {missing[0]}=…")
        values = ratio_vector(sizes, ratios)
        for name in ("max_run", "min_run"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, np.integer))
                                      or not 1 <= value <= n):
                raise TreadexError(f"{name.replace('_', '-')}: must be a whole number in 1..{n}, got {value!r}")
        if self.max_run is not None and self.max_run < self.min_run:
            raise TreadexError(f"max-run: {self.max_run} is below min-run {self.min_run}")
        pairs = []
        for pair in self.forbid:
            letters = str(pair).upper()
            if len(letters) != 2 or not set(letters) <= set(counts):
                raise TreadexError(f"forbid: a pair of two of the sizes {''.join(sizes)}, like SL, got {pair!r}")
            pairs.append(letters)
        object.__setattr__(self, "counts", {s: counts[s] for s in sizes})
        object.__setattr__(self, "ratios", {s: float(v) for s, v in zip(sizes, values)})
        object.__setattr__(self, "forbid", tuple(sorted(set(pairs))))
        object.__setattr__(self, "min_run", int(self.min_run))
        if self.max_run is not None:
            object.__setattr__(self, "max_run", int(self.max_run))

    @property
    def sizes(self):
        """Pitch sizes in ascending order of ratio."""
        return "".join(self.counts)

    @property
    def n_pitches(self):
        return sum(self.counts.values())

    @property
    def ratio_values(self):
        return np.array(list(self.ratios.values()))

    @property
    def count_vector(self):
        return np.array(list(self.counts.values()))

    def forbidden_matrix(self):
        """``F[a, b]``: size ``a`` may not be followed by size ``b`` (symmetric)."""
        index = {s: i for i, s in enumerate(self.sizes)}
        table = np.zeros((len(index), len(index)), dtype=bool)
        for a, b in self.forbid:
            table[index[a], index[b]] = table[index[b], index[a]] = True
        return table

    def describe(self):
        """The rules in the CLI's words: ``S=16,M=32,L=16, max run 4, forbid SL``."""
        parts = [",".join(f"{s}={c}" for s, c in self.counts.items())]
        if self.max_run is not None:
            parts.append(f"max run {self.max_run}")
        if self.min_run > 1:
            parts.append(f"min run {self.min_run}")
        if self.forbid:
            parts.append("forbid " + ",".join(self.forbid))
        return ", ".join(parts)


def satisfied(codes, rules):
    """Whether each sequence (rows of size codes) keeps the rules: counts, runs and neighbours, cyclically.

    Returns
    -------
    numpy.ndarray of bool, shape (n_sequences,)
    """
    codes = np.atleast_2d(np.asarray(codes))
    n = codes.shape[1]
    ok = np.ones(codes.shape[0], dtype=bool)
    if n != rules.n_pitches:
        return ~ok
    for size, count in enumerate(rules.count_vector):
        ok &= (codes == size).sum(axis=1) == count
    following = np.roll(codes, -1, axis=1)
    if rules.forbid:
        ok &= ~rules.forbidden_matrix()[codes, following].any(axis=1)
    same = codes == following  # pitch k equals pitch k+1
    if rules.max_run is not None and rules.max_run < n:
        longer = same.copy()  # a run longer than max_run has max_run equal neighbours in a row
        for shift in range(1, rules.max_run):
            longer &= np.roll(same, -shift, axis=1)
        ok &= ~longer.any(axis=1)
    if rules.min_run > 1:
        starts = codes != np.roll(codes, 1, axis=1)  # a run starts where the pitch differs from the one before
        close = np.zeros_like(starts)
        for shift in range(1, rules.min_run):
            close |= starts & np.roll(starts, -shift, axis=1)
        ok &= ~close.any(axis=1)
    return ok


def explain_infeasible(rules):
    """The counting reason no sequence keeps ``rules``, or None when none is found (CP-SAT then decides).

    Examples
    --------
    >>> rules = PitchRules({"S": 20, "M": 2, "L": 2}, max_run=2, forbid=("SL",))
    >>> explain_infeasible(rules)  # doctest: +NORMALIZE_WHITESPACE
    'S: 20 pitches in runs of at most 2 need at least 10 pitches between the runs that may neighbour S (M),
    but there are 2'
    """
    n = rules.n_pitches
    forbidden = rules.forbidden_matrix()
    counts = rules.count_vector
    sizes = rules.sizes
    present = [i for i, c in enumerate(counts) if c]
    for i in present:
        count = counts[i]
        if count == n:
            if rules.max_run is not None and rules.max_run < n:
                return f"{sizes[i]}: all {n} pitches are {sizes[i]}, one run longer than max run {rules.max_run}"
            continue
        if forbidden[i, i]:
            return f"forbid {sizes[i]}{sizes[i]}: {count} pitches of {sizes[i]} would have to be apart from each other"
        runs_needed = math.ceil(count / rules.max_run) if rules.max_run is not None else 1
        allowed = [j for j in present if j != i and not forbidden[i, j]]
        neighbours = int(sum(counts[j] for j in allowed))
        if neighbours < runs_needed:
            names = "".join(sizes[j] for j in allowed) or "none"
            return (f"{sizes[i]}: {count} pitches in runs of at most {rules.max_run} need at least {runs_needed} "
                    f"pitches between the runs that may neighbour {sizes[i]} ({names}), but there are {neighbours}")
        if rules.min_run > 1:
            most_runs = count // rules.min_run
            if most_runs == 0:
                return f"{sizes[i]}: {count} pitches cannot make one run of min run {rules.min_run}"
            if runs_needed > most_runs:
                return (f"{sizes[i]}: {count} pitches need at least {runs_needed} runs of at most {rules.max_run}, "
                        f"but runs of at least {rules.min_run} allow only {most_runs}")
    return None


def _cp_model(rules):
    from ortools.sat.python import cp_model

    n, sizes = rules.n_pitches, rules.sizes
    k = len(sizes)
    model = cp_model.CpModel()
    x = [[model.new_bool_var(f"x{j}_{s}") for s in range(k)] for j in range(n)]
    for j in range(n):
        model.add_exactly_one(x[j])
    for s, count in enumerate(rules.count_vector):
        model.add(sum(x[j][s] for j in range(n)) == int(count))
    forbidden = rules.forbidden_matrix()
    for j in range(n):
        nxt = (j + 1) % n
        for a in range(k):
            for b in range(k):
                if forbidden[a, b]:
                    model.add_bool_or([x[j][a].Not(), x[nxt][b].Not()])
    if rules.max_run is not None and rules.max_run < n:
        window = rules.max_run + 1
        for j in range(n):
            for s in range(k):
                model.add(sum(x[(j + t) % n][s] for t in range(window)) <= rules.max_run)
    if rules.min_run > 1:
        for j in range(n):
            previous = (j - 1) % n
            for s in range(k):  # a run of s starting at j goes on for min_run pitches
                for t in range(1, rules.min_run):
                    model.add_implication(x[j][s], x[(j + t) % n][s]).only_enforce_if(x[previous][s].Not())
    return model, x


def feasible_start(rules, seed=0, time_limit=30.0):
    """One sequence (size codes) that keeps ``rules``, found by OR-Tools CP-SAT from a random hint of ``seed``.

    The hint (a random arrangement of the counts) spreads the starts of different
    seeds over the feasible set; CP-SAT stops at its first solution, and one search
    worker makes that solution the same for a seed on any machine (``time_limit``
    only guards against a search that would not end).

    Raises
    ------
    TreadexError
        If no sequence keeps the rules (with the counting reason when there is one).
    """
    reason = explain_infeasible(rules)
    if reason is not None:
        raise TreadexError(f"pitch rules cannot be met ({rules.describe()}): {reason}")
    from ortools.sat.python import cp_model

    model, x = _cp_model(rules)
    rng = np.random.default_rng([int(seed), 7])
    hint = rng.permutation(np.repeat(np.arange(len(rules.sizes)), rules.count_vector))
    for j, size in enumerate(hint):
        for s in range(len(rules.sizes)):
            model.add_hint(x[j][s], int(size == s))
    solver = cp_model.CpSolver()
    solver.parameters.num_search_workers = 1
    solver.parameters.random_seed = int(seed) % 2**31
    solver.parameters.max_time_in_seconds = float(time_limit)
    solver.parameters.stop_after_first_solution = True
    status = solver.solve(model)
    if status == cp_model.INFEASIBLE:
        raise TreadexError(f"pitch rules cannot be met ({rules.describe()}): CP-SAT proved that no sequence keeps them")
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        raise TreadexError(f"pitch rules ({rules.describe()}): no sequence found within {time_limit:g} s")
    return np.array([int(np.argmax([solver.value(v) for v in row])) for row in x], dtype=np.int64)


def sequence_count(rules):
    """How many sequences the counts allow (the multinomial coefficient), before the run and neighbour rules."""
    n, total = rules.n_pitches, 1
    for count in rules.count_vector:
        total *= math.comb(n, int(count))
        n -= int(count)
    return total


def all_sequences(rules):
    """Every sequence of ``rules``' counts that keeps its rules, as rows of size codes (at most
    :data:`ENUMERATION_LIMIT`).

    Built size by size: the positions of each size among the slots still free,
    for every partial sequence at once.
    """
    total = sequence_count(rules)
    if total > ENUMERATION_LIMIT:
        raise TreadexError(f"pitch rules ({rules.describe()}): {total:,} sequences are too many to list "
                           f"(at most {ENUMERATION_LIMIT:,})")
    from itertools import combinations

    n = rules.n_pitches
    partial = np.full((1, n), -1, dtype=np.int8)
    free = n
    for size, count in enumerate(rules.count_vector[:-1]):
        combos = list(combinations(range(free), int(count)))
        choices = np.array(combos, dtype=np.int64).reshape(len(combos), int(count))
        slots = np.argsort(partial == -1, axis=1, kind="stable")[:, n - free :]  # free positions, in order
        grown = np.repeat(partial, len(choices), axis=0)
        rows = np.repeat(np.arange(len(partial)), len(choices))
        picked = slots[rows[:, None], np.tile(choices, (len(partial), 1))]
        np.put_along_axis(grown, picked, size, axis=1)
        partial, free = grown, free - int(count)
    partial[partial == -1] = len(rules.count_vector) - 1
    codes = partial.astype(np.int64)
    return codes[satisfied(codes, rules)]


def random_feasible(rules, count, seed=0, burn_in=300, spacing=30, chains=1000):
    """``count`` random sequences that keep ``rules``: parallel random walks of feasible swaps from CP-SAT starts.

    Each of ``chains`` walks starts at a feasible sequence and swaps two random
    pitches whenever the swap keeps the rules; after ``burn_in`` steps a sample
    of all chains is taken every ``spacing`` steps. A baseline to judge a search
    by (``tests/benchmarks/bench_pitch.py``), not a uniform sample.
    """
    rng = np.random.default_rng([int(seed), 11])
    starts = [feasible_start(rules, seed=int(rng.integers(0, 2**31 - 1))) for _ in range(4)]
    state = np.array([starts[i % len(starts)] for i in range(chains)])
    rows = np.arange(chains)
    taken, step = [], 0
    while sum(len(t) for t in taken) < count:
        i = rng.integers(0, rules.n_pitches, size=chains)
        j = rng.integers(0, rules.n_pitches, size=chains)
        proposal = state.copy()
        proposal[rows, i], proposal[rows, j] = state[rows, j], state[rows, i]
        keep = satisfied(proposal, rules)
        state[keep] = proposal[keep]
        step += 1
        if step >= burn_in and (step - burn_in) % spacing == 0:
            taken.append(state.copy())
    return np.concatenate(taken)[:count]
