"""The Footprint tab's side-by-side R of the two contact models: core's numbers, in display units, kept or cleared."""

import holoviews as hv
import numpy as np
import pytest

from core.errors import TreadexError
from core.simulation import Simulation
from dashboard import units as du
from dashboard.views.footprint import FootprintView


@pytest.fixture
def view(coarse_state):
    view = FootprintView(coarse_state).contact
    assert view.start()  # unserved: the solve runs to its end first
    return view


def test_it_shows_cores_comparison_of_the_design_in_force(view, coarse_state):
    expected = coarse_state.simulation.contact_comparison
    assert view.comparison is expected  # the design's stage, from the shared cache
    figures = expected.figures(coarse_state.design.operating.load)
    table = view.table.object
    assert list(table.columns) == ["Winkler bedding", "elastic half-space"]
    for model, column in (("winkler", "Winkler bedding"), ("halfspace", "elastic half-space")):
        assert float(table.loc["contact [% of the patch]", column]) == pytest.approx(
            100 * figures[model]["contact_fraction"], rel=1e-3)
        assert float(table.loc["R largest [kPa]", column]) == pytest.approx(figures[model]["r_max_kpa"], rel=1e-3)
        assert float(table.loc["load R carries [N]", column]) == pytest.approx(figures[model]["texture_load_n"],
                                                                               rel=1e-3)
    assert float(table.loc["solver iterations", "elastic half-space"]) == expected.halfspace.iterations > 0


def test_both_maps_are_drawn_on_one_colour_range(view):
    c = view.comparison
    images = [pane.object for pane in view.panes.values()]
    assert [type(image) for image in images] == [hv.Image, hv.Image]
    for image, pressure in zip(images, (c.winkler, c.halfspace)):
        shown = np.flipud(image.dimension_values(2, flat=False))  # HoloViews' rows run upwards: row 0 leading
        np.testing.assert_allclose(shown, pressure.R / 1e3, rtol=1e-6, atol=1e-3)
        low, high = hv.Store.lookup_options("bokeh", image, "plot").kwargs["clim"]
        assert low == 0 and high == pytest.approx(max(c.winkler.R.max(), c.halfspace.R.max()) / 1e3, rel=1e-12)


def test_the_table_follows_the_unit_switch(view, coarse_state):
    si = float(view.table.object.loc["R largest [kPa]", "elastic half-space"])
    coarse_state.units = "US"
    us = float(view.table.object.loc["R largest [psi]", "elastic half-space"])
    assert us == pytest.approx(si * 1e3 / du.factor("US", "pressure"), rel=1e-3)


def test_a_speed_keeps_the_comparison_and_a_new_road_clears_it(view, coarse_state):
    kept = view.comparison
    coarse_state.edit({"operating.speed": 30.0})
    assert view.comparison is kept and view.maps.visible
    coarse_state.edit({"road.seed": 7})
    assert view.comparison is None and not view.maps.visible and not view.table.visible
    assert view.status.object.startswith("The bedding's R beside the half-space's")


def test_a_refused_comparison_keeps_the_design_and_says_why(coarse_state, monkeypatch):
    def refused(simulation, name, **kwargs):
        raise TreadexError("P_avg: is -3 kPa < 0 at step 0")

    monkeypatch.setattr(Simulation, "stage", refused)
    view = FootprintView(coarse_state).contact
    design = coarse_state.design
    view.start()
    assert coarse_state.messages[-1] == "P_avg: is -3 kPa < 0 at step 0"
    assert view.comparison is None and coarse_state.design is design and not view.button.disabled
