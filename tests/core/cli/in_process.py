"""Running ``treadex`` in the test's own process: what a command prints and the status it exits with."""

import contextlib
import io
import warnings

from core.cli import main


def run(*argv):
    """(status, stdout, stderr) of ``treadex argv`` in this process (warnings silenced: the notes are printed)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            status = main([str(a) for a in argv])
        except SystemExit as stop:
            status = stop.code
    return status, out.getvalue(), err.getvalue()
