"""One way to run a long computation: a :class:`Job` in a thread, with its progress, a cancel and its outcome.

:meth:`JobRunner.submit` starts ``compute(job)`` in a thread and returns the job at
once. The computation reports its progress through :meth:`Job.report`, which raises
:class:`Cancelled` once the job is cancelled, so a computation stops at its next
report; one that stops by itself with what it has (a search) asks
:meth:`Job.stopping` instead. A build that has no point at which it could stop (an
FE solve) runs in a child process through :meth:`Job.in_child`, which ends the
process when the job is cancelled. Whoever watches the job reads its
:attr:`~Job.status`, :attr:`~Job.progress` and :attr:`~Job.result` (or the one-line
:attr:`~Job.error`) from any thread: the app polls them on its session's thread
(:mod:`dashboard.background`), a script may :meth:`~Job.wait`.

No error is lost in the thread: a failure is the job's outcome.
"""

import logging
import multiprocessing
import threading

from .errors import TreadexError

#: The job's states, in the order they come.
PENDING, RUNNING, DONE, FAILED, CANCELLED = "pending", "running", "done", "failed", "cancelled"
#: How often a child process's job looks at its cancel [s].
CHILD_POLL_S = 0.1


class Cancelled(Exception):
    """Raised in a job's computation at its next progress report once the job is cancelled."""


class Job:
    """One computation: its progress, its cancel and its outcome.

    Parameters
    ----------
    name : str
        What it computes (the start of its messages and its thread's name).
    compute : callable
        ``compute(job)`` → the result.
    on_end : callable, optional
        ``on_end(job)``, in the job's thread once its outcome is set (any way), before :meth:`wait` returns.
    log : logging.Logger, optional
        Where a child process's start and end are said (:meth:`in_child`).

    Examples
    --------
    >>> job = Job("sum", lambda job: job.report(0.5, "half way") or 1 + 1)
    >>> job.run()
    >>> job.status, job.result, job.progress, job.message
    ('done', 2, 0.5, 'half way')
    >>> job = Job("refused", lambda job: 1 / 0)
    >>> job.run()
    >>> job.status, job.error
    ('failed', 'refused: ZeroDivisionError: division by zero')
    """

    def __init__(self, name, compute, on_end=None, log=None):
        self.name = name
        self.cancelled = threading.Event()
        self.status = PENDING
        self.progress, self.message, self.detail = 0.0, "", {}
        self.result = self.error = self.exception = None
        self._compute, self._on_end = compute, on_end
        self._log = log or logging.getLogger("treadex.jobs")
        self._finished = threading.Event()

    # ------------------------------------------------------------------ from inside the computation
    def report(self, fraction=None, message=None, **detail):
        """Say how far the computation is (:meth:`update`); raises :class:`Cancelled` once the job is cancelled."""
        if self.cancelled.is_set():
            raise Cancelled(f"{self.name}: cancelled")
        self.update(fraction, message, **detail)

    def update(self, fraction=None, message=None, **detail):
        """Say how far the computation is: ``fraction`` in [0, 1], a message, any figures (``detail``)."""
        if fraction is not None:
            self.progress = float(fraction)
        if message is not None:
            self.message = message
        self.detail = {**self.detail, **detail}

    def stopping(self):
        """Whether the job has been asked to stop (for a computation that stops by itself with what it has)."""
        return self.cancelled.is_set()

    def in_child(self, function, *args):
        """``function(*args)`` in a spawned child process (importing the core only), ended when the job is cancelled.

        The arguments and the result travel by pickle. Raises :class:`Cancelled` (the
        child terminated) when the job is cancelled first.
        """
        with multiprocessing.get_context("spawn").Pool(1) as pool:  # leaving the block terminates the child
            pending = pool.apply_async(function, args)
            self._log.info("%s started in a child process", self.name)
            while not pending.ready():
                if self.cancelled.wait(CHILD_POLL_S):
                    self._log.info("%s cancelled: its child process is ended", self.name)
                    raise Cancelled(f"{self.name}: cancelled")
            return pending.get()

    # ------------------------------------------------------------------ from outside
    def run(self):
        """Run the computation here, to its end (:meth:`JobRunner.submit` runs this in a thread)."""
        self.status = RUNNING
        try:
            self.result = self._compute(self)
            self.status = DONE
        except Cancelled:
            self.status = CANCELLED
        except TreadexError as exc:
            self.exception, self.error, self.status = exc, _first_line(exc), FAILED
        except Exception as exc:  # noqa: BLE001 - the job's outcome, said by its watcher
            self.exception, self.status = exc, FAILED
            self.error = f"{self.name}: {type(exc).__name__}: {_first_line(exc)}"
        finally:
            try:
                if self._on_end is not None:
                    self._on_end(self)
            finally:
                self._finished.set()  # after on_end: a waiter sees what it did

    def cancel(self):
        """Ask the computation to stop (at its next report; a child process at once)."""
        self.cancelled.set()

    @property
    def done(self):
        """Whether the job has ended (done, failed or cancelled)."""
        return self._finished.is_set()

    def wait(self, timeout=None):
        """Wait until the job has ended; whether it has."""
        return self._finished.wait(timeout)


def _first_line(error):
    text = str(error)
    return text.splitlines()[0] if text else type(error).__name__


class JobRunner:
    """Starts jobs, each in a thread of its own.

    Parameters
    ----------
    log : logging.Logger, optional
        Given to every job (:class:`Job`).
    """

    def __init__(self, log=None):
        self.log = log

    def job(self, name, compute, on_end=None):
        """A :class:`Job` of ``compute(job)``, not started (its watcher may hold it first)."""
        return Job(name, compute, on_end=on_end, log=self.log)

    def start(self, job):
        """Run ``job`` in a thread of its own; the job, at once."""
        threading.Thread(target=job.run, daemon=True, name=f"treadex {job.name}").start()
        return job

    def submit(self, name, compute, on_end=None):
        """Start ``compute(job)`` in a thread; the :class:`Job`, at once."""
        return self.start(self.job(name, compute, on_end))
