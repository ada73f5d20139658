"""Running a sweep: every point through :func:`core.simulation.simulate`, in this process or on Dask.

Where the points run is :mod:`core.sweep.engine`'s choice: in this process, on the
local engine (measured fastest on this machine kind), or on the cluster of a scheduler
address (``tcp://host:8786``, ``dask.distributed``). What travels to a worker process:

- the base design as project JSON *without* its files' bytes (names and SHA-256
  only), and each point's changes as ``{path: SI value}``;
- the files' bytes (an uploaded tread image, a pressure map, a road file),
  scattered once to every worker and put back into the design there;
- the tread and footprint the first point analysed (their cache entries,
  :func:`stage_seeds`), so that no worker analyses the tread again.

A local worker gets its share of the points as one task; forked processes start with
this process's cache, so they need nothing scattered.

Points that differ only in the speed form one task: the method is quasi-static,
so the roll does not depend on the speed, and :func:`~core.simulation.simulate`
re-times the cached roll (``RollingRun.at_speed``). A pure speed sweep is one roll.

Results stream back as tasks finish; a point that fails records why in the
``status`` variable and the sweep goes on. With an output file the dataset is
written whole every ``checkpoint_s`` seconds and at the end, so ``resume=True``
continues a stopped sweep from what the file holds.
"""

import math
import time

from ..cache import RESULTS
from ..cluster import local_cluster
from ..design import Design
from ..errors import TreadexError
from ..simulation import simulate
from .dataset import NOT_RUN, OK, build_dataset, check_out_path, finished_points, read_dataset, write_dataset
from .engine import EngineChoice, checked_workers, choose_engine, shares
from .metrics import band_centres, checked_metrics, frequency_axis, point_metrics
from .plan import make_plan, point_design, roll_group

#: Lines of the common frequency axis of kept spectra when no step is given.
SPECTRUM_LINES = 500
#: How long to try to reach a scheduler address [s].
CONNECT_TIMEOUT_S = 30.0
#: Stages whose first-point values travel to the workers (:func:`stage_seeds`).
SEEDED_STAGES = ("tread", "footprint")


def sweep_options(base, metrics=None, zone="leading", bands=True, spectra=False, frequency_step=None):
    """What each point keeps: the scalar metrics, the zone, the band centres and the frequency axis."""
    metrics = checked_metrics(metrics)
    if not metrics:
        raise TreadexError("metrics: give at least one metric")
    upper = base.analysis.top_frequency
    frequencies = None
    if spectra:
        step = upper / SPECTRUM_LINES if frequency_step is None else frequency_step
        if not (isinstance(step, (int, float)) and math.isfinite(step) and 0 < step <= upper / 2):
            raise TreadexError(f"frequency-step: must lie in (0, {upper / 2:g}] Hz, got {frequency_step!r}")
        frequencies = frequency_axis(upper, float(step))
    return {"metrics": metrics, "zone": str(zone), "centres": band_centres(upper) if bands else None,
            "frequencies": frequencies}


def light_design(design):
    """The design's JSON without file bytes, and the files ``{sha256: bytes}`` (what travels once)."""
    files = {}
    for section in (design.tread, design.footprint, design.road):
        for name in ("image", "saved", "map", "file"):
            embedded = getattr(section, name, None)
            if embedded is not None:
                files[embedded.sha256] = embedded.data
    body = design.to_dict(embed=False)
    return body, files


def design_from_light(body, files):
    """:func:`light_design` undone: the design with its files' bytes put back."""
    import base64
    import copy

    body = copy.deepcopy(body)
    for section in ("tread", "footprint", "road"):
        for value in body.get(section, {}).values():
            if isinstance(value, dict) and "sha256" in value and "base64" not in value:
                value["base64"] = base64.b64encode(files[value["sha256"]]).decode("ascii")
    return Design.from_dict(body, source="sweep base")


def stage_seeds(design, names=SEEDED_STAGES):
    """``{cache key: cached value}`` of the design's stages ``names`` that this process's cache holds.

    What the first point analysed (the tread above all) travels to the workers with these, so
    that no worker analyses it again; a point whose stage has another key builds its own.
    """
    from ..simulation import STAGES
    from ..stages import Evaluation

    stages = Evaluation(STAGES, design, RESULTS)
    seeds = {}
    for name in names:
        key = stages.key(name)
        value = RESULTS.peek(key)
        if value is not None:
            seeds[key] = value
    return seeds


def evaluate_points(body, files, points, options, seeds=None):
    """Simulate a task's points (one roll group, or a worker's share) on a worker: ``[(flat, figures), …]``.

    ``seeds`` (:func:`stage_seeds`) go into the worker's cache first.
    """
    for key, value in (seeds or {}).items():
        RESULTS.get(key, lambda value=value: value)
    base = design_from_light(body, files)
    out = []
    for flat, changes in points:
        try:
            design = base.replace(changes)
            simulation = simulate(design, warn=False)  # its notes hold the warnings
            figures = point_metrics(simulation, options["metrics"], options["zone"], options["centres"],
                                    options["frequencies"])
            figures.update(status=OK, notes="\n".join(simulation.notes))
        except TreadexError as exc:
            figures = {"status": f"failed: {exc}"}
        except Exception as exc:  # noqa: BLE001 - a sweep records a point's failure and goes on
            figures = {"status": f"failed: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"}
        out.append((flat, figures))
    return out


def run_sweep(base, axes, metrics=None, *, zipped=False, zone="leading", bands=True, spectra=False,
              frequency_step=None, client=None, workers="auto", scheduler=None, out=None, resume=False,
              progress=None, cancel=None, checkpoint_s=10.0, point_cost=None, engine=None):
    """Simulate a base design at every point of its axes; the results as one xarray Dataset.

    Parameters
    ----------
    base : Design
        What every point starts from.
    axes : sequence of Axis or "path=values" text, or dict
        The swept fields (see :mod:`core.sweep.axes`): ``["operating.speed_kmh=40:120:9"]``
        or ``{"road.seed": [1, 2, 3]}``.
    metrics : sequence of str, optional
        Scalar metrics to keep (:data:`~core.sweep.metrics.SCALARS`; default
        :data:`~core.sweep.metrics.DEFAULT_METRICS`, all but the equilibrium check).
    zipped : bool
        Advance the axes together instead of taking every combination.
    zone : str
        Zone of the scalar metrics (default the leading edge).
    bands : bool
        Keep every zone's 1/3-octave levels (a ``band`` dimension).
    spectra : bool
        Keep every zone's amplitude spectrum (a ``frequency`` dimension).
    frequency_step : float, optional
        Bin width of the kept spectra [Hz] (default the upper frequency / 500).
    client : distributed.Client, optional
        Run on this Dask client.
    workers : "auto" or int
        "auto" (the default): the first point runs in this process, and the rest on one worker
        per core when the time they would save is more than the engine's start, else here too
        (:func:`~core.sweep.engine.choose_engine`); 1: in this process; n: n workers of the local engine.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``).
    out : str or pathlib.Path, optional
        Write the dataset here (``.nc`` or ``.zarr``), also while the sweep runs.
    resume : bool
        Keep the finished points of ``out`` and run only the others.
    progress : callable, optional
        ``progress(done, total)`` after every finished task (points counted).
    cancel : callable, optional
        Returns True to stop: the points not finished stay "not run".
    checkpoint_s : float
        Seconds between writes of ``out`` while the sweep runs.
    point_cost : float, optional
        What a point costs [s], instead of the first point's time (for ``workers="auto"``).
    engine : str, optional
        The local engine (:data:`~core.sweep.engine.LOCAL_ENGINES`; default the measured fastest,
        :data:`~core.sweep.engine.LOCAL_ENGINE`).

    Returns
    -------
    xarray.Dataset
        See :mod:`core.sweep.dataset`; ``attrs`` also hold ``workers``, ``engine`` and
        ``engine_reason`` (where the points ran, and why), ``wall_s`` and ``resumed`` (the
        finished points kept from ``out``).

    Raises
    ------
    TreadexError
        For a bad axis, metric or output path, or a resume file of another sweep;
        a point that fails does not raise (its ``status`` says why).

    Examples
    --------
    >>> ds = run_sweep(Design().replace({"road.kind": "smooth", "tread.element_size": 2e-3}),
    ...                ["operating.speed_kmh=60,120"], metrics=["dominant_frequency"], bands=False, workers=1)
    >>> ratio = ds.dominant_frequency.sel({"operating.speed_kmh": 120.0}) / ds.dominant_frequency[0]
    >>> round(float(ratio), 12), ds.attrs["failed"]
    (2.0, 0)
    """
    started = time.perf_counter()
    plan = make_plan(base, axes, zipped)
    options = sweep_options(base, metrics, zone, bands, spectra, frequency_step)
    if out is not None:
        out = check_out_path(out)
    results = {}
    if resume:
        if out is None:
            raise TreadexError("resume: needs the output file of the sweep to continue (--out)")
        if out.exists():
            results = finished_points(read_dataset(out), plan, options, str(out))

    groups = {}
    for flat in range(plan.size):
        if flat in results:
            continue
        design, reason = point_design(plan, flat)
        if design is None:
            results[flat] = {"status": f"failed: {reason}"}
            continue
        groups.setdefault(roll_group(design, base), []).append((flat, plan.changes(flat)))
    tasks = list(groups.values())
    total, done = plan.size, len(results)
    resumed = sum(1 for r in results.values() if r["status"] == OK)
    if progress is not None:
        progress(done, total)

    last_write = time.perf_counter()
    body, files = light_design(base)
    stream = _execute(tasks, body, files, options, client, workers, scheduler, cancel, point_cost, engine)
    choice = next(stream)  # where the points run, and why
    for finished in stream:
        for flat, figures in finished:
            results[flat] = figures
        done += len(finished)
        if progress is not None:
            progress(done, total)
        if out is not None and time.perf_counter() - last_write > checkpoint_s:
            write_dataset(build_dataset(plan, results, options), out)
            last_write = time.perf_counter()
    dataset = build_dataset(plan, results, options)
    dataset.attrs["workers"] = choice.workers
    dataset.attrs["engine"] = choice.engine
    dataset.attrs["engine_reason"] = choice.reason
    dataset.attrs["resumed"] = resumed
    dataset.attrs["wall_s"] = time.perf_counter() - started
    if out is not None:
        write_dataset(dataset, out)
    return dataset


def _execute(tasks, body, files, options, client, workers, scheduler, cancel, point_cost, engine):
    """Yield the :class:`~core.sweep.engine.EngineChoice`, then each finished task's points as they finish."""
    if client is not None:
        yield EngineChoice("client", _workers_of(client), "a Dask client was given")
        yield from _on_client(client, tasks, body, files, options, cancel, _base_seeds(body, files, tasks))
        return
    if scheduler is not None:
        from distributed import Client

        try:
            connected = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise TreadexError(f"scheduler: cannot reach {scheduler} ({str(exc).splitlines()[0]})") from None
        with connected:
            yield EngineChoice("scheduler", _workers_of(connected), f"scheduler {scheduler}")
            yield from _on_client(connected, tasks, body, files, options, cancel, _base_seeds(body, files, tasks))
        return
    workers = checked_workers(workers)
    if not tasks:
        yield EngineChoice("process", 1, "no point to run")
        return
    if workers == 1:
        yield choose_engine(len(tasks), None, 1)
        yield from _in_process(tasks, body, files, options, cancel)
        return
    # the first point runs here: its time is the estimate of a point's cost, and what it analysed the workers'
    (first, *group), later = tasks[0], tasks[1:]
    started = time.perf_counter()
    done = evaluate_points(body, files, [first], options)
    point_s = time.perf_counter() - started if point_cost is None else float(point_cost)
    left = ([group] if group else []) + later
    choice = choose_engine(len(left), point_s, workers, engine=engine)
    if choice.engine == "processes" and not _can_fork():
        choice = EngineChoice("threads", choice.workers, choice.reason + "; threads, as this process cannot fork "
                              "safely (it runs other threads, or the platform does not fork)")
    yield choice
    yield done
    if not left or cancel is not None and cancel():
        return
    if choice.engine == "process":
        yield from _in_process(left, body, files, options, cancel)
    elif choice.engine == "threads":
        yield from _on_threads(left, body, files, options, cancel, choice.workers)
    elif choice.engine == "processes":
        yield from _on_processes(left, body, files, options, cancel, choice.workers)
    else:
        from distributed import Client

        seeds = stage_seeds(design_from_light(body, files).replace(first[1]))
        with local_cluster(choice.workers) as cluster, Client(cluster) as local:
            yield from _on_client(local, left, body, files, options, cancel, seeds, per_worker=True)


def _in_process(tasks, body, files, options, cancel):
    for points in tasks:  # point by point: the process's cache shares a group's roll all the same
        for point in points:
            if cancel is not None and cancel():
                return
            yield evaluate_points(body, files, [point], options)


def _flat(share):
    """A worker's share of tasks as one list of points (a roll group's points stay together)."""
    return [point for task in share for point in task]


def _on_threads(tasks, body, files, options, cancel, n):
    """Threads of this process, a task each (the result cache is shared, so nothing travels)."""
    from concurrent.futures import ThreadPoolExecutor, as_completed

    with ThreadPoolExecutor(n, thread_name_prefix="treadex-sweep") as pool:
        futures = [pool.submit(evaluate_points, body, files, points, options) for points in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
                if cancel is not None and cancel():
                    break
        finally:
            for future in futures:
                future.cancel()


def _can_fork():
    import multiprocessing
    import threading

    return "fork" in multiprocessing.get_all_start_methods() and threading.active_count() == 1


def _on_processes(tasks, body, files, options, cancel, n):
    """Processes forked from this one, one share of the tasks each: they start with this process's cache."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    pool = ProcessPoolExecutor(n, mp_context=multiprocessing.get_context("fork"))
    try:
        futures = [pool.submit(evaluate_points, body, files, _flat(share), options) for share in shares(tasks, n)]
        for future in as_completed(futures):
            yield future.result()
            if cancel is not None and cancel():
                break
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _workers_of(client):
    return max(1, len(client.scheduler_info(n_workers=-1)["workers"]))


def _base_seeds(body, files, tasks):
    """The first point's tread and footprint analysed here, for the workers (:func:`stage_seeds`)."""
    from ..simulation import STAGES
    from ..stages import Evaluation

    if not tasks:
        return {}
    try:
        design = design_from_light(body, files).replace(tasks[0][0][1])
        stages = Evaluation(STAGES, design, RESULTS)
        for name in SEEDED_STAGES:
            stages.value(name)
    except TreadexError:
        return {}  # that point fails on its worker and says why
    return stage_seeds(design)


def _on_client(client, tasks, body, files, options, cancel, seeds, per_worker=False):
    """Tasks on a Dask client: the files and the seeds scattered once; a task each, or a share per worker."""
    from distributed import as_completed

    [shared, seeded] = client.scatter([files, seeds], broadcast=True, hash=False)
    if per_worker:
        tasks = [_flat(share) for share in shares(tasks, _workers_of(client))]
    futures = [client.submit(evaluate_points, body, shared, points, options, seeded, pure=False) for points in tasks]
    pending = dict(zip(futures, tasks))
    try:
        for future in as_completed(futures):
            points = pending.pop(future)
            if future.status == "error":
                reason = future.exception()
                message = f"failed: the worker's task failed ({type(reason).__name__}: {reason})"
                yield [(flat, {"status": message}) for flat, _ in points]
            else:
                yield future.result()
            if cancel is not None and cancel():
                break
    finally:
        if pending:
            client.cancel(list(pending))


__all__ = ["run_sweep", "sweep_options", "evaluate_points", "NOT_RUN"]
