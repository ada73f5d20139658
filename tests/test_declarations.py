"""One declaration per field: the design, the CLI's options, ``--set``, the app and the JSON Schema agree.

Every declared field of a design is driven to the values just inside and just
outside each of its bounds (closed or open), in SI and in US units, and to valid and
invalid choices; each face says accept or refuse, and all must say the same:

- the design: ``Design.replace`` (with the companions a rule between fields needs);
- ``treadex … --set PATH_UNIT=VALUE``, typed in that system's display unit;
- the field's own option (``--element-mm``, ``--load-lbf``), where it has one;
- the app: the field's widget parameter in its form, in that system's units, and
  the design change the edit makes;
- the JSON Schema of the project file (SI).

A field added with one ``setting(...)`` is also shown to reach every face.
"""

import dataclasses
import json
import math

import pytest
from jsonschema import Draft202012Validator

from core._settings import setting, typed_bound
from core.cli import build_parser
from core.cli._design_args import belt_from_args, declared_options, design_from_args
from core.design import Design, design_fields
from core.design.edit import unit_suffix
from core.errors import TreadexError
from core.units import display_unit

#: Rules between fields that a single value would break: set alongside the value tried.
COMPANIONS = {
    "operating.distance": {"operating.revolutions": None},
    "operating.duration": {"operating.revolutions": None},
    "belt.mode_cutoff": {"belt.upper_frequency": 20.0},
    "belt.upper_frequency": {"belt.mode_cutoff": 1e5},
    "tread.resolution": {"tread.width": None, "tread.length": None},
}
#: The options a field's own option needs beside it (the CLI reads an exponent only for the power profile).
OPTION_COMPANIONS = {"footprint.exponent": ["--patch-profile=power"], "road.poisson": ["--contact=halfspace"],
                     "road.contact_element_size": ["--contact=halfspace"]}
#: The option prefix of each command-line part in `treadex design`.
PREFIX = {"footprint": "patch-", "road": "road-", "belt": "belt-"}
#: What `treadex design` always needs: a project (the default design) gives the load, the speed and the tread.
BASE_ARGS = ["design", "--out", "unused.treadex.json"]
NUMERIC = [f for f in design_fields() if f.numeric]
CHOICES = [f for f in design_fields() if f.spec["choices"] is not None]


def edge_values(field):
    """``[(SI value, expected verdict)]``: each bound's value just inside and just outside, and a middle value."""
    spec, values = field.spec, []
    integer = field.kind is int
    for bound, sign, open_ in (("low", -1, spec["low_open"]), ("high", 1, spec["high_open"])):
        edge = spec[bound]
        if edge is None:
            continue
        step = 1 if integer else max(abs(edge), 1e-3) * 1e-6
        values.append((edge, not open_))
        values.append((edge + sign * step, False))  # outside
        values.append((edge - sign * step, True))  # inside
    middle = field.value if field.value is not None else spec["shown"]
    if middle is not None:
        values.append((middle, True))
    return [(int(v) if integer else v, ok) for v, ok in values]


def shown(value, size, spec):
    """``value`` as a designer types it in a unit of SI size ``size``: a bound as the faces show it."""
    if value in (spec["low"], spec["high"]):
        return typed_bound(value, size)
    return value / size


def design_verdict(path, value):
    try:
        Design().replace({**COMPANIONS.get(path, {}), path: value})
        return True
    except TreadexError:
        return False


def cases():
    for field in NUMERIC:
        for value, expected in edge_values(field):
            yield pytest.param(field, value, expected, id=f"{field.path}={value!r}")


@pytest.fixture(scope="module")
def parser(tmp_path_factory):
    """The treadex parser, and BASE_ARGS starting from a saved default design."""
    project = Design().save(tmp_path_factory.mktemp("declarations") / "default.treadex.json")
    BASE_ARGS.extend(["--project", str(project)])
    yield build_parser()
    del BASE_ARGS[-2:]


@pytest.fixture(scope="module")
def validator():
    return Draft202012Validator(Design.json_schema())


def schema_verdict(validator, path, value):
    section, *inner, name = path.split(".")
    node = {name: value}
    for part in reversed(inner):
        node = {part: node}
    return validator.is_valid({"format": "treadex-project", "version": 2, section: node})


def set_verdict(parser, path, typed, suffix):
    name = f"{path}_{suffix}" if suffix else path
    assignments = [f"{p}={'none' if v is None else v}" for p, v in COMPANIONS.get(path, {}).items()]
    text = typed if isinstance(typed, str) else repr(typed)
    return cli_verdict(parser, [*(a for t in assignments for a in ("--set", t)), "--set", f"{name}={text}"])


def cli_verdict(parser, extra):
    try:
        args = parser.parse_args([*BASE_ARGS, *extra])
        belt_from_args(args, design_from_args(args))
        return True
    except (TreadexError, SystemExit):
        return False


def app_forms():
    from dashboard import settings

    return {"tread": settings.TreadSettings, "footprint": settings.FootprintSettings, "road": settings.RoadSettings,
            "operating": settings.OperatingSettings, "mechanics": settings.MechanicsSettings,
            "dynamics": settings.DynamicsSettings, "belt": settings.BeltSettings}


def app_verdict(field, typed, system):
    """Whether the app takes ``typed`` (in ``system``'s units) in the field's widget, and the design the edit."""
    from dashboard.settings import declared_fields

    form = field.spec["form"] or field.section
    name = next(n for n, f in declared_fields(form) if f.path == field.path)
    settings = app_forms()[form](units=system)
    try:
        settings.param.update({name: typed})
    except ValueError:
        return False
    si = settings.si()[name]
    try:
        Design().replace({**COMPANIONS.get(field.path, {}), field.path: si})
        return True
    except TreadexError:
        return False


@pytest.mark.parametrize(("field", "value", "expected"), list(cases()))
def test_every_face_gives_the_designs_verdict_at_each_bound(field, value, expected, parser, validator):
    assert design_verdict(field.path, value) is expected
    assert schema_verdict(validator, field.path, value) is expected, "schema"
    quantity = field.spec["quantity"] or "plain"
    for system in ("SI", "US"):
        unit, size = display_unit(quantity, system)
        typed = shown(value, size, field.spec) if field.kind is not int else value
        assert set_verdict(parser, field.path, typed, unit_suffix(quantity, system)) is expected, f"--set in {system}"
        if field.spec["app"]:
            assert app_verdict(field, typed, system) is expected, f"app in {system}"
    option = next((o for o in declared_options(field.spec["cli_part"] or field.section) if o.field == field.name),
                  None)
    if option is not None:
        prefix = PREFIX.get(field.section, "") if field.spec["cli_part"] is None else ""
        extra = [a for p, v in COMPANIONS.get(field.path, {}).items() for a in ("--set", f"{p}={v}")]
        extra += OPTION_COMPANIONS.get(field.path, [])
        typed = value if field.kind is int else shown(value, option.scale, field.spec)
        assert cli_verdict(parser, [*extra, f"--{prefix}{option.stem}={typed!r}"]) is expected, "option"
        if option.us_stem:
            typed = shown(value, option.us_scale, field.spec)
            assert cli_verdict(parser, [f"--{prefix}{option.us_stem}={typed!r}"]) is expected, "US option"


@pytest.mark.parametrize("field", CHOICES, ids=lambda f: f.path)
def test_every_face_takes_the_choices_and_refuses_another(field, parser, validator):
    for choice in field.spec["choices"]:  # a choice may need another field (a measured footprint its map)
        assert schema_verdict(validator, field.path, choice)
        assert set_verdict(parser, field.path, choice, "") is design_verdict(field.path, choice), choice
    assert not design_verdict(field.path, "no-such")
    assert not schema_verdict(validator, field.path, "no-such")
    assert not set_verdict(parser, field.path, "no-such", "")
    if field.spec["app"]:
        form = field.spec["form"] or field.section
        from dashboard.settings import declared_fields

        name = next(n for n, f in declared_fields(form) if f.path == field.path)
        settings = app_forms()[form]()
        assert settings.param[name].objects == list(field.spec["choices"])
        with pytest.raises(ValueError):
            settings.param.update({name: "no-such"})


def test_the_schema_is_valid_and_every_project_in_tests_and_docs_validates(validator):
    from pathlib import Path

    Draft202012Validator.check_schema(Design.json_schema())
    root = Path(__file__).resolve().parents[1]
    projects = [*root.glob("tests/**/*.treadex.json"), *root.glob("docs/**/*.treadex.json")]
    assert projects, "no project files found"
    for path in projects:
        errors = [e.message for e in validator.iter_errors(json.loads(path.read_text(encoding="utf-8")))]
        assert not errors, (path, errors[:3])
    for design in (Design(), Design().replace({"road.kind": "sine", "operating.load": 4500.0,
                                               "mechanics.section.rib_ratio": 0.2, "tread.threshold": 0.4,
                                               "analysis.probes": ((3, 4),)})):
        assert validator.is_valid(design.to_dict()) and validator.is_valid(design.to_dict(embed=False) | {})


def test_treadex_design_schema_prints_the_schema(capsys):
    from core.cli import main

    assert main(["design", "--schema"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(Design.json_schema()))
    assert printed["$defs"]["road"]["properties"]["contact"]["enum"] == ["winkler", "halfspace"]


def test_the_units_in_the_schema_and_the_help_come_from_the_declaration(capsys):
    road = Design.json_schema()["$defs"]["road"]["properties"]
    assert road["mpd"]["description"].endswith("[m]") and "type" in road["mpd"]
    assert road["stiffness"]["type"] == ["number", "null"] and road["stiffness"]["default"] is None
    from core.cli import main

    with pytest.raises(SystemExit):
        main(["road", "--help"])
    assert "--mpd-mm MPD" in " ".join(capsys.readouterr().out.split())


# ------------------------------------------------------------------ a new field costs one declaration
def test_one_setting_line_gives_the_option_set_the_widget_and_the_schema(monkeypatch, parser):
    """A field declared on a section (here a test-only belt field) appears in every face with no other edit."""
    import core.design.sections as sections
    import dashboard.settings as app_settings
    from core.design import schema

    @dataclasses.dataclass(frozen=True)
    class WiderBelt(sections.BeltDesign):
        tread_mass: float = setting(2.0, "kg/m^2", low=0.0, low_open=True, high=50.0, soft=(0.5, 10.0),
                                    cli="tread-mass", app="advanced", doc="Mass per area of the tread on the belt.")

    monkeypatch.setitem(sections.SECTIONS, "belt", WiderBelt)  # the design's sections, as a new field would give
    schema.project_schema.cache_clear()
    try:
        fields = {f.path: f for f in design_fields(Design(belt=WiderBelt()))}
        assert "belt.tread_mass" in {f.path for f in design_fields()}
        assert fields["belt.tread_mass"].value == 2.0
        # the CLI option and --set
        stems = {o.stem for o in declared_options("belt")}
        assert "tread-mass" in stems
        fresh = build_parser()
        args = fresh.parse_args([*BASE_ARGS, "--belt-tread-mass", "3.5"])
        assert args.belt_tread_mass == 3.5
        with pytest.raises(TreadexError, match=r"--belt-tread-mass: must lie in \(0, 50\] kg/m², got 60 kg/m²"):
            belt_from_args(fresh.parse_args([*BASE_ARGS, "--belt-tread-mass", "60"]),
                           Design(belt=WiderBelt()))
        from core.design.edit import parse_assignment

        assert parse_assignment("belt.tread_mass=4") == ("belt.tread_mass", 4.0)
        # the app's widget
        form = app_settings.declared_settings("belt")
        assert "tread_mass" in form().advanced_names()
        assert form.param.tread_mass.bounds == (0.0, 50.0) and form.param.tread_mass.softbounds == (0.5, 10.0)
        assert form.param.tread_mass.label == "Tread mass"
        # the schema
        prop = Design.json_schema()["$defs"]["belt"]["properties"]["tread_mass"]
        assert prop == {"type": "number", "exclusiveMinimum": 0.0, "maximum": 50.0,
                        "description": "Mass per area of the tread on the belt. [kg/m^2]", "default": 2.0}
    finally:
        schema.project_schema.cache_clear()


@pytest.mark.parametrize(("text", "path", "expected"), [("operating.speed_kmh=500", "operating.speed", 500 / 3.6),
                                                        ("operating.speed_mph=0.0621371192237", "operating.speed",
                                                         0.1 / 3.6)])
def test_a_bound_typed_as_shown_is_accepted_and_is_the_bound(text, path, expected, parser):
    from core.design.edit import parse_assignment

    got_path, value = parse_assignment(text)
    assert got_path == path and value == pytest.approx(expected, rel=1e-12)
    assert value == field_value_bound(path, value)
    stem = "--speed-kmh=500" if text.endswith("500") else "--speed-mph=0.0621371192237"
    assert cli_verdict(parser, [stem])
    from dashboard.settings import OperatingSettings

    operating = OperatingSettings(units="SI" if "kmh" in text else "US")
    operating.speed = float(text.partition("=")[2])  # the slider's end, typed
    assert operating.si()["speed"] == value


def field_value_bound(path, value):
    spec = next(f for f in design_fields() if f.path == path).spec
    return next(b for b in (spec["low"], spec["high"]) if b is not None and math.isclose(b, value, rel_tol=1e-12))


def test_a_bound_typed_as_shown_in_inches_is_the_bound():
    from core.design.edit import parse_assignment

    low = next(f for f in design_fields() if f.path == "tread.element_size").spec["low"]
    path, value = parse_assignment(f"tread.element_size_in={low / 0.0254!r}")
    assert value == low and math.isfinite(value)
    from dashboard.settings import TreadSettings

    tread = TreadSettings(units="US")
    tread.element_size = tread.param.element_size.bounds[0]  # the slider at its left end
    assert tread.si()["element_size"] == low
    Design().replace("tread.element_size", tread.si()["element_size"])
