"""``treadex serve``: run the designer's app (``panel serve dashboard/app.py``) on 127.0.0.1."""

import subprocess
import sys
from pathlib import Path

from ..errors import TreadexError


def register(subparsers):
    parser = subparsers.add_parser(
        "serve",
        help="run the designer's Panel app on 127.0.0.1",
        description="Start `panel serve dashboard/app.py` on 127.0.0.1 (localhost only; the page makes no "
        "request outside it) and open it in the browser.",
    )
    parser.add_argument("--port", type=int, default=5006, help="TCP port (default 5006)")
    parser.add_argument("--no-show", action="store_true", help="do not open a browser")
    parser.set_defaults(run=run)


def serve_command(port, show=True):
    """The ``panel serve`` command line of the app on 127.0.0.1:``port``."""
    if isinstance(port, bool) or not isinstance(port, int) or not 1 <= port <= 65535:
        raise TreadexError(f"port: must be an integer in 1..65535, got {port!r}")
    import dashboard

    app = Path(dashboard.__file__).resolve().parent / "app.py"
    command = [sys.executable, "-m", "panel", "serve", str(app), "--address", "127.0.0.1", "--port", str(port),
               "--allow-websocket-origin", f"127.0.0.1:{port}", "--allow-websocket-origin", f"localhost:{port}",
               "--websocket-max-message-size", str(20 * 1024 * 1024)]
    return command + (["--show"] if show else [])


def run(args):
    command = serve_command(args.port, show=not args.no_show)
    try:
        return subprocess.call(command)
    except KeyboardInterrupt:
        return 0
