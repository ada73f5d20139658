"""Command-line options → a :class:`~core.design.Design`: the one place the CLI turns options into a design.

Every option defaults to ``None``: only the options given change anything. The base
is the project of ``--project FILE`` when given, else ``Design()``, so a value left
out is the project's, or the design's own default (the help texts say which, with
the value). mm, km/h, mph, lbf, MPa and N/mm³ become SI here, with the constants
of :mod:`core.units`, and each value is checked in its option's own unit against
the range of the design field it sets, so an error names the option and the value
as typed.

The parts mean the same in every command: ``treadex tread`` takes the tread
options, ``treadex footprint`` the footprint options and ``treadex road`` the road
options; ``treadex roll``, ``report`` and ``design`` take all of them, the
footprint's prefixed ``--patch-`` and the road's ``--road-``.

This module imports no numerical code at import time (the parser must start fast):
the design is imported when the options are read, or when ``--help`` shows a default.
"""

import argparse
import dataclasses
from pathlib import Path
from typing import NamedTuple

from .._settings import si_value
from ..errors import TreadexError
from ..units import MILLIMETRE
from ._common import add_units_option, positive

#: Where a value comes from when the user leaves it out: shown by :class:`DesignHelpFormatter`.
DEFAULT = "{default}"


#: Marks a yes/no option (``--x`` / ``--no-x``).
FLAG = "flag"


class Setting(NamedTuple):
    """One option that sets one field of a design section, generated from the field's declaration.

    ``scale`` is the SI size of the option's unit (``si = value * scale``) and
    ``unit`` its label; ``type`` is the argparse type, or :data:`FLAG` for a
    ``--x`` / ``--no-x`` pair. ``us_stem`` (with ``us_scale``, ``us_unit``) is an
    exclusive alternative typed in the US unit (``--load-lbf`` beside ``--load-n``).
    """

    stem: str
    field: str
    help: str
    scale: float = 1.0
    unit: str = ""
    type: object = float
    metavar: str = None
    us_stem: str = None
    us_scale: float = 1.0
    us_unit: str = ""
    spec: dict = None  #: the field's declaration, whose bounds and choices the option is checked against


def _number_text(kind):
    def parse(text):
        try:
            return kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {'an integer' if kind is int else 'a number'}, "
                                             f"got {text!r}") from None
    parse.__name__ = kind.__name__  # argparse names the type in its message
    return parse


def declared_options(part):
    """The options of every design field whose declaration gives a command-line stem in ``part``.

    ``part`` is a section's name ("tread", "footprint", "road", "operating", "analysis",
    "compound", "belt") or a field's ``cli_part`` ("bedding", "contact"). The help, the
    unit, the type and the choices all come from :func:`core._settings.setting`.
    """
    from ..design import design_fields
    from ..units import display_unit

    options = []
    for f in design_fields():
        spec = f.spec
        if not spec["cli"] or (spec["cli_part"] or f.section) != part:
            continue
        doc = spec["doc"].rstrip(".").replace("%", "%%")  # argparse formats help with %
        kind = spec["kind"]
        if kind is bool:
            options.append(Setting(spec["cli"], f.name, f"{doc} ({DEFAULT})", type=FLAG, spec=spec))
            continue
        if kind == "mapping":
            options.append(Setting(spec["cli"], f.name, f"{doc} ({DEFAULT})", type=_mapping_text(spec["cli"]),
                                   metavar="KEY=VALUE,…", spec=spec))
            continue
        if kind is str:
            metavar = f.name.upper() if spec["choices"] is None else "|".join(spec["choices"])
            options.append(Setting(spec["cli"], f.name, f"{doc} ({DEFAULT})", type=str, metavar=metavar, spec=spec))
            continue
        unit, scale = display_unit(spec["quantity"] or "plain", "SI")
        shown = f" [{unit}]".replace("%", "%%") if unit else ""
        us = {}
        if spec["cli_us"]:
            us_unit, us_scale = display_unit(spec["quantity"], "US")
            us = dict(us_stem=spec["cli_us"], us_scale=us_scale, us_unit=us_unit)
        options.append(Setting(spec["cli"], f.name, f"{doc}{shown} ({DEFAULT})", scale, unit, _number_text(kind),
                               spec=spec, **us))
    return tuple(options)


def _mapping_text(stem):
    """argparse type of a ``"mapping"`` field: ``KEY=VALUE,KEY=VALUE``."""
    def parse(text):
        from .._settings import parse_mapping

        try:
            return parse_mapping(f"--{stem}", text)
        except TreadexError as exc:
            raise argparse.ArgumentTypeError(str(exc).split(": ", 1)[-1]) from None
    parse.__name__ = "mapping"
    return parse


def _dest(prefix, stem):
    return f"{prefix}{stem}".replace("-", "_")


def _add(parser, settings, prefix, section):
    """Add ``settings`` (fields of design ``section``) as ``--{prefix}{stem}`` options, all defaulting to None."""
    for s in settings:
        kwargs = dict(dest=_dest(prefix, s.stem), default=None, help=s.help)
        if s.type is FLAG:
            kwargs["action"] = argparse.BooleanOptionalAction
        else:
            kwargs.update(type=s.type, metavar=s.metavar)
        target = parser.add_mutually_exclusive_group() if s.us_stem else parser
        action = target.add_argument(f"--{prefix}{s.stem}", **kwargs)
        action.design_field = (section, s.field, s.scale, s.unit)
        if s.us_stem:
            us = target.add_argument(f"--{prefix}{s.us_stem}", dest=_dest(prefix, s.us_stem), default=None,
                                     type=s.type, help=f"as --{prefix}{s.stem}, in {s.us_unit}")
            us.design_field = (section, s.field, s.us_scale, s.us_unit)


def _probe(text):
    try:
        row, col = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROW,COL of a patch element, got {text!r}") from None
    return row, col


def add_tread_options(parser, saved=False):
    """SOURCE and the options that turn a tread image into T and IT (``saved``: also ``--tread tread.npz``)."""
    parser.add_argument("source", nargs="?", metavar="SOURCE",
                        help="tread image, CAD drawing (.dxf, .svg) or library pattern name")
    if saved:
        parser.add_argument("--tread", metavar="tread.npz",
                            help="a saved TreadPattern (`treadex tread --out`) instead of SOURCE: T and IT as saved")
    _add(parser, declared_options("tread"), "", "tread")
    parser.add_argument("--annotations", metavar="A.json", default=None,
                        help="rib-height annotations (points → ratios; default: the pattern's own)")
    around = parser.add_mutually_exclusive_group()
    around.add_argument("--circumference-mm", type=positive, default=None, help="tread-band circumference [mm]")
    around.add_argument("--tire-size", metavar="205/55R16", default=None,
                        help="ISO metric tire size giving the circumference, e.g. 205/55R16 or '205/55R16 91V' "
                        "(default: the pattern's)")


def add_footprint_options(parser, prefix=""):
    """The options that define G (``--patch-…`` in ``treadex roll``)."""
    _add(parser, declared_options("footprint"), prefix, "footprint")
    parser.add_argument(f"--{prefix}map", dest=_dest(prefix, "map"), metavar="FILE", default=None,
                        help="measured pressure map: CSV grid or grey image (makes the footprint measured)")


def add_road_options(parser, prefix=""):
    """The options that define the road texture (``--road-…`` in ``treadex roll``)."""
    _add(parser, declared_options("road"), prefix, "road")
    parser.add_argument(f"--{prefix}file", dest=_dest(prefix, "file"), metavar="F", default=None,
                        help="road height file with the file kind: .csv (grid, x,y,z or x,z profile), .npy or .crg")


def add_bedding_options(parser, density=True):
    """The bedding (``--stiffness``, ``--reference-percentile``), contact model and compound options."""
    _add(parser, declared_options("bedding"), "", "road")
    _add(parser, declared_options("contact"), "", "road")
    compound = declared_options("compound")
    _add(parser, compound if density else tuple(s for s in compound if s.field != "density"), "", "compound")


def add_design_options(parser):
    """Every option of a rolling run: tread, footprint, road, bedding and compound, operating point, project."""
    add_tread_options(parser.add_argument_group("tread (as in `treadex tread`)"), saved=True)
    add_footprint_options(parser.add_argument_group("footprint (as in `treadex footprint`, prefixed --patch-)"),
                          "patch-")
    add_road_options(parser.add_argument_group("road (as in `treadex road`, prefixed --road-)"), "road-")
    add_bedding_options(parser.add_argument_group("compound, bedding and contact model"))
    run = parser.add_argument_group("operating point and analysis")
    run.add_argument("--project", metavar="FILE.treadex.json",
                     help="start from this project (saved by the app or `treadex design`); the options given "
                     "override it, and a SOURCE or --tread replaces its tread. Without it, SOURCE (or --tread), "
                     "the load and the speed are required")
    _add(run, declared_options("operating"), "", "operating")
    length = run.add_mutually_exclusive_group()
    length.add_argument("--revolutions", type=positive, help=f"run length in wheel revolutions ({DEFAULT})"
                        ).design_field = ("operating", "revolutions", 1.0, "")
    length.add_argument("--distance-m", type=positive, help="run length [m]")
    length.add_argument("--duration-s", type=positive, help="run length [s]")
    _add(run, declared_options("analysis"), "", "analysis")
    run.add_argument("--probe", type=_probe, action="append", default=None, metavar="ROW,COL",
                     help="follow the force of this patch element (row 0 = leading edge); repeatable; replaces "
                     "the project's probes")
    add_units_option(run, default=None, help="unit system of the printed values (default: the project's, else si)")
    add_set_option(parser)


def add_set_option(parser):
    """``--set PATH=VALUE``, repeatable: any field of the design, applied after every other option."""
    parser.add_argument("--set", dest="set_fields", action="append", default=None, metavar="PATH=VALUE",
                        help="set any design field by its dotted path, after the other options; a unit suffix types "
                        "it in that unit (road.mpd_mm=1.2, operating.load_lbf=900, operating.speed_mph=50); "
                        "none clears an optional field, true/false a switch, JSON a list "
                        "(analysis.probes=[[10,20]]); repeatable (`treadex design --schema` lists every field)")


def add_belt_options(parser):
    """``--belt plate|ring`` and the ``--belt-…`` options of the belt the excitation drives (:mod:`core.response`)."""
    parser.add_argument("--belt", choices=("plate", "ring"), default=None,
                        help="belt model: plate (lateral modes) or ring (laterally uniform) (default: the project's, "
                        "else plate)")
    _add(parser, declared_options("belt"), "belt-", "belt")


# --------------------------------------------------------------------------- reading the options
def check_in_option_unit(flag, value, spec, scale=1.0, unit=""):
    """Check ``value`` as typed (in the option's unit) against a design field's range; TreadexError naming ``flag``."""
    if not spec:
        return value
    if spec["choices"] is not None and isinstance(value, str):
        if value not in spec["choices"]:
            raise TreadexError(f"{flag}: {value!r} is not one of {', '.join(map(str, spec['choices']))}")
        return value
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        return value
    from ..design.edit import check_typed

    return check_typed(flag, value, spec, scale, unit)


def _given(args, settings, prefix):
    """{field: SI value} of the ``settings`` given on the command line, each checked as typed."""
    changes = {}
    for s in settings:
        for stem, scale, unit in ((s.stem, s.scale, s.unit), (s.us_stem, s.us_scale, s.us_unit)):
            value = getattr(args, _dest(prefix, stem), None) if stem else None
            if value is None:
                continue
            check_in_option_unit(f"--{prefix}{stem}", value, s.spec, scale, unit)
            changes[s.field] = si_value(value, scale, s.spec)
    return changes


def read_input(flag, path):
    """An input file's bytes as an :class:`~core.design.EmbeddedFile` named by its file name."""
    from ..design import EmbeddedFile

    path = Path(path)
    if path.is_dir():
        raise TreadexError(f"{flag}: {path}: is a directory, not a file")
    if not path.is_file():
        raise TreadexError(f"{flag}: {path}: file not found")
    return EmbeddedFile(path.name, path.read_bytes())


def _replace(section, changes):
    """A section with ``changes`` (checked as on construction)."""
    return dataclasses.replace(section, **changes) if changes else section


def tread_from_args(args, base=None):
    """The :class:`~core.design.TreadDesign` of SOURCE (or ``--tread``) and the tread options.

    A SOURCE or ``--tread`` starts a new tread (the options given apply to it);
    without one the options change ``base`` (the project's tread).
    """
    from ..design import TreadDesign

    changes = _given(args, declared_options("tread"), "")
    if any(k in changes for k in ("width", "length", "resolution")):
        for key in ("width", "length", "resolution"):  # a new scale replaces the whole old one
            changes.setdefault(key, None)
    if args.tire_size is not None:
        changes.update(tire_size=args.tire_size, circumference=None, band="tire_size")
    elif args.circumference_mm is not None:
        changes.update(circumference=args.circumference_mm * MILLIMETRE, tire_size=None, band="circumference")
    if args.annotations:
        from ..tread.regions import load_annotations

        changes["annotations"] = tuple(load_annotations(args.annotations))
    source, saved = args.source, getattr(args, "tread", None)
    if source and saved:
        raise TreadexError(f"--tread: give either SOURCE ({source!r}) or --tread, not both")
    if saved:
        tread = TreadDesign.from_saved(*_file_parts(read_input("--tread", saved)))
    elif source:
        tread = _source_tread(source, changes)
        changes = {}
    elif base is not None:
        tread = base
    else:
        raise TreadexError("SOURCE: give an image path or a library pattern name"
                           + (", or --tread tread.npz (or --project)" if hasattr(args, "tread") else " (or --list)"))
    if tread.saved is not None and changes:
        given = sorted(changes)[0]
        raise TreadexError(f"tread: a saved pattern keeps its own T, IT and grid; {given} cannot be changed "
                           "(use its image as SOURCE instead)")
    tread = _replace(tread, changes)
    resolved = tread.resolved()
    if args.pitch_sequence is not None and tread.saved is None and tread.drawing is None and resolved.band == "image":
        raise TreadexError(f"--pitch-sequence: {args.pitch_sequence!r} needs --tire-size or --circumference-mm "
                           "(without them the image is the whole band)")
    return tread


def _file_parts(file):
    return file.filename, file.data


def _source_tread(source, changes):
    """A new tread from SOURCE: an image file, or a library pattern."""
    from ..design import TreadDesign
    from ..tread.library import list_patterns

    path = Path(source)
    if path.is_file():
        from ..tread.cad.drawing import is_drawing

        if is_drawing(path):
            return TreadDesign.from_drawing(*_file_parts(read_input("SOURCE", path)), **changes)
        return TreadDesign.from_image(*_file_parts(read_input("SOURCE", path)), **changes)
    if source in list_patterns():
        return TreadDesign(pattern=source, **changes)
    from ..tread.cad.library import drawing_metadata, list_drawings

    if source in list_drawings():  # a library drawing by name, as its file would be read
        return TreadDesign.from_drawing(*_file_parts(read_input("SOURCE", drawing_metadata(source)["path"])),
                                        **changes)
    if path.suffix or "/" in source or "\\" in source:
        raise TreadexError(f"SOURCE: file not found: {source}")
    raise TreadexError(f"SOURCE: {source!r} is neither an image file nor a library pattern; valid: "
                       f"{', '.join(list_patterns() + list_drawings())}")


def footprint_from_args(args, base=None, prefix=""):
    """The :class:`~core.design.FootprintDesign` of the footprint options (over ``base``, default the design's)."""
    from ..design import FootprintDesign

    base = FootprintDesign() if base is None else base
    changes = _given(args, declared_options("footprint"), prefix)
    flag = lambda stem: f"--{prefix}{stem}"  # noqa: E731 - the option's name as the user typed it
    map_path = getattr(args, _dest(prefix, "map"))
    if map_path:
        if changes.get("kind") == "parametric":
            raise TreadexError(f"{flag('map')}: a pressure map is read only with {flag('kind')} measured")
        changes.update(kind="measured", map=read_input(flag("map"), map_path))
    kind = changes.get("kind", base.kind)
    if kind == "measured" and changes.get("map", base.map) is None:
        raise TreadexError(f"{flag('kind')} measured: needs {flag('map')} FILE")
    if kind == "parametric":
        changes["map"] = None  # a map left from a project would only change the design's key
    if "exponent" in changes:
        profile = changes.get("profile", base.profile)
        if profile != "power" and not (profile == "parabolic" and changes["exponent"] == 2):
            raise TreadexError(f"exponent: {changes['exponent']:g} is used only by {flag('profile')} power "
                               f"(got {flag('profile')} {profile})")
    return _replace(base, changes)


def road_from_args(args, base=None, prefix=""):
    """The :class:`~core.design.RoadDesign` of the road, bedding and contact options (over ``base``, default the
    design's)."""
    from ..design import RoadDesign

    base = RoadDesign() if base is None else base
    contact_options = declared_options("contact")
    contact = _given(args, contact_options, "")
    changes = (_given(args, declared_options("road"), prefix)
               | _given(args, declared_options("bedding"), "") | contact)
    flag = lambda stem: f"--{prefix}{stem}"  # noqa: E731 - the option's name as the user typed it
    if changes.get("contact", base.contact) == "winkler":
        for s in contact_options:
            if s.field != "contact" and s.field in contact:
                raise TreadexError(f"--{s.stem}: is used only by --contact halfspace (the contact model is winkler)")
    kind = changes.get("kind", base.kind)
    file_path = getattr(args, _dest(prefix, "file"))
    if file_path:
        if kind != "file":
            raise TreadexError(f"file: {flag('file')} is read only with {flag('kind')} file "
                               f"(got {flag('kind')} {kind})")
        changes["file"] = read_input(flag("file"), file_path)
    if kind == "file" and changes.get("file", base.file) is None:
        raise TreadexError(f"file: {flag('kind')} file needs {flag('file')} F")
    if kind != "file":
        changes["file"] = None  # a file left from a project would only change the design's key
    return _replace(base, changes)


def compound_from_args(args, base=None):
    """The :class:`~core.rolling.run.TreadCompound` of the compound options (over ``base``)."""
    from ..rolling.run import TreadCompound

    base = TreadCompound() if base is None else base
    return _replace(base, _given(args, declared_options("compound"), ""))


def load_project(path, flag="--project"):
    """The :class:`~core.design.Design` of a project file; TreadexError (one line, naming ``flag``) for any bad file."""
    from ..design import Design

    path = Path(path)
    if path.is_dir():
        raise TreadexError(f"{flag}: {path} is a directory, not a .treadex.json file")
    if not path.exists():
        raise TreadexError(f"{flag}: file not found: {path}")
    try:
        return Design.load(path)
    except TreadexError as exc:  # rules between settings name the setting only: name the file too
        message = str(exc)
        if message.startswith((str(path), "project:")):
            raise
        raise TreadexError(f"{path}: {message}") from None


def belt_from_args(args, design):
    """``design`` with the belt options given applied (each checked as typed); unchanged without belt options."""
    given = _given(args, declared_options("belt"), "belt-")
    changes = {f"belt.{name}": value for name, value in given.items()}
    if getattr(args, "belt", None) is not None:
        changes["belt.model"] = args.belt
    return design.replace(changes) if changes else design


def design_from_args(args):
    """The :class:`~core.design.Design` a command line describes.

    The base is ``Design.load(--project)`` when given, else ``Design()``; the options
    given override it. Without ``--project`` the tread source, the load and the speed
    must be given: a tire engineer states the operating point of a run.
    """
    from ..design import Design, field_at

    project = load_project(args.project) if args.project else None
    if project is None:
        set_paths = [text.partition("=")[0].strip() for text in getattr(args, "set_fields", None) or ()]
        if args.load_n is None and args.load_lbf is None and not any(p.startswith("operating.load") for p in set_paths):
            raise TreadexError("load: give --load-n or --load-lbf (or --project)")
        if (args.speed_kmh is None and args.speed_mph is None
                and not any(p.startswith("operating.speed") for p in set_paths)):
            raise TreadexError("speed: give --speed-kmh or --speed-mph (or --project)")
    base = project or Design()
    changes = {
        "tread": tread_from_args(args, base.tread if project else None),
        "footprint": footprint_from_args(args, base.footprint, "patch-"),
        "road": road_from_args(args, base.road, "road-"),
        "compound": compound_from_args(args, base.compound),
    }
    changes |= {f"operating.{k}": v for k, v in _given(args, declared_options("operating"), "").items()}
    changes |= {f"analysis.{k}": v for k, v in _given(args, declared_options("analysis"), "").items()}
    for flag, value, field in (("--revolutions", args.revolutions, "revolutions"),
                               ("--distance-m", args.distance_m, "distance"),
                               ("--duration-s", args.duration_s, "duration")):
        if value is not None:  # checked as typed, so that a refusal reads in the option's own unit
            check_in_option_unit(flag, value, field_at(f"operating.{field}").spec, 1.0, "m" if field == "distance"
                                 else "s" if field == "duration" else "")
    run_length = {"revolutions": args.revolutions, "distance": args.distance_m, "duration": args.duration_s}
    if any(v is not None for v in run_length.values()):
        changes |= {f"operating.{k}": v for k, v in run_length.items()}
    if args.probe is not None:
        for row, col in args.probe:
            if row < 0 or col < 0:
                raise TreadexError(f"--probe: {row},{col} must name a patch element (row, column >= 0)")
        changes["analysis.probes"] = tuple(args.probe)
    if args.units is not None:
        changes["units"] = args.units.upper()
    return apply_set_options(args, base.replace(changes))


def apply_set_options(args, design):
    """``design`` with the ``--set PATH=VALUE`` assignments applied (each checked as typed, all at once)."""
    from ..design.edit import parse_assignment

    changes = {}  # together, so that fields a rule ties (one run length) change at once; a later one wins
    for text in getattr(args, "set_fields", None) or ():
        path, value = parse_assignment(text, where="--set")
        changes[path] = value
    return design.replace(changes) if changes else design
