"""The served app answers only at the address it serves: a foreign ``Host`` (DNS rebinding) gets 403."""

import base64
import http.client
import os
from urllib.parse import urlsplit

import pytest


def _get(app_server, path, host, headers=()):
    address = urlsplit(app_server.url)
    connection = http.client.HTTPConnection(address.hostname, address.port, timeout=60)
    try:
        connection.request("GET", path, headers={"Host": host, **dict(headers)})
        answer = connection.getresponse()
        return answer.status, answer.read()
    finally:
        connection.close()


def _port(app_server):
    return urlsplit(app_server.url).port


@pytest.mark.parametrize("name", ["127.0.0.1", "localhost", "LOCALHOST"])
def test_the_page_is_served_at_its_own_address(app_server, name):
    status, body = _get(app_server, "/app", f"{name}:{_port(app_server)}")
    assert status == 200 and b"Bokeh" in body


@pytest.mark.parametrize("host", ["rebound.example:{port}", "rebound.example", "127.0.0.1:1", "127.0.0.1"])
def test_a_foreign_host_gets_no_page(app_server, host):
    status, body = _get(app_server, "/app", host.format(port=_port(app_server)))
    assert status == 403
    assert b"Bokeh" not in body and b"treadex" not in body  # none of the page


def test_a_foreign_host_gets_no_websocket(app_server):
    handshake = {"Upgrade": "websocket", "Connection": "Upgrade", "Sec-WebSocket-Version": "13",
                 "Sec-WebSocket-Key": base64.b64encode(os.urandom(16)).decode(),
                 "Origin": f"http://rebound.example:{_port(app_server)}"}
    status, _ = _get(app_server, "/app/ws", f"rebound.example:{_port(app_server)}", handshake)
    assert status == 403
