"""A long computation of a tab (a pitch search, a sweep) in a thread of the server, polled by its session.

The thread writes its progress into a plain dict; a periodic callback of the session
reads it and draws (Bokeh models may only change on the session's own thread), so the
page never waits. *Cancel* sets an event the computation checks between its steps.
Without a served session (a script, a test) the computation runs to its end before
:meth:`BackgroundJob.start` returns, and its result is drawn once.
"""

import threading

import panel as pn

from core.errors import TreadexError

#: How often a session looks at a running job's progress [ms].
POLL_MS = 250


def record_outcome(outcome, compute, what):
    """Run ``compute()`` (in a job's thread) into ``outcome``: its value as ``"result"``, or a failure's one-line
    message as ``"error"`` (a TreadexError's own; any other error named after ``what``), then ``"done"``.

    No error is lost in the thread: the session's poll reads the outcome and says it.
    """
    try:
        outcome["result"] = compute()
    except TreadexError as exc:
        outcome["error"] = str(exc).splitlines()[0]
    except Exception as exc:  # noqa: BLE001 - said, not lost in the thread
        outcome["error"] = f"{what}: {type(exc).__name__}: {exc}"
    finally:
        outcome["done"] = True


class BackgroundJob:
    """One computation at a time: its thread, its cancel event and the session's poll of it."""

    def __init__(self, name):
        self.name = name
        self.cancelled = threading.Event()
        self._poll = None

    def start(self, work, tick):
        """Run ``work()`` in a thread and call ``tick()`` on the session every :data:`POLL_MS` until :meth:`done`."""
        self.cancelled.clear()
        thread = threading.Thread(target=work, daemon=True, name=self.name)
        thread.start()
        if pn.state.curdoc is not None and pn.state.curdoc.session_context is not None:
            self._poll = pn.state.add_periodic_callback(tick, period=POLL_MS)
        else:  # no server: wait here (scripts and tests)
            thread.join()
            tick()

    @property
    def polling(self):
        return self._poll is not None

    def done(self):
        """Stop polling (the job's result has been drawn)."""
        if self._poll is not None:
            self._poll.stop()
            self._poll = None

    def cancel(self):
        """Ask the computation to stop at its next step, and stop polling (the session is ending)."""
        self.cancelled.set()
        self.done()
