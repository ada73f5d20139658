"""A session that its WebSocket opens, with no page written for it, links no stylesheet off this server.

Under load a page's WebSocket can connect after its session has expired (the serving options end an
unused session after 2 s); the new session must still take Panel's stylesheets from this server.
"""

from concurrent.futures import ThreadPoolExecutor
from urllib.parse import urlsplit

from bokeh.client import pull_session
from bokeh.models import ImportedStyleSheet


def _stylesheet_urls(url):
    with pull_session(url=url) as session:
        return sorted({str(model.url) for model in session.document.models if isinstance(model, ImportedStyleSheet)})


def test_a_session_opened_by_its_websocket_links_stylesheets_on_this_server(app_server):
    address = urlsplit(app_server.url)
    # in a thread of its own: Bokeh's client runs an event loop, and Playwright's leaves one running in this one
    with ThreadPoolExecutor(max_workers=1) as pool:
        urls = pool.submit(_stylesheet_urls, app_server.url).result(timeout=120)
    assert urls, "no stylesheet in the session's document"
    assert [url for url in urls if "://" in url and not url.startswith(f"http://{address.netloc}")] == []
    assert any(url.startswith("static/extensions/panel/") for url in urls)
