"""Plots keep their sizing across updates (a flip re-lays out the page, and broke it once)."""

import pytest
from bokeh.models import Plot

#: Panel's Tabulator calls DataFrame.reset_index(inplace=True), deprecated in pandas 3.1; not ours to fix
TABULATOR_RESET_INDEX = "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"


@pytest.mark.filterwarnings(TABULATOR_RESET_INDEX)
def test_every_tab_keeps_its_plot_sizing_through_an_update_and_a_units_switch(served_app):
    doc, template, tabs = served_app
    state = template.state

    def sizing():
        return sorted((m.title.text.split(" ")[0], m.sizing_mode, m.frame_width, m.frame_height)
                      for m in doc.models if isinstance(m, Plot) and m.title is not None)

    for active in range(4):  # Tread, Footprint, Histories, Spectra
        tabs.active = active
        before = sizing()
        assert before, f"tab {active} draws no plot"
        state.road.seed += 1
        state.operating.speed += 1
        state.units = "US" if state.units == "SI" else "SI"
        assert sizing() == before, f"tab {active}"


def test_a_collapsed_card_renders_its_content_when_first_opened():
    import panel as pn

    from dashboard.sidebar import collapsed_card

    content = pn.pane.Markdown("advanced settings")
    card = collapsed_card(content, "Advanced")
    assert card.collapsed and list(card.objects) == []  # no widget models on the page yet
    card.collapsed = False
    assert list(card.objects) == [content]
    card.collapsed = True
    card.collapsed = False
    assert list(card.objects) == [content]  # opened once, kept


@pytest.mark.filterwarnings(TABULATOR_RESET_INDEX)
def test_a_new_road_or_step_on_the_footprint_tab_changes_no_model_graph(served_app, model_graph_walks):
    """Bokeh walks the page's whole model graph after a graph change (30-60 ms); a new road must not cause one."""
    doc, template, tabs = served_app
    state = template.state
    tabs.active = 1  # Footprint
    # a text pane's first update after rendering re-sets its stylesheets (Panel), one walk each
    state.road.seed += 1
    template.views["Footprint"].step = 10
    walks = model_graph_walks
    walks.clear()
    revision = state.revision
    state.road.seed += 1
    template.views["Footprint"].step = 30
    assert state.revision == revision + 1 and walks == []
    tabs.active = 2  # Histories: HoloViews redraws, batched under one freeze
    walks.clear()
    state.road.seed += 1
    assert len(walks) == 1


@pytest.mark.filterwarnings(TABULATOR_RESET_INDEX)
@pytest.mark.parametrize("units, pressure", [("SI", "kPa"), ("US", "psi")])
def test_every_tab_puts_legends_outside_the_data_and_pressures_in_kpa_or_psi(served_app, units, pressure):
    from bokeh.models import ColorBar, Legend

    from dashboard.plots import TITLE_SIZE

    doc, template, tabs = served_app
    state = template.state
    state.units = units
    assert state.solve_mechanics()  # the Tread mechanics tab's figures (a served page solves on load)
    labels = []
    for active in range(len(tabs)):
        tabs.active = active
        plots = [m for m in doc.models if isinstance(m, Plot)]
        for plot in plots:
            inside = [r for r in plot.center if isinstance(r, Legend) and r.items]
            assert not inside, f"tab {active}: the legend of {plot.title.text!r} lies on the data"
            labels += [axis.axis_label for axis in plot.yaxis] + [bar.title for bar in plot.select(ColorBar)]
            # set on the plot, not left to a theme that plots drawn after the first render do not get
            assert plot.title is None or plot.title.text_font_size == TITLE_SIZE, plot.title.text
    starts = ("P [", "R [", "P_avg [", "−σ_yy [", "vertical stress [")
    pressures = [str(label) for label in labels if str(label).startswith(starts)]
    assert {start for start in starts if any(p.startswith(start) for p in pressures)} == set(starts), pressures
    assert all(label.endswith(f"[{pressure}]") for label in pressures), pressures
