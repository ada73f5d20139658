"""Where a sweep runs, and why: the choice from an injected cost, and the same numbers on every engine."""

import pytest
import xarray as xr

from core.design import Design
from core.errors import TreadexError
from core.sweep import run_sweep
from core.sweep.engine import LOCAL_ENGINE, LOCAL_ENGINES, ONE_TASK, START_S, EngineChoice, choose_engine, shares

pytestmark = pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")


@pytest.fixture(scope="module")
def base():
    return Design().replace({"tread.element_size": 2e-3})


@pytest.fixture(scope="module")
def here(base):
    return run_sweep(base, ["road.seed=1:4:4"], workers=1, bands=True)


class TestTheChoice:
    def test_short_work_stays_in_this_process(self):
        choice = choose_engine(7, 0.36, cores=2, start_s=4.0, engine="cluster")
        assert choice == EngineChoice("process", 1, "7 points left of 0.36 s: 2 workers would save 1.3 s, no more "
                                                    "than the 4 s their start costs")

    def test_long_work_starts_the_engine(self):
        choice = choose_engine(15, 0.9, cores=2, start_s=4.0, engine="cluster")
        assert choice.engine == "cluster" and choice.workers == 2
        assert choice.reason == ("15 points left of 0.9 s: 2 workers would save 6.8 s, more than the 4 s their "
                                 "start costs")

    @pytest.mark.parametrize("engine", LOCAL_ENGINES)
    def test_the_break_even_is_the_start(self, engine):
        start = START_S[engine]
        # 2 workers save half the work left: below twice the start it stays here, above it goes out
        if start > 0:
            assert choose_engine(10, 2 * start / 10 * 0.99, cores=2, engine=engine).engine == "process"
        assert choose_engine(10, 2 * start / 10 * 1.01 + 1e-9, cores=2, engine=engine).engine == engine

    def test_workers_are_no_more_than_cores_or_points(self):
        assert choose_engine(3, 100.0, cores=8, start_s=1.0, engine="cluster").workers == 3
        assert choose_engine(50, 100.0, cores=4, start_s=1.0, engine="cluster").workers == 4

    def test_one_core_or_one_point_stays_here(self):
        assert choose_engine(50, 100.0, cores=1).engine == "process"
        assert choose_engine(0, 100.0, cores=2).reason == "one point: it ran in this process"

    def test_given_workers_are_obeyed(self):
        assert choose_engine(5, 1e-6, workers=2, cores=2, engine="threads") == EngineChoice(
            "threads", 2, "workers 2: the local engine (threads)")
        assert choose_engine(5, 1e6, workers=1).engine == "process"

    @pytest.mark.parametrize("bad", [0, -1, "many", 2.5, True])
    def test_bad_workers_are_refused(self, bad):
        with pytest.raises(TreadexError, match="workers: "):
            choose_engine(5, 1.0, workers=bad)

    def test_each_worker_gets_its_share(self):
        assert shares(list(range(7)), 3) == [[0, 3, 6], [1, 4], [2, 5]]
        assert shares([1], 4) == [[1]]
        assert LOCAL_ENGINE in LOCAL_ENGINES


class TestTheSweepSaysWhere:
    def test_cheap_points_run_here(self, base, here):
        ds = run_sweep(base, ["road.seed=1:4:4"], point_cost=1e-6, bands=True)
        assert (ds.attrs["engine"], ds.attrs["workers"]) == ("process", 1)
        assert ds.attrs["engine_reason"].startswith("3 points left of 1e-06 s: 2 workers would save")
        xr.testing.assert_identical(ds.drop_attrs(), here.drop_attrs())

    def test_workers_one_says_so(self, here):
        assert (here.attrs["engine"], here.attrs["engine_reason"]) == ("process", "workers 1: in this process")

    # the LocalCluster (seconds to start) is test_run.py's test_a_local_dask_cluster_gives_what_one_process_gives
    @pytest.mark.parametrize("engine", [e for e in LOCAL_ENGINES if e != "cluster"])
    def test_every_engine_gives_the_same_numbers(self, base, here, engine):
        ds = run_sweep(base, ["road.seed=1:4:4"], point_cost=1e3, engine=engine, bands=True)
        ran = ds.attrs["engine"]
        assert ran == engine or engine == "processes" and ran == "threads"  # no safe fork here: threads
        assert ds.attrs["workers"] == 2 and "more than the" in ds.attrs["engine_reason"]
        xr.testing.assert_identical(ds.drop_attrs(), here.drop_attrs())

    def test_a_speed_group_is_split_after_its_first_point(self, base):
        speeds = ["operating.speed_kmh=50:90:3"]
        here = run_sweep(base, speeds, workers=1, bands=False)
        there = run_sweep(base, speeds, point_cost=1e3, engine="threads", bands=False)
        # the rest of its one roll group is one task: nothing to share out, whatever it costs
        assert (there.attrs["engine"], there.attrs["engine_reason"]) == ("process", ONE_TASK)
        xr.testing.assert_identical(there.drop_attrs(), here.drop_attrs())
