"""Settings param classes: units switch values, bounds and labels; precedence splits basic/advanced."""

import param
import pytest

from core.units import INCH, KMH, MPH, POUND_FORCE
from dashboard.settings import (
    ADVANCED,
    DynamicsSettings,
    FootprintSettings,
    MechanicsSettings,
    OperatingSettings,
    RoadSettings,
    TreadSettings,
)

ALL = (TreadSettings, FootprintSettings, RoadSettings, OperatingSettings, MechanicsSettings, DynamicsSettings)


@pytest.mark.parametrize("cls", ALL)
def test_every_parameter_has_a_doc_a_precedence_and_bounds_when_numeric(cls):
    settings = cls()
    for name in settings.param:
        if name == "name":
            continue
        p = settings.param[name]
        assert p.doc, f"{cls.__name__}.{name} has no doc"
        assert p.precedence is not None, f"{cls.__name__}.{name} has no precedence"
        if isinstance(p, param.Number):
            assert p.bounds is not None or p.softbounds is not None, f"{cls.__name__}.{name} unbounded"


def test_basic_and_advanced_are_split_by_precedence():
    tread = TreadSettings()
    assert "width" in tread.basic_names() and "tire_size" in tread.advanced_names()
    assert all(tread.param[n].precedence >= ADVANCED for n in tread.advanced_names())
    assert "filename" not in tread.basic_names() + tread.advanced_names()  # hidden state


def test_us_units_convert_values_bounds_and_labels_and_back():
    op = OperatingSettings()
    op.units = "US"
    assert op.load == pytest.approx(4000 / POUND_FORCE)
    assert op.speed == pytest.approx(80 * KMH / MPH)
    assert op.param.load.label == "Load [lbf]" and op.param.speed.label == "Speed [mph]"
    assert op.param.speed.bounds[1] == pytest.approx(500 * KMH / MPH)  # the design's bound, in mph
    assert op.si()["load"] == pytest.approx(4000.0) and op.si()["speed"] == pytest.approx(80 * KMH)
    op.units = "SI"
    assert op.load == pytest.approx(4000.0) and op.param.load.label == "Load [N]"


def test_lengths_follow_inches():
    fp = FootprintSettings(units="US")
    assert fp.width == pytest.approx(140e-3 / INCH)
    assert fp.param.width.label == "Contact width [in]"
    assert fp.si()["width"] == pytest.approx(0.140)


def test_set_si_round_trips_and_rejects_unknown_names():
    a, b = RoadSettings(), RoadSettings(units="US")
    a.param.update(mpd=1.3, seed=7, kind="aggregate")
    b.set_si(a.si())
    for key, value in a.si().items():
        assert b.si()[key] == (pytest.approx(value) if isinstance(value, float) else value), key
    with pytest.raises(ValueError, match="unknown settings"):
        b.set_si({"bogus": 1})


def test_instances_do_not_share_bounds_or_labels():
    first, second = OperatingSettings(), OperatingSettings()
    first.units = "US"
    assert second.param.load.label == "Load [N]" and second.load == 4000.0


def test_the_option_lists_are_the_cores():
    from core import design as cd
    from core.tread.library import list_patterns
    from core.tread.rib_factor import LAW_NAMES

    tread, footprint, road = TreadSettings(), FootprintSettings(), RoadSettings()
    assert tread.param.band.objects == list(cd.BANDS) and tread.param.rib_factor_law.objects == list(LAW_NAMES)
    assert tread.param.pattern.objects == list_patterns()
    assert road.param.kind.objects == list(cd.ROAD_KINDS)
    assert footprint.param.profile.objects == list(cd.LONGITUDINAL_PROFILES)
    assert footprint.param.lateral.objects == list(cd.LATERAL_PROFILES)
    assert footprint.param.kind.objects == ["parametric", "measured"]


def _shown(design, path):
    """The value a form shows for a design field: the resolved tread's for the tread's fields."""
    from dashboard.settings import design_value

    section, _, rest = path.partition(".")
    return design_value(design.tread.resolved() if section == "tread" else getattr(design, section), rest)


@pytest.mark.parametrize("cls", ALL)
@pytest.mark.parametrize("units", ["SI", "US"])
def test_a_shown_design_edited_unchanged_gives_the_same_design(cls, units):
    from core.design import Design
    from dashboard.settings import design_value

    design = Design().replace({"road.kind": "sine", "operating.load": 4321.0, "mechanics.steps": 96,
                               "calculator.modes": 4, "footprint.cop_shift": 0.01})
    settings = cls(units=units)
    settings.show(design)
    names = [n for n in settings.param if n not in ("name", "units")]
    changes = settings.design_changes(names)
    assert set(settings._paths.values()) <= set(changes)  # every setting maps to a design field
    edited = design.replace(changes)
    for path in changes:
        expected = _shown(design, path)
        if expected is None:  # a field the design leaves open (road.file_spacing): the form shows its own
            continue
        got = design_value(edited, path)
        assert got == (pytest.approx(expected, rel=1e-12) if isinstance(expected, float) else expected), path


def test_a_value_beyond_the_sliders_bounds_is_shown_all_the_same():
    from core.design import Design

    road = RoadSettings()
    road.show(Design().replace("road.seed", 2**40))
    assert road.seed == 2**40 and road.param.seed.bounds[1] >= 2**40


def test_the_generated_forms_keep_the_widgets_css_classes():
    """Browser tests and the page's styles find a widget by ``w-<form>-<name>``: generated classes keep the name."""
    from dashboard import settings
    from dashboard.forms import widget_class

    for form in ("tread", "footprint", "road", "operating", "mechanics", "dynamics", "belt"):
        cls = getattr(settings, f"{form.title()}Settings")
        assert widget_class(cls(), "x") == f"w-{form}-x"
