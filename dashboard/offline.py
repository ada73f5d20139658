"""Make a saved Panel page self-contained: inline the stylesheets Panel links on its CDN.

``panel.io.save(..., resources="inline")`` inlines the JavaScript but still links a
few Panel stylesheets and icons on ``cdn.holoviz.org``. Every such link whose file
ships in the installed Panel package becomes a ``data:`` URI, so the page makes no
network request.
"""

import base64
import mimetypes
import re
from pathlib import Path

import panel

_DIST = Path(panel.__file__).resolve().parent / "dist"
_EXTERNAL_TAG = re.compile(r"""<(?:link|script|img|iframe|source|video|audio)\b[^>]*?"""
                           r"""\b(?:src|href)\s*=\s*["']?(https?:)?//""",
                           re.IGNORECASE)
_CDN_LINK = re.compile(r"https://cdn\.holoviz\.org/panel/[^/\"'\s]+/dist/([^\"'\s?)\\]+)(\?v=[^\"'\s)\\]*)?")


def _data_uri(path):
    kind = mimetypes.guess_type(path.name)[0] or "application/octet-stream"
    return f"data:{kind};base64,{base64.b64encode(path.read_bytes()).decode('ascii')}"


def inline_cdn_links(html):
    """Replace each Panel CDN link with the packaged file as a data URI.

    Parameters
    ----------
    html : str
        A page written by Panel's ``save``.

    Returns
    -------
    html : str
        The page with the links inlined.
    missing : list of str
        CDN paths that the installed Panel does not ship (left as links).
    """
    cache, missing = {}, []

    def replace(match):
        relative = match.group(1)
        if relative not in cache:
            local = _DIST / relative
            cache[relative] = _data_uri(local) if local.is_file() else None
            if cache[relative] is None:
                missing.append(relative)
        return cache[relative] or match.group(0)

    return _CDN_LINK.sub(replace, html), missing


def remaining_cdn_links(html):
    """Panel CDN links still in ``html`` (for checks)."""
    return sorted({m.group(0) for m in _CDN_LINK.finditer(html)})


def external_tags(html):
    """Tags of ``html`` that load a resource from the network (``src``/``href`` to http(s) or ``//``), for checks.

    Code that could build a URL at run time (Bokeh's optional MathJax loader) is not a
    tag and is not listed: a page without such tags loads nothing when it opens.

    Examples
    --------
    >>> external_tags('<script src="https://cdn.example/a.js"></script><img src="data:image/png;base64,AA">')
    ['<script src="https://']
    """
    return [m.group(0) for m in _EXTERNAL_TAG.finditer(html)]
