"""core.jobs: one runner for every long computation, with progress, cancel and an outcome that is never lost."""

import threading

from core.errors import TreadexError
from core.jobs import CANCELLED, DONE, FAILED, Job, JobRunner


def test_a_job_reports_its_progress_and_ends_with_its_result():
    gate, seen = threading.Event(), []

    def compute(job):
        job.report(0.25, "a quarter", done=1)
        assert gate.wait(30)
        return 42

    job = JobRunner().submit("answer", compute)
    while not job.message:
        threading.Event().wait(0.01)
    seen.append((job.status, job.progress, job.message, job.detail))
    gate.set()
    assert job.wait(30)
    assert seen == [("running", 0.25, "a quarter", {"done": 1})]
    assert (job.status, job.result, job.error) == (DONE, 42, None)


def test_a_cancelled_job_stops_at_its_next_report():
    started, steps = threading.Event(), []

    def compute(job):
        for step in range(10_000):
            started.set()
            job.report(step / 10_000)
            steps.append(step)
            threading.Event().wait(0.001)
        return "finished"

    job = JobRunner().submit("long", compute)
    assert started.wait(30)
    job.cancel()
    assert job.wait(30) and job.status == CANCELLED and job.result is None and len(steps) < 10_000


def test_a_search_that_stops_by_itself_keeps_what_it_has():
    def compute(job):
        best = 0
        while not job.stopping():
            best += 1
            job.update(None, best=best)
            if best == 5:
                job.cancel()  # as the Cancel button does
        return best

    job = Job("search", compute)
    job.run()
    assert (job.status, job.result, job.detail) == (DONE, 5, {"best": 5})


def test_failures_are_the_jobs_outcome_in_one_line():
    refused = Job("belt response", lambda job: (_ for _ in ()).throw(TreadexError("belt: no modes\nmore")))
    refused.run()
    assert (refused.status, refused.error) == (FAILED, "belt: no modes")
    broken = Job("sweep", lambda job: {}["missing"])
    broken.run()
    assert broken.status == FAILED and broken.error == "sweep: KeyError: 'missing'"
    assert isinstance(broken.exception, KeyError)


def test_the_end_is_said_once_in_the_jobs_thread():
    ended = []
    job = JobRunner().submit("quick", lambda job: 1, on_end=lambda job: ended.append((job.status, job.result)))
    assert job.wait(30) and ended == [(DONE, 1)]
