"""Settings widgets follow the SI/US switch (labels, bounds, values) and write edits back."""

import panel as pn
import param
import pytest

from dashboard.forms import SettingsForm
from dashboard.settings import MechanicsSettings, OperatingSettings, RoadSettings
from dashboard.units import from_si, to_si


@pytest.mark.parametrize("cls", [OperatingSettings, RoadSettings, MechanicsSettings])
def test_a_unit_switch_moves_every_widget_label_bound_and_value(cls):
    settings = cls()
    names = settings.basic_names() + settings.advanced_names()
    form = SettingsForm(settings, names)
    settings.units = "US"
    for name in names:
        widget, p = form.widgets[name], settings.param[name]
        assert widget.label == p.label
        assert widget.value == getattr(settings, name)
        if isinstance(widget, pn.widgets.EditableFloatSlider):
            # no hard bounds on a widget: the browser would keep a value typed outside them and send nothing
            assert (widget.fixed_start, widget.fixed_end) == (None, None)
            assert widget.start == p.get_soft_bounds()[0]
    settings.units = "SI"
    assert form.widgets[names[0]].label == settings.param[names[0]].label


def test_the_speed_widget_shows_mph_after_the_switch():
    settings = OperatingSettings()
    form = SettingsForm(settings, ["speed", "density"])
    settings.units = "US"
    speed, density = form.widgets["speed"], form.widgets["density"]
    assert speed.label == "Speed [mph]"
    assert speed.value == pytest.approx(from_si("US", "vehicle_speed", to_si("SI", "vehicle_speed", 80.0)))
    assert density.start < density.value < density.end < 0.1  # lb/in³: the slider's range moved with the value
    assert speed.format == "0[.][00000]"  # 49.70970 mph shown, not 49.70969537898672


def test_an_edit_sets_the_setting_and_a_refused_value_is_put_back():
    messages = []
    settings = OperatingSettings()
    form = SettingsForm(settings, ["speed", "lateral_bands"], notify=messages.append)
    speed = form.widgets["speed"]
    with param.edit_constant(speed):
        speed.value_throttled = 95.0  # what a released slider or Enter in its box sends
    assert settings.speed == 95.0
    bands = form.widgets["lateral_bands"]
    assert bands.fixed_end is None  # the browser sends what was typed
    with param.edit_constant(bands):
        bands.value_throttled = 500
    assert settings.lateral_bands == 6
    assert bands.value == 6
    assert messages == ["Lateral bands: 500 refused: it must lie in [1, 200]"]  # the design's own bounds
    for typed in (-5.0, 0.0, 1e9):  # outside the speed's bounds [0.1, 500] km/h
        with param.edit_constant(speed):
            speed.value_throttled = typed
        assert settings.speed == 95.0 and speed.value == 95.0
        assert messages[-1] == f"Speed [km/h]: {typed:g} refused: it must lie in [0.1, 500]"


@pytest.mark.filterwarnings(
    # Panel's Tabulator calls DataFrame.reset_index(inplace=True), deprecated in pandas 3.1; not ours to fix
    "ignore:The inplace keyword in DataFrame.reset_index is deprecated:pandas.errors.Pandas4Warning"
)
def test_switching_the_app_to_us_units_keeps_every_view_working(served_app):
    from bokeh.models import Plot

    doc, template, _ = served_app
    state = template.state
    revision, design = state.revision, state.design
    state.units = "US"  # what the sidebar's SI/US buttons set
    assert state.last_error == ""
    assert state.revision > revision and state.design.units == "US"
    labels = [m.xaxis[0].axis_label for m in doc.models if isinstance(m, Plot) and m.xaxis]
    assert any("[in]" in str(label) for label in labels) and not any("[mm]" in str(label) for label in labels)
    assert all(settings.units == "US" for settings in state.sections())
    state.units = "SI"
    assert state.operating.speed == pytest.approx(80.0)
    assert state.design == design  # the switch round trip leaves the SI design exactly as it was


def test_a_select_shows_a_value_with_spaces_and_sets_the_value_itself():
    from dashboard.settings import TreadSettings

    settings = TreadSettings()
    form = SettingsForm(settings, ["band"])
    select = form.widgets["band"]
    assert select.options == {"tire size": "tire_size", "circumference": "circumference", "image": "image"}
    select.value = "circumference"
    assert settings.band == "circumference"


def test_a_number_box_shows_a_rounded_value():
    from dashboard.settings import DynamicsSettings

    settings = DynamicsSettings()
    form = SettingsForm(settings, ["tread_height"], inputs=("tread_height",))
    assert form.widgets["tread_height"].format == "0[.][00000]"  # 7.62, not 7.619999999999999
