"""Running a sweep: every point through :func:`core.simulation.simulate`, in this process or on Dask.

The engine is ``dask.distributed``: a ``LocalCluster`` of one process per core,
or the cluster of a scheduler address (``tcp://host:8786``). What travels:

- the base design as project JSON *without* its files' bytes (names and SHA-256
  only), and each point's changes as ``{path: SI value}``;
- the files' bytes (an uploaded tread image, a pressure map, a road file),
  scattered once to every worker and put back into the design there.

Points that differ only in the speed form one task: the method is quasi-static,
so the roll does not depend on the speed, and :func:`~core.simulation.simulate`
re-times the cached roll (``RollingRun.at_speed``). A pure speed sweep is one roll.

Results stream back as tasks finish; a point that fails records why in the
``status`` variable and the sweep goes on. With an output file the dataset is
written whole every ``checkpoint_s`` seconds and at the end, so ``resume=True``
continues a stopped sweep from what the file holds.
"""

import math
import os
import time

from ..cluster import local_cluster
from ..design import Design
from ..errors import TreadexError
from ..simulation import simulate
from .dataset import NOT_RUN, OK, build_dataset, check_out_path, finished_points, read_dataset, write_dataset
from .metrics import band_centres, checked_metrics, frequency_axis, point_metrics
from .plan import make_plan, point_design, roll_group

#: Lines of the common frequency axis of kept spectra when no step is given.
SPECTRUM_LINES = 500
#: How long to try to reach a scheduler address [s].
CONNECT_TIMEOUT_S = 30.0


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


def evaluate_points(body, files, points, options):
    """Simulate a task's points (one roll group) on a worker: ``[(flat, figures), …]``."""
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
              frequency_step=None, client=None, workers=None, scheduler=None, out=None, resume=False,
              progress=None, cancel=None, checkpoint_s=10.0):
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
    workers : int, optional
        Processes of a local Dask cluster (default one per core); 1 runs in this process.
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

    Returns
    -------
    xarray.Dataset
        See :mod:`core.sweep.dataset`; ``attrs`` also hold ``workers``, ``wall_s`` and
        ``resumed`` (the finished points kept from ``out``).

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
    stream = _execute(tasks, body, files, options, client, workers, scheduler, cancel)
    used = next(stream)  # the number of workers, once the engine is up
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
    dataset.attrs["workers"] = used
    dataset.attrs["resumed"] = resumed
    dataset.attrs["wall_s"] = time.perf_counter() - started
    if out is not None:
        write_dataset(dataset, out)
    return dataset


def _execute(tasks, body, files, options, client, workers, scheduler, cancel):
    """Yield the number of workers, then each finished task's points as they finish."""
    if not tasks:
        yield 1
        return
    if client is None and scheduler is None and (workers == 1 or len(tasks) == 1 and workers is None):
        yield 1
        for points in tasks:  # point by point: the process's cache shares a group's roll all the same
            for point in points:
                if cancel is not None and cancel():
                    return
                yield evaluate_points(body, files, [point], options)
        return
    if client is not None:
        yield from _on_client(client, tasks, body, files, options, cancel)
        return
    from distributed import Client

    if scheduler is not None:
        try:
            connected = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise TreadexError(f"scheduler: cannot reach {scheduler} ({str(exc).splitlines()[0]})") from None
        with connected:
            yield from _on_client(connected, tasks, body, files, options, cancel)
        return
    n_workers = int(workers) if workers else (os.cpu_count() or 1)
    if n_workers < 1:
        raise TreadexError(f"workers: must be at least 1, got {workers}")
    n_workers = min(n_workers, len(tasks))
    with local_cluster(n_workers) as cluster, Client(cluster) as local:
        yield from _on_client(local, tasks, body, files, options, cancel)



def _on_client(client, tasks, body, files, options, cancel):
    from distributed import as_completed

    yield max(1, len(client.scheduler_info(n_workers=-1)["workers"]))
    [shared] = client.scatter([files], broadcast=True, hash=False)
    futures = [client.submit(evaluate_points, body, shared, points, options, pure=False) for points in tasks]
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
