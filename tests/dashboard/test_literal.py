"""User text is shown as typed: through Panel's own Markdown renderer and as HTML, it makes no element."""

import re
from html.parser import HTMLParser

import panel as pn
from hypothesis import given, settings
from hypothesis import strategies as st

from dashboard.literal import html_text, markdown_text

#: Text a file name or a message can hold: markup, Markdown, entities, emoji codes, links.
HOSTILE = ["<img src=x onerror=alert(1)>.png", "<script>alert(1)</script>", "**bold** _em_ `code` ~~x~~",
           "[link](javascript:alert(1))", "www.example.com", ":smile: &amp; &lt; &#60; &#x3C;", "\\<b>\\", "# title",
           "1. item", "| a | b |", "<!-- c -->", "a\\\\`b`", '"quoted" \'single\'']


class Shown(HTMLParser):
    """The tags and the text (entities decoded, as a browser shows it) of an HTML fragment."""

    def __init__(self, html):
        super().__init__(convert_charrefs=True)
        self.tags, self.parts = [], []
        self.feed(html)
        self.close()

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, attrs))

    def handle_data(self, data):
        self.parts.append(data)

    def handle_comment(self, data):
        self.tags.append(("comment", data))

    @property
    def text(self):
        return "".join(self.parts).strip("\n")


def render_markdown(source):
    """``source`` rendered as the app's Markdown panes render it (Panel's markdown-it parser and plugins)."""
    return pn.pane.Markdown._get_parser("markdown-it", ()).render(source)


def _words(value):
    """Markdown folds runs of spaces and trims a paragraph; markdown_text shows control characters as spaces."""
    return " ".join(re.sub(r"[\x00-\x1f\x7f-\x9f]", " ", value).split())


text = st.text(st.characters(blacklist_categories=("Cs",)), max_size=60)


@settings(max_examples=300, deadline=None)
@given(st.one_of(text, st.sampled_from(HOSTILE)))
def test_markdown_text_is_shown_as_typed_inside_code_and_makes_no_element(value):
    shown = Shown(render_markdown(f"File: <code>{markdown_text(value)}</code>"))
    assert _words(shown.text) == _words(f"File: {value}")
    assert [tag for tag, _ in shown.tags] == ["p", "code"]


@settings(max_examples=300, deadline=None)
@given(st.one_of(text, st.sampled_from(HOSTILE)))
def test_html_text_is_shown_as_typed_and_makes_no_element(value):
    shown = Shown(f'<span title="{html_text(value)}">{html_text(value)}</span>')
    assert shown.tags == [("span", [("title", value)])]
    assert "".join(shown.parts) == value


def test_markup_in_a_file_name_becomes_entities_and_escaped_punctuation():
    assert markdown_text("<img src=x>.png") == "&lt;img src\\=x&gt;\\.png"
    assert html_text('<a href="x">') == "&lt;a href=&quot;x&quot;&gt;"
