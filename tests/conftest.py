"""Shared test configuration."""

import os

import pytest
from hypothesis import HealthCheck, settings

# Shared CI machines are noisy: no per-example deadline, and a fixed example budget.
settings.register_profile(
    "treadex", deadline=None, max_examples=200, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "treadex"))


@pytest.fixture
def model_graph_walks(monkeypatch):
    """A list that grows by one each time Bokeh walks a document's model graph (``recompute``)."""
    from bokeh.document.models import DocumentModelManager

    walks = []
    recompute = DocumentModelManager.recompute
    monkeypatch.setattr(DocumentModelManager, "recompute", lambda self: walks.append(1) or recompute(self))
    return walks


@pytest.fixture
def served_app():
    """The app in a server-side Bokeh document, as a served session builds it: (document, template, tabs).

    Tests using it need the mark ``filterwarnings("ignore:The inplace keyword in DataFrame.reset_index is
    deprecated:pandas.errors.Pandas4Warning")``: Panel's Tabulator calls that pandas 3.1 deprecation.
    """
    from bokeh.document import Document
    from panel.io.state import set_curdoc
    from panel.layout import Tabs

    from dashboard.app import create_app

    doc = Document()
    with set_curdoc(doc):
        template = create_app()
        template.server_doc(doc)
        yield doc, template, next(o for o in template.main if isinstance(o, Tabs))
