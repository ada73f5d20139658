"""The Sweep tab without a browser: sweeps of the design in force, their line, heatmap and Campbell figures,
failed points, Cancel, the dataset download, bad input refused with the last result kept, and its two parts.

Every sweep runs at 2 mm elements (a roll costs some 0.3 s) and in this process (*Workers* 1).
"""

import importlib
import warnings

import holoviews as hv
import numpy as np
import pytest

from core.errors import TreadexWarning
from core.simulation import simulate
from core.sweep import read_dataset
from dashboard.views.sweep import HARMONICS, SweepView

sweep_module = importlib.import_module("dashboard.views.sweep")  # dashboard.views.sweep: the inline tab's function


@pytest.fixture
def view(coarse_state):
    return SweepView(coarse_state)


def _sweep(view, first, values, second=None, second_values=None):
    """Set the form as a designer does (a parameter, then its values) and run the sweep to its end."""
    view.form.first = first
    view.form.first_values = values
    if second is not None:
        view.form.second = second
        view.form.second_values = second_values
    return view.start()  # no server: the sweep runs to its end here


def _simulate(design):
    """A design's simulation: its band is not set (the paper's 2,500 Hz, unchecked), so it gives no warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", TreadexWarning)
        return simulate(design)


def _layers(overlay, kind):
    return [layer for layer in overlay if isinstance(layer, kind)]


def _quad_value(element, x, y, column):
    """The value that the drawn QuadMesh shows at data point (x, y): the quad of the Bokeh figure holding it."""
    from bokeh.models import Quad

    figure = hv.render(element)
    [renderer] = [r for r in figure.renderers if isinstance(r.glyph, Quad)]
    data = {k: np.asarray(v) for k, v in renderer.data_source.data.items()}
    inside = (data["left"] < x) & (x < data["right"]) & (data["bottom"] < y) & (y < data["top"])
    assert inside.sum() == 1, f"{inside.sum()} quads hold ({x}, {y})"
    return float(data[column][inside][0])


def test_a_seed_sweep_draws_the_metric_against_the_seed_from_the_design_in_force(view):
    view.metric = "dominant_frequency"
    assert _sweep(view, "road.seed", "1,2,3") is True
    dataset = view.dataset
    assert list(dataset["status"].values) == ["ok"] * 3
    assert "**Done**: 3 of 3 points ok" in view.status.object and view.state.messages == []
    curve = _layers(view.metric_pane.object, hv.Curve)[0]
    assert curve.dimension_values(0).tolist() == [1.0, 2.0, 3.0]
    # seed 1 is the design in force: its point is the status line's dominant line; seed 3 a design of its own
    expected = [view.state.run.dominant_peak("leading").frequency, None,
                _simulate(view.state.design.replace("road.seed", 3)).run.dominant_peak("leading").frequency]
    drawn = curve.dimension_values(1)
    assert drawn[0] == pytest.approx(expected[0], rel=1e-12) and drawn[2] == pytest.approx(expected[2], rel=1e-12)
    assert drawn[0] != drawn[2]  # the seed changes the road: the line is not flat
    assert not view.campbell_pane.visible  # no speed axis, no Campbell diagram
    hv.render(view.metric_pane.object)  # it draws
    view.metric = "p_avg_range"  # another metric of the same sweep: drawn in kPa, no new sweep
    assert view.dataset is dataset
    p_avg = _layers(view.metric_pane.object, hv.Curve)[0]
    assert p_avg.dimension_values(1) == pytest.approx(dataset["p_avg_range"].values / 1e3, rel=1e-12)
    assert p_avg.get_dimension("metric").label == "p_avg_range [kPa]"


def test_the_dataset_downloads_as_netcdf_with_the_sweeps_values(view, tmp_path):
    assert view.download.disabled  # nothing to download before a sweep
    _sweep(view, "operating.load_n", "3000,5000")
    assert not view.download.disabled
    path = tmp_path / "sweep.nc"
    path.write_bytes(view._netcdf().getvalue())
    saved = read_dataset(path)
    assert saved["operating.load_n"].values.tolist() == [3000.0, 5000.0]
    assert saved["p_avg_range"].values == pytest.approx(view.dataset["p_avg_range"].values, rel=1e-12)
    assert saved.attrs["base_design_key"] == view.state.design.key


def test_a_speed_sweep_draws_the_campbell_diagram_with_the_pitch_harmonics(view):
    assert _sweep(view, "operating.speed_kmh", "60:100:3") is True
    assert "amplitude" in view.dataset  # a speed sweep keeps the spectra
    assert view.campbell_pane.visible and not view.campbell_select.visible
    overlay = view.campbell_pane.object
    [mesh] = _layers(overlay, hv.QuadMesh)
    orders = _layers(overlay, hv.Curve)
    assert len(orders) == HARMONICS
    # the design in force rolls at 80 km/h: h times its pitch frequency there, and in proportion to V elsewhere
    pitch_80 = view.state.run.pitch_frequency
    assert view.state.design.operating.speed == pytest.approx(80 / 3.6)
    for h, line in enumerate(orders, start=1):
        assert line.dimension_values(0).tolist() == [60.0, 80.0, 100.0]
        assert line.dimension_values(1) == pytest.approx([h * pitch_80 * v / 80 for v in (60, 80, 100)], rel=1e-12)
    # orientation: the quad drawn at (100 km/h, the pitch line there) holds that point's level
    amplitude = view.dataset["amplitude"].sel({"operating.speed_kmh": 100.0, "zone": "leading"})
    frequency = amplitude["frequency"].values
    j = int(np.argmin(np.abs(frequency - pitch_80 * 100 / 80)))
    level = 20 * np.log10(float(amplitude.values[j]) / np.sqrt(2))
    assert _quad_value(mesh, 100.0, frequency[j], "level") == pytest.approx(level, rel=1e-9)
    other = 20 * np.log10(float(view.dataset["amplitude"].sel(
        {"operating.speed_kmh": 60.0, "zone": "leading"}).values[j]) / np.sqrt(2))
    assert _quad_value(mesh, 60.0, frequency[j], "level") == pytest.approx(other, rel=1e-9)
    assert other != pytest.approx(level, abs=0.5)  # the two speeds differ there: the test can see a flip
    hv.render(overlay)


def test_two_parameters_give_a_heatmap_and_a_campbell_diagram_at_each_value_of_the_other(view):
    view.metric = "overall_level"
    assert _sweep(view, "road.seed", "1,2", "operating.speed_kmh", "60,100") is True
    dataset = view.dataset
    mesh = view.metric_pane.object
    assert isinstance(mesh, hv.QuadMesh)
    for seed in (1, 2):
        for speed in (60.0, 100.0):
            expected = float(dataset["overall_level"].sel({"road.seed": seed, "operating.speed_kmh": speed}))
            assert _quad_value(mesh, seed, speed, "metric") == pytest.approx(expected, rel=1e-12)
    assert view.campbell_select.visible and view.param.campbell_at.objects == [1, 2]
    first = view.campbell_pane.object
    assert first.opts.get().kwargs["title"].endswith("at road.seed = 1")
    view.campbell_at = 2
    second = view.campbell_pane.object
    assert second.opts.get().kwargs["title"].endswith("at road.seed = 2")
    levels = [_layers(o, hv.QuadMesh)[0].dimension_values(2) for o in (first, second)]
    assert not np.allclose(levels[0], levels[1], equal_nan=True)  # the other road's diagram


def test_failed_points_are_counted_named_and_marked(view):
    assert _sweep(view, "footprint.width_mm", "120,200,150") is True
    status = view.dataset["status"].values.tolist()
    assert status[0] == status[2] == "ok" and status[1].startswith("failed: ")
    text = view.status.object
    assert "2 of 3 points ok, 1 failed (first: footprint\\.width\\: 200 mm is wider than the tread" in text
    [marks] = _layers(view.metric_pane.object, hv.VLines)
    assert marks.dimension_values(0).tolist() == [200.0]
    assert np.isnan(view.dataset["overall_level"].values[1])


def test_cancel_stops_the_sweep_and_keeps_the_points_it_ran(view, monkeypatch):
    real = sweep_module.run_sweep

    def pressed_after_the_first_point(*args, progress, **options):
        def reported(done, total):
            progress(done, total)
            if done == 1:
                view.cancel_button.clicks += 1  # the designer presses Cancel

        return real(*args, progress=reported, **options)

    monkeypatch.setattr(sweep_module, "run_sweep", pressed_after_the_first_point)
    assert _sweep(view, "road.seed", "1,2,3") is True  # one roll per seed: Cancel stops before the second
    assert view.dataset["status"].values.tolist() == ["ok", "not run", "not run"]
    assert "**Cancelled**: 1 of 3 points ok, 2 not run" in view.status.object
    assert not view.running and not view.run_button.disabled and view.cancel_button.disabled


@pytest.mark.parametrize("edit, message", [
    ({"first": "road.seed", "first_values": "1:3:x"}, "road.seed: 'x' in '1:3:x' is not a number"),
    ({"first": "road.seed", "first_values": "1.5"}, "road.seed: expected whole numbers, got '1.5'"),
    ({"first": "operating.load_n", "first_values": ""}, "operating.load_n: no values given"),
    ({"first": "operating.speed_kmh", "first_values": "1:300:201"}, "sweep: 201 points; the app runs at most 200"),
    ({"first": "road.seed", "first_values": "1:20:20", "second": "operating.load_n",
      "second_values": "3000:5000:11"}, "sweep: 220 points"),
    ({"first": "road.seed", "first_values": "1,2", "second": "road.seed", "second_values": "3,4"},
     "vary: road.seed is swept twice"),
    ({"workers": 0}, "Workers: 0 refused: it must be between 1 and"),
    ({"workers": None}, "Workers: None refused"),
])
def test_bad_input_is_refused_aloud_and_the_last_result_stays(view, edit, message):
    _sweep(view, "operating.speed_kmh", "60,100")
    dataset, plot, text = view.dataset, view.metric_pane.object, view.status.object
    for name, value in edit.items():  # one at a time, in order: choosing a parameter resets its values
        setattr(view.form, name, value)
    assert view.start() is False
    state = view.state
    assert message in state.last_error and state.messages[-1] == state.last_error
    assert view.dataset is dataset and view.metric_pane.object is plot and view.status.object == text
    assert not view.running and not view.run_button.disabled


def test_each_part_of_the_tab_draws_only_while_it_shows(view):
    state = view.state
    assert view.sweep_shown and not view.compare.shown  # the Sweep part first
    view.parts.active = 1  # the Compare part
    assert view.compare.shown and not view.sweep_shown
    state.pin_baseline()
    assert view.compare.baseline is state.baseline
    view.parts.active = 0
    state.operating.load = 5000.0  # while the Compare part is hidden it keeps its last design
    assert view.compare.design is not state.design
    view.form.first = "road.seed"
    view.form.first_values = "1,2"
    view.parts.active = 1
    assert view.compare.design is state.design  # caught up when shown
    assert view.start() is True  # the sweep ends while its part is hidden: drawn when it shows
    assert view.dataset is None and view.status.object.startswith("Running")
    view.parts.active = 0
    assert view.dataset is not None and "**Done**: 2 of 2 points ok" in view.status.object


def test_choosing_a_parameter_offers_its_values_and_the_tab_is_in_the_app():
    from dashboard.app import TABS
    from dashboard.views.sweep import PARAMETERS, SweepForm

    form = SweepForm()
    form.first = "compound.modulus_mpa"
    assert form.first_values == PARAMETERS["compound.modulus_mpa"]
    form.second = "road.seed"
    assert form.second_values == PARAMETERS["road.seed"]
    names = list(TABS)
    assert names.index("Sweep") == names.index("Pitches") + 1 and "Compare" not in names  # a part of Sweep


def test_a_belt_response_metric_is_swept_when_chosen(view):
    from core.simulation import respond

    view.metric = "overall_level"
    _sweep(view, "road.seed", "1,2")
    assert "overall_velocity_level" not in view.dataset  # not asked for: no belt computed
    view.metric = "overall_velocity_level"
    plot = view.metric_pane.object
    assert plot.label == "" and "Run the sweep again" in plot.opts.get().kwargs["title"]
    _sweep(view, "road.seed", "1,2")
    levels = view.dataset["overall_velocity_level"].values
    _, response = respond(view.state.design.replace("road.seed", 2), warn=False)
    assert levels[1] == pytest.approx(response.overall_velocity_level, rel=1e-12) and levels[0] != levels[1]
    curve = _layers(view.metric_pane.object, hv.Curve)[0]
    assert curve.dimension_values(1) == pytest.approx(levels, rel=1e-12)
