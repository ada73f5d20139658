"""``treadex serve``: run the designer's app (``panel serve dashboard/app.py``) on 127.0.0.1."""

import socket
import subprocess
import sys
from pathlib import Path

from ..errors import TreadexError

#: What ``panel serve`` is given besides the app, the address, the port and the origins (measured, with the
#: options that were tried and not taken, in docs/performance.md). ``make serve`` and the browser tests use
#: the same command (:func:`serve_command`).
SERVE_OPTIONS = (
    # a closed page's session (and its FE solve) ends 2-3 s after its WebSocket closes, not 15-32 s; a page
    # whose WebSocket connects later than that gets a new session (a GET builds only the page's shell)
    "--unused-session-lifetime", "2000", "--check-unused-sessions", "1000",
    # not --reuse-sessions: its pages link Panel's stylesheets on cdn.holoviz.org; not
    # --global-loading-spinner: ten spinning pages loading at once took 4-5 times longer to show
)


#: Largest WebSocket message the server takes [bytes]: the app's largest upload (15 MB) travels base64-encoded
#: (4/3 of its size), just above Bokeh's 20 MB default; the page refuses a larger file before it sends it.
WEBSOCKET_MAX_BYTES = 32 * 1024 * 1024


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


def serve_command(port, show=True, options=SERVE_OPTIONS):
    """The ``panel serve`` command line of the app on 127.0.0.1:``port`` (WebSocket origins: that address only).

    ``options`` replaces :data:`SERVE_OPTIONS` (the benchmark compares others).
    """
    if isinstance(port, bool) or not isinstance(port, int) or not 1 <= port <= 65535:
        raise TreadexError(f"port: must be an integer in 1..65535, got {port!r}")
    import dashboard

    package = Path(dashboard.__file__).resolve().parent
    command = [sys.executable, "-m", "panel", "serve", str(package / "app.py"), "--address", "127.0.0.1",
               "--port", str(port),
               "--allow-websocket-origin", f"127.0.0.1:{port}", "--allow-websocket-origin", f"localhost:{port}",
               # pages and WebSockets are served only to those Hosts (DNS rebinding): dashboard/served_hosts.py
               "--auth-module", str(package / "served_hosts.py"),
               "--websocket-max-message-size", str(WEBSOCKET_MAX_BYTES), *options]
    return command + (["--show"] if show else [])


def check_port_free(port):
    """Refuse a port that another program already listens on at 127.0.0.1 (Bokeh would exit 1 with its own message)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        try:
            probe.bind(("127.0.0.1", port))
        except OSError:
            raise TreadexError(f"port: {port} is already in use on 127.0.0.1 (another server?); "
                               "choose another with --port") from None


def run(args):
    command = serve_command(args.port, show=not args.no_show)
    check_port_free(args.port)
    try:
        return subprocess.call(command)
    except KeyboardInterrupt:
        return 0
