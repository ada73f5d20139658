"""Where a sweep's points run, and why: in this process, on the local engine, or on a Dask cluster.

``workers="auto"`` (the default) runs the first point in this process and times it: that
is the estimate of a point's cost. When the time that more workers would save on the
points left is no more than the local engine's start (:data:`LOCAL_START_S`), the rest
run here too; otherwise the local engine starts with one worker per core.
:func:`choose_engine` makes that choice, and says why, from the figures alone.

The local engines (:data:`LOCAL_ENGINES`):

* ``threads``: a pool of threads in this process (what Dask's threaded scheduler runs
  on). Nothing to start and nothing to send, the result cache is shared, and numpy
  releases the GIL in its array loops, but the Python of each point holds it.
* ``cluster``: a ``distributed.LocalCluster`` of single-threaded processes
  (:func:`core.cluster.local_cluster`): a scheduler and a nanny per worker, seconds to
  start.
* ``processes``: worker processes with one thread each, forked from this one (Linux),
  so they start in a fraction of a second with everything imported and the first point's
  tread, footprint and road in their cache.

Which of them is :data:`LOCAL_ENGINE` was measured on a 2-core machine (docs/performance.md).
A scheduler address (``scheduler``) or a client always uses that cluster.
"""

import math
import os
from dataclasses import dataclass

from ..errors import TreadexError

#: The local engines.
LOCAL_ENGINES = ("threads", "processes", "cluster")
#: What starting each local engine costs on two cores [s]: the CPU time it added to the 8- and 16-point sweeps of
#: tests/benchmarks/bench_sweep.py --user-clock over one process (threads none, forked processes 0.8-1.5 CPU-s over
#: two workers; the LocalCluster 12-21 CPU-s under load, and 4-5 s of wall time on an idle machine, issue 30).
START_S = {"threads": 0.0, "processes": 0.8, "cluster": 4.0}
#: The local engine ``workers`` uses: the fastest in the measurements (docs/performance.md).
LOCAL_ENGINE = "processes"
#: Its start [s].
LOCAL_START_S = START_S[LOCAL_ENGINE]
#: Why one task left runs here.
ONE_TASK = "one task left (a point, or the points of one roll): nothing to share"


@dataclass(frozen=True)
class EngineChoice:
    """Where the points run.

    Attributes
    ----------
    engine : str
        ``process`` (this process, one point after another), a local engine of
        :data:`LOCAL_ENGINES`, ``scheduler`` (a scheduler address) or ``client`` (a given client).
    workers : int
        Workers it runs on (1 for ``process``; for a scheduler, counted once connected).
    reason : str
        Why, in one sentence.
    """

    engine: str
    workers: int
    reason: str


def checked_workers(workers):
    """``workers`` as ``"auto"`` or an int ≥ 1, or TreadexError."""
    if workers is None or workers == "auto":
        return "auto"
    if isinstance(workers, bool) or not isinstance(workers, int) and not (isinstance(workers, str)
                                                                          and workers.isdigit()):
        raise TreadexError(f"workers: expected 'auto' or a whole number >= 1, got {workers!r}")
    if int(workers) < 1:
        raise TreadexError(f"workers: must be at least 1, got {workers}")
    return int(workers)


def choose_engine(points_left, point_s, workers="auto", cores=None, start_s=None, engine=None):
    """Where the points left after the first run, and why.

    Parameters
    ----------
    points_left : int
        Tasks still to run: a point, or the points of one roll (they differ only in speed).
    point_s : float or None
        What one costs [s]: the first point's time, or None when it was not timed (workers given).
    workers : "auto" or int
        "auto": one per core when that pays for its start; 1: this process; n: the local engine with n.
    cores : int, optional
        Cores of this machine (default ``os.cpu_count()``).
    start_s : float, optional
        The local engine's start [s] (default its measured one, :data:`START_S`).
    engine : str, optional
        The local engine (default :data:`LOCAL_ENGINE`).

    Returns
    -------
    EngineChoice

    Examples
    --------
    >>> choose_engine(15, 0.9, cores=2, start_s=4.0).engine
    'processes'
    >>> choose_engine(7, 0.36, cores=2, start_s=4.0).reason
    '7 points left of 0.36 s: 2 workers would save 1.3 s, no more than the 4 s their start costs'
    """
    engine = LOCAL_ENGINE if engine is None else engine
    if engine not in LOCAL_ENGINES:
        raise TreadexError(f"engine: {engine!r} is not one of {', '.join(LOCAL_ENGINES)}")
    start_s = START_S[engine] if start_s is None else float(start_s)
    workers = checked_workers(workers)
    if points_left <= 0:
        return EngineChoice("process", 1, "one point: it ran in this process")
    if workers == 1:
        return EngineChoice("process", 1, "workers 1: in this process")
    if workers != "auto":
        return EngineChoice(engine, min(workers, points_left), f"workers {workers}: the local engine ({engine})")
    n = min(cores or os.cpu_count() or 1, points_left)
    if n < 2:
        return EngineChoice("process", 1, "one core" if points_left > 1 else ONE_TASK)
    saved = points_left * point_s * (1 - 1 / n)
    figures = f"{points_left} point{'s' if points_left != 1 else ''} left of {_g(point_s)} s: {n} workers would save "
    if not saved > start_s or not math.isfinite(saved):
        return EngineChoice("process", 1, f"{figures}{_g(saved)} s, no more than the {_g(start_s)} s their start costs")
    return EngineChoice(engine, n, f"{figures}{_g(saved)} s, more than the {_g(start_s)} s their start costs")


def _g(value):
    return f"{value:.2g}"


def shares(tasks, n):
    """``tasks`` dealt into ``n`` shares of nearly equal size (every n-th: a worker's share of each kind of point).

    Examples
    --------
    >>> shares([1, 2, 3, 4, 5], 2)
    [[1, 3, 5], [2, 4]]
    """
    return [tasks[i::n] for i in range(n) if tasks[i::n]]
