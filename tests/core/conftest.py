"""Fixtures shared by the core tests."""

import pytest


@pytest.fixture(scope="module")
def dask_scheduler():
    """A Dask scheduler and two worker processes on 127.0.0.1, as a cluster runs them (started here, ended by PID).

    Module-scoped: the workers' processes end with the module that used them (the FE tests count child processes).
    """
    import shutil
    import socket
    import subprocess
    import sys
    import time
    from pathlib import Path

    dask = shutil.which("dask", path=str(Path(sys.executable).parent))
    assert dask is not None, "the dask command line is missing from the venv"
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    options = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    processes = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                   "--no-dashboard"], **options)]
    processes.append(subprocess.Popen([dask, "worker", address, "--nworkers", "2", "--nthreads", "1",
                                       "--no-dashboard", "--host", "127.0.0.1"], **options))
    try:
        from distributed import Client

        deadline = time.monotonic() + 60
        while True:
            try:
                with Client(address, timeout=5) as client:
                    if len(client.scheduler_info()["workers"]) == 2:
                        break
            except OSError:
                pass
            assert time.monotonic() < deadline, "the scheduler and its workers did not come up"
            time.sleep(0.5)
        yield address
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
