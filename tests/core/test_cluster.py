"""The local Dask cluster: its workers' allocator, and a free port for each scheduler."""

import os

from distributed import Client

from core.cluster import WORKER_ENVIRONMENT, local_cluster


def _environment():
    return {name: os.environ.get(name) for name in WORKER_ENVIRONMENT}


def test_the_workers_allocate_large_arrays_from_the_heap():
    with local_cluster(1) as cluster, Client(cluster) as client:
        seen = client.run(_environment)
    assert list(seen.values()) == [{name: str(value) for name, value in WORKER_ENVIRONMENT.items()}]


def test_two_clusters_at_once_take_two_ports_without_a_warning():
    # warnings are errors in the suite: the scheduler warned "Port 8787 is already in use" for the second
    with local_cluster(1) as first, local_cluster(1) as second:
        ports = {first.scheduler.http_server.port, second.scheduler.http_server.port}
        assert len(ports) == 2 and 8787 not in ports
