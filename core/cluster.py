"""The local Dask cluster treadex starts for parallel work (sweeps, pitch-search restarts).

Single-threaded worker processes on 127.0.0.1, with two settings Dask's defaults get
wrong for this work:

* **The allocator.** Dask's nannies set ``MALLOC_TRIM_THRESHOLD_`` to 64 KiB, which
  also fixes glibc's mmap threshold at 128 KiB: every large array of a roll became a
  fresh mmap of zeroed pages, and a point took twice as long in a worker as in the
  calling process (tests/benchmarks/bench_sweep.py). With :data:`WORKER_ENVIRONMENT`
  arrays up to 64 MiB come from the heap again.
* **The scheduler's HTTP port.** With no dashboard the scheduler still serves its
  health routes, on port 8787 unless told otherwise, and warns when another cluster
  holds it; here it takes a free port.
"""

#: Environment of the worker processes (read when the nannies spawn them).
WORKER_ENVIRONMENT = {"MALLOC_MMAP_THRESHOLD_": 64 * 2**20, "MALLOC_TRIM_THRESHOLD_": 128 * 2**20}


def local_cluster(n_workers):
    """A ``distributed.LocalCluster`` of ``n_workers`` single-threaded processes (module docstring)."""
    import dask
    from distributed import LocalCluster

    environment = {**dask.config.get("distributed.nanny.pre-spawn-environ", {}), **WORKER_ENVIRONMENT}
    with dask.config.set({"distributed.nanny.pre-spawn-environ": environment}):
        return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None,
                            host="127.0.0.1", scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
