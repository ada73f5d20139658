"""``dashboard.designer()``: the whole app as one Panel object, its design after the edits, what the server serves;
``dashboard.views.spectra(simulation)`` and its siblings: one tab inline."""

import panel as pn
import pytest

import dashboard
import dashboard.views
from core.design import Design
from core.errors import TreadexError
from core.simulation import simulate
from core.units import KMH
from dashboard.app import Designer, create_app

#: Panel's Tabulator calls DataFrame.reset_index(inplace=True), deprecated in pandas 3.1; not ours to fix
pytestmark = pytest.mark.filterwarnings(
    "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning")

COARSE = Design().replace({"tread.element_size": 4e-3, "analysis.upper_frequency": 1500.0})


@pytest.fixture(scope="module")
def app():
    return dashboard.designer(COARSE)


def test_the_designer_is_a_panel_object_of_the_sidebar_and_the_tabs(app):
    assert isinstance(app, Designer) and app.design is COARSE
    layout = pn.panel(app)
    assert isinstance(layout, pn.Row)
    assert app.session.tabs in layout.select(pn.Tabs)
    assert app.simulation.design is COARSE


def test_a_widget_edit_is_the_design_in_force(app):
    app.state.operating.speed = 50.0  # the sidebar's widget (km/h)
    assert app.design.operating.speed == pytest.approx(50.0 * KMH, rel=1e-12)
    assert app.simulation.design is app.design
    app.state.operating.speed = 80.0
    assert app.design.operating.speed == pytest.approx(80.0 * KMH, rel=1e-12)


def test_a_refused_edit_raises_the_clis_one_line_message_and_keeps_the_design(app):
    before = app.design
    with pytest.raises(TreadexError, match=r"^operating\.speed: must lie in \[.*\] m/s, got -1\.0 m/s$"):
        app.edit("operating.speed", -1.0)
    assert app.design is before
    assert app.edit({"operating.speed": 20.0}).operating.speed == 20.0


def test_bad_designs_raise_before_any_widget_exists():
    with pytest.raises(TreadexError, match=r"^design: expected a Design, got 'summer'$"):
        dashboard.designer("summer")
    with pytest.raises(TreadexError, match=r"^footprint\.width: 170 mm is wider than the tread \(160 mm\)$"):
        dashboard.designer(Design().replace({"footprint.width": 0.17}))


def test_the_served_page_is_built_through_the_designer():
    template = create_app()
    assert isinstance(template.session.state.design, Design)
    assert template.sidebar.objects[0] is template.session.sidebar[0]
    status, _, tabs = template.session.main
    assert template.main.objects[0] is status and template.main.objects[2] is tabs


def test_a_single_tab_inline_shows_that_simulation():
    simulation = simulate(COARSE, warn=False)
    view = dashboard.views.spectra(simulation)
    assert isinstance(view, dashboard.views.SpectraView)
    assert view.design is COARSE and view.run is simulation.run  # the cached stages: nothing rolled again
    assert isinstance(dashboard.views.tread(simulation), dashboard.views.TreadView)
    with pytest.raises(TreadexError, match=r"^simulation: expected a Simulation"):
        dashboard.views.histories(COARSE)
