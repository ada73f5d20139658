"""Views without a browser: set view params or fire their streams, check what they draw or do."""

import holoviews as hv
import numpy as np
import pytest
from bokeh.events import Tap
from bokeh.models import ColorBar

from core.units import MILLIMETRE, PSI
from dashboard.state import AppState
from dashboard.views import DynamicsView, FootprintView, HistoryView, RegionTable, SpectraView, TreadView, status_html

KPA = 1e3  #: the SI display unit of pressure [Pa]


@pytest.fixture(scope="module")
def state():
    return AppState()


def test_tapping_the_tread_image_picks_the_groove_under_the_point(state):
    view = TreadView(state)
    view.tap.event(x=40.0, y=15.0)  # mm across, mm along: groove 1 of summer-4rib
    assert state.selected_region == 1
    view.tap.event(x=20.0, y=2.0)
    assert state.selected_region is None


def test_tapping_the_p_map_adds_a_probe_at_that_element():
    state = AppState()
    view = FootprintView(state)
    fp = state.footprint_result
    row, col = 10, 30
    x = (fp.shape[0] / 2 - row - 0.5) * fp.dx / MILLIMETRE
    y = (col + 0.5 - fp.shape[1] / 2) * fp.dy / MILLIMETRE
    figure = view.p_map.figure
    figure._trigger_event(Tap(figure, x=y, y=x))  # as Bokeh delivers a tap; plot x is lateral, plot y is forward
    assert state.run.result.setup.probes == ((row, col),)
    assert len(view.p_map.figure.renderers) == 2  # the P map now marks the probe
    history = HistoryView(state)
    assert "probe 10,30" in history.param.zones.objects and "probe 10,30" in history.zones


def test_the_player_steps_through_the_run(state):
    view = FootprintView(state)
    assert view.param.step.bounds == (0, state.run.kinematics.steps - 1)
    view.step = 100
    frame = view._p_map(state.run, "SI", 100, False)
    image = frame if isinstance(frame, hv.Image) else frame.get(0)
    # dimension_values runs bottom-up; flipped, row 0 (leading edge) is the top row of the frame, in kPa
    np.testing.assert_allclose(image.dimension_values(2, flat=False)[::-1], state.run.result.frame(100) / KPA,
                               rtol=1e-6)


def _shown_pressure(view):
    """The P map's pixels as the page draws them, row 0 = leading edge, in display units."""
    renderer = view.p_map.figure.renderers[0]
    return np.asarray(renderer.data_source.data["image"][0])[::-1]


def test_the_footprint_maps_follow_steps_and_roads_in_place_and_redraw_for_units():
    state = AppState()
    view = FootprintView(state)
    figures = (view.p_map.figure, view.r_map.figure, view.g_map.figure)
    view.step = 40
    np.testing.assert_allclose(_shown_pressure(view), state.run.result.frame(40) / KPA, rtol=1e-6)  # kPa
    assert view.p_map.figure.select_one(ColorBar).title == "P [kPa]"
    assert "step 40" in view.p_map.figure.title.text and "step 40" in view.r_map.figure.title.text
    road = state.run.result.setup.R_road.copy()
    state.road.seed += 1
    assert not np.array_equal(state.run.result.setup.R_road, road)
    np.testing.assert_allclose(_shown_pressure(view), state.run.result.frame(40) / KPA, rtol=1e-6)
    assert (view.p_map.figure, view.r_map.figure, view.g_map.figure) == figures  # updated in place
    state.units = "US"
    assert all(live.redraws == 2 for live in (view.p_map, view.r_map, view.g_map))
    assert view.p_map.figure.select_one(ColorBar).title == "P [psi]"
    np.testing.assert_allclose(_shown_pressure(view), state.run.result.frame(40) / PSI, rtol=1e-6)


def test_the_footprint_notes_check_the_equilibrium_of_the_step_shown(state):
    view = FootprintView(state)
    view.step = 25
    setup = state.run.result.setup
    error = abs(state.run.result.frame(25).sum() * setup.area - setup.load) / setup.load
    assert error < 1e-12  # round-off: the notes state the bound, whose digits would differ between machines
    assert "Equilibrium at step 25: |ΣP·A − F|/F < 1e-12" in view._notes(state.run, 25)


def test_a_hidden_footprint_tab_draws_its_maps_when_first_shown_and_then_follows():
    state = AppState()
    view = FootprintView(state, shown=False)
    assert view.p_map.figure is None and view.g_map.figure is None  # a session need not draw an unopened tab
    state.road.seed += 1
    assert view.p_map.figure is None
    view.shown = True
    assert all(live.redraws == 1 for live in (view.p_map, view.r_map, view.g_map))

    def road_map():
        return np.asarray(view.r_map.figure.renderers[0].data_source.data["image"][0])[::-1]  # row 0 leading

    view.step = 30
    before = road_map()
    view.step = 31
    after = road_map()
    # one step later the road has moved one row back through the patch (leading edge row 0 -> trailing)
    contact = state.run.footprint.mask.astype(bool)
    both = contact[:-1] & contact[1:]
    assert np.abs(before).max() > 0
    np.testing.assert_allclose(after[1:][both], before[:-1][both], rtol=1e-6)
    view.shown = False
    view.step = 45  # a playing Player steps on while the tab is hidden
    assert "step 31" in view.p_map.figure.title.text
    view.shown = True
    assert "step 45" in view.p_map.figure.title.text and "step 45" in view.r_map.figure.title.text


def test_every_spectrum_kind_draws(state):
    view = SpectraView(state)
    for kind in view.param.kind.objects:
        for weighted in (False, True):
            element = view._plot(state.run, "SI", "leading", kind, weighted, "hann", 5)
            assert isinstance(element, (hv.Overlay, hv.Bars))
    marks = view.markers(state.run.kinematics.nyquist)
    assert marks["pitch harmonics"][0] == pytest.approx(state.run.pitch_frequency)
    assert len(marks["pitch harmonics"]) == view.harmonics
    assert marks["Nyquist"] == [state.run.kinematics.nyquist]
    assert marks["tread natural frequency (quasi-static limit)"] == [state.run.tread_natural_frequency]
    view.harmonics = 0
    assert "pitch harmonics" not in view.markers(state.run.kinematics.nyquist)
    view.harmonics = 5


def test_the_spectrum_legend_lies_below_the_data(state):
    view = SpectraView(state)
    element = view._plot(state.run, "SI", "leading", "amplitude", False, "hann", 5)
    figure = hv.render(element)
    assert figure.legend and all(legend in figure.below for legend in figure.legend)
    assert not any(legend in figure.center for legend in figure.legend)


@pytest.mark.filterwarnings(
    # Panel's Tabulator calls DataFrame.reset_index(inplace=True), deprecated in pandas 3.1; not ours to fix
    "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"
)
def test_region_table_edit_sets_the_ratio_and_rejects_bad_values():
    state = AppState()
    table = RegionTable(state)
    frame = table.table.value
    assert list(frame.columns) == ["id", "area", "width", "ratio", "T"]
    assert frame["area"].iloc[0] == pytest.approx(state.tread_result.regions.regions[0].area_m2 / MILLIMETRE**2)

    class Edit:
        column, row = "ratio", 0
        value = 0.5

    table._edited(Edit)
    assert table.table.value["ratio"].iloc[0] == 0.5
    assert table.table.value["T"].iloc[0] == pytest.approx(state.tread_result.regions.regions[0].t, abs=1e-4)
    Edit.value = 3.0
    table._edited(Edit)
    assert state.last_error == "region 1 ratio: must lie in [0, 1], got 3.0"
    assert table.table.value["ratio"].iloc[0] == 0.5  # the table shows the ratio in force again


@pytest.mark.filterwarnings(
    "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"
)
def test_region_table_follows_a_new_tread_and_units_changed_together():
    state = AppState()
    table = RegionTable(state)
    project = state.design.replace({"units": "US", "tread.pattern": "block-tiebar"}).to_json()
    assert state.open_project("tiebar.treadex.json", project.encode())
    assert table.titles()["width"] == "width [in]" and table.table.titles["width"] == "width [in]"
    assert len(table.table.value) == len(state.tread_result.regions)
    widths = [round(r.width_m / 0.0254, 4) for r in state.tread_result.regions.regions]
    assert table.table.value["width"].tolist() == widths


def test_dynamics_calculator_reproduces_the_papers_example(state):
    text = DynamicsView(state)._table()
    assert "55.867 m/s" in text  # the paper: 2,200 in/s (55.9 m/s)
    for row in ("| Time step t = (L/C)/32 (Eq. 3) | 0.0125 ms |", "| Frequency resolution 1/(N t) | 625 Hz |",
                "| Nyquist 1/(2t) | 40000 Hz |", "| Spectral lines N/2 | 64 |",
                "| Rod mode 1: (2n−1)·C/(4h) | 1832.9 Hz |"):
        assert row in text  # the paper: 0.0125 ms, 625 Hz bands, 40 kHz, 64 lines, 1,833 Hz
    state.units = "US"
    assert "in/s" in DynamicsView(state)._table()
    state.units = "SI"
    state.dynamics.modulus = 7.17  # MPa: twice the paper's 520 psi (3.585 MPa), so C grows by √2
    assert state.design.calculator.modulus == pytest.approx(7.17e6)
    assert f"{55.867 * np.sqrt(7.17e6 / (520 * PSI)):.5g} m/s" in DynamicsView(state)._table()


def test_status_line_carries_the_result(state):
    html = status_html(state)
    peak, tone = state.run.dominant_peak("leading"), state.run.pitch_tone("leading")
    assert f'data-revision="{state.revision}"' in html
    assert f'data-peak="{peak.frequency:.6g}"' in html and f'data-pitch-hz="{tone.frequency:.6g}"' in html
    assert f"leading-zone peak {peak.frequency:.1f} Hz" in html
    assert f"pitch tone {tone.frequency:.1f} Hz at {tone.amplitude:.3g} N" in html
    assert 'data-units="SI"' in html and 'data-error=""' in html


def test_mechanics_tab_draws_the_fe_figures():
    from dashboard.views import MechanicsView

    state = AppState()
    view = MechanicsView(state)
    state.mechanics.param.update(element_size=0.5, steps=64)
    assert state.solve_mechanics()  # the watcher redraws the tab
    panes = view._plots.objects
    assert len(panes) == 7  # mesh, carcass line, single block, histories, FRF magnitude and phase, notes
    carcass = panes[1].object
    rib = state.mechanics_result.rib
    assert f"rib factor {rib.rib_factor:.3f}" in carcass.opts.get().kwargs.get("title", "") or any(
        f"rib factor {rib.rib_factor:.3f}" in str(el.opts.get().kwargs.get("title", "")) for el in carcass
    )
    magnitude = panes[4].object
    rod_lines = [el for el in magnitude if isinstance(el, hv.VLine)]
    assert rod_lines and rod_lines[0].data == pytest.approx(state.mechanics_result.frf.rod_frequency)
    assert f"Rib factor **{rib.rib_factor:.3f}**" in panes[6].object
    for pane in panes[1:6]:  # every legend outside the data; pressures in kPa
        figure = hv.render(pane.object)
        assert not any(legend in figure.center for legend in figure.legend)
    assert "[kPa]" in hv.render(panes[3].object).yaxis[0].axis_label
    state.units = "US"  # the tab redraws in the new units
    assert view._plots.objects[3] is not panes[3]
    assert "[psi]" in hv.render(view._plots.objects[3].object).yaxis[0].axis_label


@pytest.mark.parametrize("units", ["SI", "US"])
def test_global_histories_draw_the_run_in_display_units(state, units):
    from dashboard import plots
    from dashboard import units as du

    result = state.run.result
    p_avg = plots.global_history(state.run, units, "p_avg")
    np.testing.assert_allclose(p_avg.dimension_values(1), du.from_si(units, "pressure", result.p_avg))
    np.testing.assert_allclose(p_avg.dimension_values(0), result.time)
    cop = plots.global_history(state.run, units, "cop")
    np.testing.assert_allclose(cop.get(0).dimension_values(1), du.from_si(units, "small_length", result.cop_x))
    moments = plots.global_history(state.run, units, "moments")
    np.testing.assert_allclose(moments.get(1).dimension_values(1), du.from_si(units, "moment", result.rolling_moment))
    assert du.label(units, "moment") in hv.Store.lookup_options("bokeh", moments.get(1), "plot").kwargs["ylabel"]


def test_the_history_tab_holds_one_dynamic_plot_per_history(state):
    import panel as pn

    view = HistoryView(state)
    panes = [o for o in view.__panel__().objects if isinstance(o, pn.pane.HoloViews)]
    assert len(panes) == 4 and all(isinstance(p.object, hv.DynamicMap) for p in panes)  # zones + P_avg, CoP, moments
    titles = [hv.Store.lookup_options("bokeh", p.object[()], "plot").kwargs.get("title") for p in panes[1:]]
    assert titles == ["Average pressure P_avg (Eq. 8)", "Centre of pressure", "Moments about the patch centre"]


def test_a_second_sessions_page_load_solve_is_the_cached_solution():
    from dashboard.views import MechanicsView

    first, second = AppState(), AppState()
    for state in (first, second):
        state.mechanics.param.update(element_size=0.6, steps=32)  # coarse: a quick solve
    views = [MechanicsView(first), MechanicsView(second)]
    assert views[0].solve()  # as pn.state.onload runs it when a page has loaded (unserved: to its end)
    assert views[1].solve()
    assert first.mechanics_result is not None and second.mechanics_result is first.mechanics_result
    assert len(views[1]._plots.objects) == 7 and not views[1].solve_button.disabled


@pytest.mark.filterwarnings(
    "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"
)
def test_the_tread_image_keeps_the_physical_aspect_of_each_pattern(served_app):
    from bokeh.models import Plot

    doc, template, tabs = served_app
    state = template.state
    view = template.views["Tread"]

    def frame():
        plot = next(m for m in doc.models if isinstance(m, Plot) and m.title is not None
                    and m.title.text.startswith("Tread image"))
        return plot.frame_width / plot.frame_height

    assert frame() == pytest.approx(160 / 30, rel=0.02)
    first = view._panes[0].object
    state.operating.speed = 90.0  # the same image: the same plot
    assert view._panes[0].object is first
    state.tread.pattern = "variable-pitch"  # 160 mm × 90 mm
    assert view._panes[0].object is not first
    assert frame() == pytest.approx(160 / 90, rel=0.02)
    view.tap.event(x=50.0, y=45.0)  # the new map's taps reach the state: a groove of variable-pitch
    assert state.selected_region == 1
    with state.hold():  # a band of one 30 mm image: the T and IT maps show its 30 rows, 160 mm wide
        state.tread.pattern = "summer-4rib"
        state.tread.band = "image"
        state.operating.revolutions = 6.0  # 180 mm: more than a patch passage
    assert state.design.tread.band == "image" and state.tread_result.pattern.shape[0] == 30, state.last_error
    t_map = next(m for m in doc.models if isinstance(m, Plot) and m.title is not None
                 and m.title.text.startswith("T (Eq. 4-7)"))
    assert t_map.frame_width / t_map.frame_height == pytest.approx(160 / 30, rel=0.02)


def _figure(dynamic_map):
    """The Bokeh figure HoloViews draws of a DynamicMap now, and its plot (to follow updates)."""
    plot = hv.renderer("bokeh").get_plot(dynamic_map)
    return plot.state, plot


def test_the_band_levels_and_the_spectra_are_drawn_by_plots_of_their_own(state):
    from bokeh.models import FactorRange, LogAxis

    view = SpectraView(state)
    assert view.pane.object is view._curves
    view.kind = "1/3 octave"
    assert view.pane.object is view._bands
    bands, _ = _figure(view.pane.object)
    assert isinstance(bands.x_range, FactorRange) and "1/3-octave levels of zone leading" in bands.title.text
    assert len(bands.x_range.factors) >= 10
    view.kind = "PSD"
    assert view.pane.object is view._curves and view.spectrum_kind == "PSD"
    curves, _ = _figure(view.pane.object)
    assert isinstance(curves.xaxis[0], LogAxis) and curves.title.text.startswith("PSD of zone leading")
    view.kind = "1/3 octave"  # the curve plot keeps the last spectrum kind chosen
    assert view.spectrum_kind == "PSD"


def test_the_tread_image_has_the_same_layers_with_and_without_a_picked_groove(state):
    from dashboard import plots

    unpicked = plots.tread_image(state.tread_result, "SI")
    picked = plots.tread_image(state.tread_result, "SI", selected=1)
    assert [type(layer) for layer in unpicked] == [type(layer) for layer in picked]
    assert isinstance(picked.get(4), hv.Labels)  # the ids are drawn last: above the pick
    pick = picked.get(3).dimension_values(2, flat=False)[::-1]
    stride = plots._stride(state.tread_result.pixel_t.shape)
    np.testing.assert_array_equal(pick == 1, state.tread_result.regions.labels[::stride, ::stride] == 1)
    assert not unpicked.get(3).dimension_values(2).any()
    assert "· tap a groove" in hv.Store.lookup_options("bokeh", picked, "plot").kwargs["title"]
    report = plots.tread_image(state.tread_result, "SI", interactive=False)
    assert "tap" not in hv.Store.lookup_options("bokeh", report, "plot").kwargs["title"]


def test_the_zone_history_plot_follows_a_new_load_and_a_zone_added_later():
    state = AppState()
    view = HistoryView(state)
    figure, plot = _figure(view._layout.objects[1].object)

    def top():
        return max(np.max(values) for name, values in state.run.result.zone_force.items() if name in view.zones)

    assert figure.y_range.end >= top()
    first_top = figure.y_range.end
    state.operating.load = 12000.0
    plot.refresh()
    assert figure.y_range.end >= top() > first_top  # the first drawing's range would cut the new curves
    view.zones = [*view.zones, "band_1"]
    plot.refresh()
    assert figure.y_range.end >= top()


def test_mechanics_tab_solves_the_finite_strain_model_through_the_job_runner():
    from dashboard.views import MechanicsView

    state = AppState()
    view = MechanicsView(state)
    state.mechanics.param.update(element_size=1.016, steps=32, model="finite-strain", friction=0.0, compression=0.05)
    assert state.design.mechanics.model == "finite-strain" and state.design.mechanics.friction == 0.0
    assert view.solve()  # a job of the session's runner (unserved: run to its end)
    result = state.mechanics_result
    assert result.static_model == "finite strain, μ = 0, 5 % compression"
    assert "Static model: finite strain, μ = 0, 5 % compression" in view._plots.objects[6].object
    assert result.single.edge_to_centre_ratio > 1.0  # frictionless on the 0.08 in undertread (linear slip: 1.08)
