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
import math
from pathlib import Path
from typing import NamedTuple

from ..errors import TreadexError
from ..units import KMH, MEGAPASCAL, MILLIMETRE, MPH, NEWTON_PER_CUBIC_MILLIMETRE, POUND_FORCE
from ._common import add_units_option, positive

#: Where a value comes from when the user leaves it out: shown by :class:`DesignHelpFormatter`.
DEFAULT = "{default}"


def _unit_interval(text):
    """argparse type: a number in [0, 1]."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number in [0, 1], got {text!r}") from None
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f"must lie in [0, 1], got {text}")
    return value


#: Marks a yes/no option (``--x`` / ``--no-x``).
FLAG = "flag"


class Setting(NamedTuple):
    """One option that sets one field of a design section.

    ``scale`` is the SI size of the option's unit (``si = value * scale``) and
    ``unit`` its label; ``type`` is the argparse type, or :data:`FLAG` for a
    ``--x`` / ``--no-x`` pair.
    """

    stem: str
    field: str
    help: str
    scale: float = 1.0
    unit: str = ""
    type: object = float
    metavar: str = None


# --------------------------------------------------------------------------- the parts' options
MM, P = MILLIMETRE, positive  # most lengths must be > 0, checked as typed by argparse (as before)

TREAD = (
    Setting("width-mm", "width", "lateral image width [mm] (default: the pattern's)", MM, "mm", P),
    Setting("length-mm", "length", "circumferential image length [mm] (default: the pattern's)", MM, "mm", P),
    Setting("px-per-mm", "resolution", "pixels per mm, instead of width/length", 1 / MM, "px/mm", P),
    Setting("element-mm", "element_size", f"element size of the computation grid [mm] ({DEFAULT})", MM, "mm", P),
    Setting("invert", "invert", "dark is contact (ink footprints); --no-invert: bright is contact", type=FLAG),
    Setting("depth-map", "depth_map", "grey = rubber height / tread depth", type=FLAG),
    Setting("method", "method", "segmentation: otsu (one global threshold), local (flattened light, adaptive), "
            "ridge (dark groove lines: photographs) or auto (the best by quality) (default: the pattern's, else otsu)",
            type=str, metavar="METHOD"),
    Setting("threshold", "threshold", "grey threshold in [0, 1] (default: the method's own; local and ridge: of the "
            "flattened grey; a depth map: its contact level)", type=_unit_interval),
    Setting("deskew", "deskew", "turn the image to the rolling direction of its circumferential grooves "
            "(reports rotation_deg)", type=FLAG),
    Setting("crop", "crop", "auto: drop the background margins around the tread band (reports the crop box; "
            "--width-mm/--length-mm are then the band's); none", type=str, metavar="auto|none"),
    Setting("cleanup-mm2", "cleanup_area", f"specks and holes up to this area are removed [mm²] ({DEFAULT})",
            MM**2, "mm²"),
    Setting("it-threshold", "it_threshold", f"contact fraction at which IT = 1 ({DEFAULT})", type=_unit_interval),
    Setting("rib-law", "rib_factor_law", f"rib-factor law: {{choices}} ({DEFAULT})", type=str, metavar="LAW"),
    Setting("pitch-sequence", "pitch_sequence", "pitch letters around the tire, e.g. SMLLMS (an image needs "
            "--tire-size or --circumference-mm with it)", type=str, metavar="SEQ"),
)

FOOTPRINT = (
    Setting("kind", "kind", f"{{choices}} ({DEFAULT}; a --map makes it measured)", type=str, metavar="KIND"),
    Setting("length-mm", "length", f"centre contact length L [mm]; with a map, the length its rows cover ({DEFAULT})",
            MM, "mm", P),
    Setting("width-mm", "width", f"contact width W [mm]; with a map, the width its columns cover ({DEFAULT})",
            MM, "mm", P),
    Setting("shoulder-ratio", "shoulder_ratio", "shoulder/centre contact length, 0..2: 1 rectangle, <1 rounded "
            f"(0 ellipse), >1 butterfly ({DEFAULT})"),
    Setting("shape-exponent", "shape_exponent", "outline exponent m, 1..50: 2 elliptic edges, large square "
            f"corners ({DEFAULT})"),
    Setting("profile", "profile", f"longitudinal profile: {{choices}} ({DEFAULT})", type=str, metavar="PROFILE"),
    Setting("exponent", "exponent", f"exponent n of 1 - |xi|^n of the power profile ({DEFAULT})"),
    Setting("ramp", "ramp", f"trapezoid edge ramp as a share of the half length, (0, 1] ({DEFAULT})"),
    Setting("lateral", "lateral", f"lateral profile: {{choices}}; crowned = centre high, saddle = shoulders high "
            f"({DEFAULT})", type=str, metavar="SHAPE"),
    Setting("lateral-strength", "lateral_strength", "lateral strength c in [0, 1]: the low side at 1 - c of the "
            f"high side ({DEFAULT})"),
    Setting("cop-shift", "cop_shift", f"centre of pressure ahead of the patch centre, share of L ({DEFAULT})"),
    Setting("invert", "map_invert", f"with an image map: dark is high pressure ({DEFAULT})", type=FLAG),
    Setting("threshold", "map_threshold", f"with a map: values <= this are no contact ({DEFAULT})"),
)

ROAD = (
    Setting("kind", "kind", f"road surface: {{choices}} ({DEFAULT})", type=str, metavar="KIND"),
    Setting("mpd-mm", "mpd", f"target MPD of a random/aggregate road [mm] ({DEFAULT})", MM, "mm", P),
    Setting("wavelength-mm", "wavelength", f"sine wavelength [mm] ({DEFAULT})", MM, "mm", P),
    Setting("amplitude-mm", "amplitude", f"sine amplitude [mm] ({DEFAULT})", MM, "mm"),
    Setting("direction-deg", "direction", "sine wave direction from the rolling direction [deg], 0 = ridges "
            f"across the road ({DEFAULT})", unit="deg"),
    Setting("stone-mm", "stone_size", f"aggregate: largest stone size [mm] ({DEFAULT})", MM, "mm", P),
    Setting("coverage", "coverage", f"aggregate: covered share, (0, 0.99] ({DEFAULT})"),
    Setting("hurst", "hurst", f"random: Hurst exponent H, (0, 1] ({DEFAULT})"),
    Setting("rolloff-mm", "rolloff", f"random: roll-off wavelength [mm] ({DEFAULT})", MM, "mm", P),
    Setting("file-dx-mm", "file_spacing", "sample spacing along the road of a file without coordinates [mm]",
            MM, "mm", P),
    Setting("file-dy-mm", "file_lateral_spacing", "lateral sample spacing of a file without coordinates [mm] "
            "(default the spacing along)", MM, "mm", P),
    Setting("file-unit-mm", "file_unit", f"CSV/.npy values are in this many mm ({DEFAULT})", MM, "mm", P),
    Setting("seed", "seed", f"random seed: the road is reproducible from it ({DEFAULT})", type=int),
)

BEDDING = (
    Setting("stiffness", "stiffness", "Winkler bedding stiffness k [N/mm³] (default: the compound's E/h)",
            NEWTON_PER_CUBIC_MILLIMETRE, "N/mm³"),
    Setting("reference-percentile", "reference_percentile", "h_ref as this percentile of the road heights under "
            f"the patch, [0, 100] ({DEFAULT})"),
)

CONTACT = (
    Setting("contact", "contact", "texture pressure R from: winkler (a bedding, R = k*max(h - h_ref, 0)) or "
            f"halfspace (an elastic half-space pressed on the road, solved with Tamaas) ({DEFAULT})", type=str,
            metavar="MODEL"),
    Setting("poisson", "poisson", f"half-space: Poisson's ratio of the tread rubber, (0, 0.5) ({DEFAULT})"),
    Setting("contact-element-mm", "contact_element_size", "half-space: largest cell of the contact grid [mm], at "
            "most the element size; a finer grid builds the road on it (default: the element size)", MM, "mm", P),
)

COMPOUND = (
    Setting("tread-modulus-mpa", "modulus", f"tread modulus E [MPa] ({DEFAULT}: the paper's 520 psi)",
            MEGAPASCAL, "MPa", P),
    Setting("tread-density", "density", f"tread mass density [kg/m³] ({DEFAULT})", 1.0, "kg/m³", P),
    Setting("tread-depth-mm", "depth", f"tread depth h [mm] ({DEFAULT}: the paper's 0.3 in)", MM, "mm", P),
)


#: The belt's options (`treadex response`, `treadex design`): --belt-STEM sets belt.FIELD (SI; lengths in mm).
BELT = (
    Setting("radius-mm", "radius", "belt radius R [mm] (default: the tread band's circumference / 2π)",
            MM, "mm"),
    Setting("width-mm", "width", "belt width b [mm] (default: the tread width)", MM, "mm"),
    Setting("mass-per-area", "mass_per_area", f"mass per area m'' [kg/m²] ({DEFAULT})", unit="kg/m²"),
    Setting("bending-x", "bending_x", f"circumferential bending stiffness B_x [N·m] ({DEFAULT})", unit="N·m"),
    Setting("bending-y", "bending_y", f"lateral bending stiffness B_y [N·m] ({DEFAULT})", unit="N·m"),
    Setting("bending-xy", "bending_xy", f"twisting bending stiffness B_xy [N·m] ({DEFAULT})", unit="N·m"),
    Setting("tension-x", "tension_x", f"circumferential tension T_x [N/m] ({DEFAULT})", unit="N/m"),
    Setting("tension-y", "tension_y", f"lateral tension T_y [N/m] ({DEFAULT})", unit="N/m"),
    Setting("foundation", "foundation", f"foundation stiffness per area s [N/m³] ({DEFAULT})", unit="N/m³"),
    Setting("loss-factor", "loss_factor", f"loss factor η ({DEFAULT})"),
    Setting("loss-exponent", "loss_exponent", f"η(f) = η·(f/f_ref)^exponent, [-1, 1] ({DEFAULT})"),
    Setting("loss-reference-hz", "loss_reference_frequency", f"f_ref of the loss law [Hz] ({DEFAULT})", unit="Hz"),
    Setting("fmax", "upper_frequency", f"upper frequency of the outputs [Hz] ({DEFAULT})", unit="Hz"),
    Setting("mode-cutoff", "mode_cutoff", f"modes up to this natural frequency are summed [Hz] ({DEFAULT})",
            unit="Hz"),
    Setting("point-lateral-mm", "point_lateral", f"lateral position of the output points [mm] ({DEFAULT})",
            MM, "mm"),
    Setting("radiation-length-mm", "radiation_length", "arc of the belt counted by the radiated-power proxy "
            f"[mm] ({DEFAULT})", MM, "mm"),
    Setting("radiation-efficiency", "radiation_efficiency", f"radiation efficiency σ ({DEFAULT})"),
    Setting("horn-gain-db", "horn_gain_db", f"horn-effect gain of the radiated power [dB] ({DEFAULT})", unit="dB"),
    Setting("rotation", "rotation", "the belt's material moves through the patch: its waves are Doppler-shifted by "
            f"±n·V/R (kinematics only) ({DEFAULT})", type=FLAG),
)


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
        action = parser.add_argument(f"--{prefix}{s.stem}", **kwargs)
        action.design_field = (section, s.field, s.scale, s.unit)


def _probe(text):
    try:
        row, col = (int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROW,COL of a patch element, got {text!r}") from None
    return row, col


def add_tread_options(parser, saved=False):
    """SOURCE and the options that turn a tread image into T and IT (``saved``: also ``--tread tread.npz``)."""
    parser.add_argument("source", nargs="?", metavar="SOURCE", help="tread image path or library pattern name")
    if saved:
        parser.add_argument("--tread", metavar="tread.npz",
                            help="a saved TreadPattern (`treadex tread --out`) instead of SOURCE: T and IT as saved")
    _add(parser, TREAD, "", "tread")
    parser.add_argument("--annotations", metavar="A.json", default=None,
                        help="rib-height annotations (points → ratios; default: the pattern's own)")
    around = parser.add_mutually_exclusive_group()
    around.add_argument("--circumference-mm", type=positive, default=None, help="tread-band circumference [mm]")
    around.add_argument("--tire-size", metavar="205/55R16", default=None,
                        help="ISO metric tire size giving the circumference, e.g. 205/55R16 or '205/55R16 91V' "
                        "(default: the pattern's)")


def add_footprint_options(parser, prefix=""):
    """The options that define G (``--patch-…`` in ``treadex roll``)."""
    _add(parser, FOOTPRINT, prefix, "footprint")
    parser.add_argument(f"--{prefix}map", dest=_dest(prefix, "map"), metavar="FILE", default=None,
                        help="measured pressure map: CSV grid or grey image (makes the footprint measured)")


def add_road_options(parser, prefix=""):
    """The options that define the road texture (``--road-…`` in ``treadex roll``)."""
    _add(parser, ROAD, prefix, "road")
    parser.add_argument(f"--{prefix}file", dest=_dest(prefix, "file"), metavar="F", default=None,
                        help="road height file with the file kind: .csv (grid, x,y,z or x,z profile), .npy or .crg")


def add_bedding_options(parser, density=True):
    """The bedding (``--stiffness``, ``--reference-percentile``), contact model and compound options."""
    _add(parser, BEDDING, "", "road")
    _add(parser, CONTACT, "", "road")
    _add(parser, COMPOUND if density else tuple(s for s in COMPOUND if s.field != "density"), "", "compound")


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
    load = run.add_mutually_exclusive_group()
    load.add_argument("--load-n", type=positive, help="wheel load [N] (required unless --project gives it)")
    load.add_argument("--load-lbf", type=positive, help="wheel load [lbf]")
    speed = run.add_mutually_exclusive_group()
    speed.add_argument("--speed-kmh", type=positive, help="rolling speed [km/h] (required unless --project gives it)")
    speed.add_argument("--speed-mph", type=positive, help="rolling speed [mph]")
    length = run.add_mutually_exclusive_group()
    length.add_argument("--revolutions", type=positive, help=f"run length in wheel revolutions ({DEFAULT})"
                        ).design_field = ("operating", "revolutions", 1.0, "")
    length.add_argument("--distance-m", type=positive, help="run length [m]")
    length.add_argument("--duration-s", type=positive, help="run length [s]")
    fmax = run.add_argument("--fmax", type=positive, help="upper frequency of interest [Hz]: warns when Nyquist or "
                            f"the quasi-static limit lies below ({DEFAULT})")
    fmax.design_field = ("analysis", "upper_frequency", 1.0, "Hz")
    run.add_argument("--probe", type=_probe, action="append", default=None, metavar="ROW,COL",
                     help="follow the force of this patch element (row 0 = leading edge); repeatable; replaces "
                     "the project's probes")
    run.add_argument("--start-row", type=int, help=f"tread row at the leading edge at t = 0 ({DEFAULT})"
                     ).design_field = ("operating", "start_row", 1.0, "")
    add_units_option(run, default=None, help="unit system of the printed values (default: the project's, else si)")


def add_belt_options(parser):
    """``--belt plate|ring`` and the ``--belt-…`` options of the belt the excitation drives (:mod:`core.response`)."""
    parser.add_argument("--belt", choices=("plate", "ring"), default=None,
                        help="belt model: plate (lateral modes) or ring (laterally uniform) (default: the project's, "
                        "else plate)")
    _add(parser, BELT, "belt-", "belt")


# --------------------------------------------------------------------------- reading the options
def _spec(cls, field):
    for f in dataclasses.fields(cls):
        if f.name == field:
            return f.metadata
    raise KeyError(field)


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
    u = f" {unit}" if unit else ""
    if not math.isfinite(value):
        raise TreadexError(f"{flag}: must be finite, got {value}")
    from .._settings import range_rule

    low = None if spec["low"] is None else spec["low"] / scale
    high = None if spec["high"] is None else spec["high"] / scale
    rule = range_rule(value, low, high, spec["low_open"], spec["high_open"], u)
    if rule:
        raise TreadexError(f"{flag}: {rule}, got {value:g}{u}")
    return value


def _given(args, settings, prefix, cls):
    """{field: SI value} of the ``settings`` given on the command line, each checked as typed."""
    changes = {}
    for s in settings:
        value = getattr(args, _dest(prefix, s.stem), None)
        if value is None:
            continue
        check_in_option_unit(f"--{prefix}{s.stem}", value, _spec(cls, s.field), s.scale, s.unit)
        changes[s.field] = value * s.scale if s.scale != 1.0 else value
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

    changes = _given(args, TREAD, "", TreadDesign)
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
    if args.pitch_sequence is not None and tread.saved is None and resolved.band == "image":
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
        return TreadDesign.from_image(*_file_parts(read_input("SOURCE", path)), **changes)
    if source in list_patterns():
        return TreadDesign(pattern=source, **changes)
    if path.suffix or "/" in source or "\\" in source:
        raise TreadexError(f"SOURCE: file not found: {source}")
    raise TreadexError(f"SOURCE: {source!r} is neither an image file nor a library pattern; valid: "
                       f"{', '.join(list_patterns())}")


def footprint_from_args(args, base=None, prefix=""):
    """The :class:`~core.design.FootprintDesign` of the footprint options (over ``base``, default the design's)."""
    from ..design import FootprintDesign

    base = FootprintDesign() if base is None else base
    changes = _given(args, FOOTPRINT, prefix, FootprintDesign)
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
    contact = _given(args, CONTACT, "", RoadDesign)
    changes = _given(args, ROAD, prefix, RoadDesign) | _given(args, BEDDING, "", RoadDesign) | contact
    flag = lambda stem: f"--{prefix}{stem}"  # noqa: E731 - the option's name as the user typed it
    if changes.get("contact", base.contact) == "winkler":
        for s in CONTACT[1:]:
            if s.field in contact:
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
    changes = {}
    for s in COMPOUND:
        value = getattr(args, _dest("", s.stem), None)
        if value is not None:
            changes[s.field] = value * s.scale
    return _replace(base, changes)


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
    from ..design import BeltDesign

    changes = {f"belt.{name}": value for name, value in _given(args, BELT, "belt-", BeltDesign).items()}
    if getattr(args, "belt", None) is not None:
        changes["belt.model"] = args.belt
    return design.replace(changes) if changes else design


def design_from_args(args):
    """The :class:`~core.design.Design` a command line describes.

    The base is ``Design.load(--project)`` when given, else ``Design()``; the options
    given override it. Without ``--project`` the tread source, the load and the speed
    must be given: a tire engineer states the operating point of a run.
    """
    from ..design import AnalysisDesign, Design, OperatingDesign

    project = load_project(args.project) if args.project else None
    if project is None:
        if args.load_n is None and args.load_lbf is None:
            raise TreadexError("load: give --load-n or --load-lbf (or --project)")
        if args.speed_kmh is None and args.speed_mph is None:
            raise TreadexError("speed: give --speed-kmh or --speed-mph (or --project)")
    base = project or Design()
    changes = {
        "tread": tread_from_args(args, base.tread if project else None),
        "footprint": footprint_from_args(args, base.footprint, "patch-"),
        "road": road_from_args(args, base.road, "road-"),
        "compound": compound_from_args(args, base.compound),
    }
    # each value checked as typed, so that a refusal reads in the option's own unit
    for flag, value, field, scale, unit in (("--load-n", args.load_n, "load", 1.0, "N"),
                                            ("--load-lbf", args.load_lbf, "load", POUND_FORCE, "lbf"),
                                            ("--speed-kmh", args.speed_kmh, "speed", KMH, "km/h"),
                                            ("--speed-mph", args.speed_mph, "speed", MPH, "mph"),
                                            ("--revolutions", args.revolutions, "revolutions", 1.0, ""),
                                            ("--distance-m", args.distance_m, "distance", 1.0, "m"),
                                            ("--duration-s", args.duration_s, "duration", 1.0, "s")):
        if value is not None:
            check_in_option_unit(flag, value, _spec(OperatingDesign, field), scale, unit)
    if args.load_n is not None:
        changes["operating.load"] = args.load_n
    elif args.load_lbf is not None:
        changes["operating.load"] = args.load_lbf * POUND_FORCE
    if args.speed_kmh is not None:
        changes["operating.speed"] = args.speed_kmh * KMH
    elif args.speed_mph is not None:
        changes["operating.speed"] = args.speed_mph * MPH
    run_length = {"revolutions": args.revolutions, "distance": args.distance_m, "duration": args.duration_s}
    if any(v is not None for v in run_length.values()):
        changes |= {f"operating.{k}": v for k, v in run_length.items()}
    if args.start_row is not None:
        check_in_option_unit("--start-row", args.start_row, _spec(OperatingDesign, "start_row"))
        changes["operating.start_row"] = args.start_row
    if args.fmax is not None:
        check_in_option_unit("--fmax", args.fmax, _spec(AnalysisDesign, "upper_frequency"), unit="Hz")
        changes["analysis.upper_frequency"] = args.fmax
    if args.probe is not None:
        for row, col in args.probe:
            if row < 0 or col < 0:
                raise TreadexError(f"--probe: {row},{col} must name a patch element (row, column >= 0)")
        changes["analysis.probes"] = tuple(args.probe)
    if args.units is not None:
        changes["units"] = args.units.upper()
    return base.replace(changes)
