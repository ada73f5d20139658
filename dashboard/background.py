"""The session's job runner: core's :class:`~core.jobs.JobRunner`, its jobs drawn on the session's own thread.

Every long computation of the app (a half-space design's simulation, the contact
comparison, the belt response, the FE solve in its child process, the pitch search,
the sweep) is one :class:`core.jobs.Job`, submitted here. The job runs in a thread
of the server and writes its progress into itself; a periodic callback of the
session reads it and calls the submitter's ``progress`` and, once the job has
ended, ``done`` (Bokeh models may only change on the session's own thread), so the
page never waits. Without a served session (a script, a test) the job runs to its
end before :meth:`SessionRunner.submit` returns, and ``done`` is called once.
"""

import logging

import panel as pn

from core.jobs import JobRunner

#: How often a session looks at a running job's progress [ms].
POLL_MS = 250


class SessionRunner:
    """One session's jobs: started by core's runner, polled on the session's thread, dropped when it ends.

    Parameters
    ----------
    log : logging.Logger, optional
        Where the jobs say what their child processes do (default the app's log).
    """

    def __init__(self, log=None):
        self._runner = JobRunner(log=log or logging.getLogger("treadex.app.jobs"))
        self._polls = {}  # job → its periodic callback

    def job(self, name, compute):
        """A :class:`~core.jobs.Job` of ``compute(job)``, not started: hold it (to cancel it), then :meth:`start` it."""
        return self._runner.job(name, compute)

    def submit(self, name, compute, progress=None, done=None):
        """Start a job of ``compute(job)`` (:meth:`start`); the job."""
        return self.start(self.job(name, compute), progress, done)

    def start(self, job, progress=None, done=None):
        """Run ``job``; ``progress(job)`` on every poll while it runs, ``done(job)`` once it has ended.

        Returns the job (served: at once; unserved: ended).
        """
        self._runner.start(job)

        def tick():
            if job not in self._polls and self._served():
                return  # dropped
            if progress is not None and not job.done:
                progress(job)
            if job.done:
                self._stop(job)
                if done is not None:
                    done(job)

        if self._served():
            self._polls[job] = self._watch(tick)
        else:  # no server: wait here (scripts and tests)
            job.wait()
            tick()
        return job

    def polling(self, job):
        """Whether ``job`` is still watched (running, and neither drawn nor dropped)."""
        return job in self._polls

    def drop(self, job):
        """Cancel ``job`` and stop watching it: nothing of it is drawn (superseded, or the session is ending)."""
        if job is not None:
            job.cancel()
            self._stop(job)

    def stop(self):
        """Drop every job (the session is ending)."""
        for job in list(self._polls):
            self.drop(job)

    def _stop(self, job):
        poll = self._polls.pop(job, None)
        if poll is not None:
            poll.stop()

    @staticmethod
    def _served():
        return pn.state.curdoc is not None and pn.state.curdoc.session_context is not None

    @staticmethod
    def _watch(tick):
        return pn.state.add_periodic_callback(tick, period=POLL_MS)
