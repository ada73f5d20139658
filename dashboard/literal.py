"""User text made literal for the page: every file name, pattern name and message goes through here.

A file's name is the user's (or whoever shared the project's) text: shown as HTML or
Markdown it could make elements and run script (``<img src=x onerror=…>.png``).
:func:`html_text` is for HTML panes, attributes and notifications; :func:`markdown_text`
for Markdown panes, where Markdown's own punctuation would also change what is shown.
"""

import html
import re

#: Control characters (a line break would end a Markdown paragraph): shown as spaces.
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")
#: ASCII punctuation but ``&`` and ``;`` (which make the entities of html.escape): Markdown's backslash escapes.
_MARKDOWN_PUNCTUATION = re.compile(r"""([!"#$%'()*+,\-./:<=>?@\[\\\]^_`{|}~])""")


def html_text(text):
    """``text`` for HTML (an element's content or a quoted attribute): shown as typed, never parsed."""
    return html.escape(str(text), quote=True)


def markdown_text(text):
    """``text`` for a Markdown pane, on one line: HTML escaped, and Markdown's punctuation backslash-escaped, so it
    shows as typed.

    Examples
    --------
    >>> print(markdown_text("<img src=x>_*1*.png"))
    &lt;img src\\=x&gt;\\_\\*1\\*\\.png
    """
    one_line = _CONTROL.sub(" ", str(text))
    return _MARKDOWN_PUNCTUATION.sub(r"\\\1", html.escape(one_line, quote=False))
