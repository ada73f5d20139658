"""The server's Host check (a Bokeh ``--auth-module``): a request is served only at the address served.

A page on another site whose name an attacker points at 127.0.0.1 (DNS rebinding)
sends its own name as ``Host``; Bokeh checks only a WebSocket's ``Origin``, so
its ``GET /app`` was answered. Bokeh asks every page and WebSocket request of an
auth module for a user: here a request whose ``Host`` is not one of the origins
``treadex serve`` allows (``127.0.0.1:PORT``, ``localhost:PORT``) gets 403.
"""

from tornado.web import HTTPError

#: Bokeh requires a login page with an auth module; it is never used (a served Host is the only "login").
login_url = "/"


def get_user(request_handler):
    """``"designer"`` for a request to a served address; 403 for any other ``Host``."""
    host = request_handler.request.host.lower()
    if host not in request_handler.application.websocket_origins:
        raise HTTPError(403, reason="Host not served")
    return "designer"
