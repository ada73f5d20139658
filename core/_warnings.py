"""One lock for the process's warning filters: ``warnings.catch_warnings`` is not thread-safe before Python 3.14.

``catch_warnings`` saves the module's filter list on entry and puts it back on exit.
Two threads inside it at once (a sweep in a thread of the app's server beside a
session's own run) put back each other's filters: a stage records none of its
warnings (and caches that), or an "ignore" outlives its block. Every treadex block
that changes the filters takes this lock; it is re-entrant, so a stage's recording
may hold blocks of its own. A caller that only wants a run's warnings kept quiet
passes ``warn=False`` to :func:`core.simulation.simulate` instead (its notes hold them).
"""

import contextlib
import threading
import warnings

_FILTERS = threading.RLock()


@contextlib.contextmanager
def captured(record=False):
    """``warnings.catch_warnings(record=record)``, one thread at a time."""
    with _FILTERS, warnings.catch_warnings(record=record) as log:
        yield log
