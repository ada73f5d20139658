"""The parser and the opening of ``run()`` shared by the FE commands: tread-static, tread-frf and rib-factor."""

import argparse
import math
from dataclasses import dataclass

from ._common import add_json_option, add_units_option, units_of
from ._tread_args import add_section_options, element_size_of, section_from_args, section_report


def friction_value(text):
    """``--friction``: a Coulomb coefficient >= 0, or ``inf`` or ``none`` (no slip)."""
    from ..errors import TreadexError
    from ..mechanics.contact_friction import friction_coefficient

    if text.strip().lower() == "none":
        return math.inf
    try:
        return friction_coefficient(text)
    except TreadexError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


#: The finite-strain options: (flag, design field of ``mechanics``, metavar, size of the option's unit in SI).
_FINITE_STRAIN = (("--friction", "friction", "MU", 1.0), ("--compression", "compression", "PCT", 0.01),
                  ("--material", "material", None, 1.0), ("--mooney-rivlin-share", "mooney_rivlin_share", "BETA", 1.0))


def _spec(name):
    from ..design import field_at

    return field_at(f"mechanics.{name}").spec


def add_model_options(parser):
    """``--model`` and the finite-strain options, each typed, checked and documented by its design field."""
    from ..design.sections import MechanicsDesign

    default = MechanicsDesign()
    parser.add_argument("--model", choices=_spec("model")["choices"], default=default.model,
                        help="linear small-strain FE with imposed contact (default), or finite strain with a "
                        "rigid road and Coulomb friction")
    group = parser.add_argument_group("finite strain (--model finite-strain only; defaults: the design's)")
    shown = {"friction": "inf", "compression": f"{100 * default.compression:g}"}
    for flag, name, metavar, _scale in _FINITE_STRAIN:
        spec = _spec(name)
        doc = spec["doc"].rstrip(".").replace("%", "%%")
        value = shown.get(name, getattr(default, name))
        kwargs = {"choices": spec["choices"]} if spec["choices"] else {"metavar": metavar, "type": _NUMBER[name]}
        unit = " [%%]" if name == "compression" else ""
        group.add_argument(flag, default=None, dest=name, help=f"{doc}{unit} (default {value})", **kwargs)


def _float(text):
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


_float.__name__ = "float"
_NUMBER = {"friction": friction_value, "compression": _float, "mooney_rivlin_share": _float}


def mechanics_of(args):
    """The :class:`~core.design.sections.MechanicsDesign` of the parsed ``--model`` and finite-strain options.

    A finite-strain option given with ``--model linear`` is refused (it would change nothing).
    """
    from .._settings import si_value
    from ..design.sections import MechanicsDesign
    from ..errors import TreadexError
    from ._design_args import check_in_option_unit

    given = {name: (flag, getattr(args, name), scale) for flag, name, _m, scale in _FINITE_STRAIN
             if getattr(args, name) is not None}
    if args.model == "linear" and given:
        flag, value, _scale = next(iter(given.values()))
        raise TreadexError(f"{flag}: applies to --model finite-strain only, got {value!r} with --model linear")
    if args.model == "finite-strain" and args.slip:
        raise TreadexError("--slip: the finite-strain road has Coulomb friction; use --friction 0 for no friction")
    values = {}
    for name, (flag, value, scale) in given.items():
        if name == "friction" and math.isinf(value):
            values[name] = None  # the design's "no slip"
            continue
        unit = "%" if name == "compression" else ""
        typed = check_in_option_unit(flag, value, _spec(name), scale, unit)
        values[name] = typed if isinstance(typed, str) else si_value(typed, scale, _spec(name))
    return MechanicsDesign(model=args.model, **values)


def model_report(args, result):
    """The report fields of a finite-strain result (``result`` a FiniteStrainResult, or None for linear)."""
    if result is None:
        return {"model": "linear", "contact": contact_of(args)}
    last = result.steps[-1]
    return {"model": "finite-strain", "material": result.model, "friction": result.friction,
            "compression_percent": 100 * result.compression, "load_steps": len(result.steps),
            "slip_fraction": last.slip_fraction, "reaction_balance": abs(last.road_force - last.base_reaction)
            / last.road_force}


def add_fe_command(subparsers, name, *, help, description, epilog, run, ratio=False, slip=False, options=None,
                   model=False):
    """Add an FE command: the section's options, ``--slip`` if asked, the command's own ``options``, units, JSON.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        Where the command goes.
    name, help, description, epilog : str
        The command's name and texts (the epilog is printed as written).
    run : callable
        ``run(args)``, the command's body.
    ratio : bool
        Whether the section takes ``--ratio`` (required: the rib height / tread height).
    slip : bool
        Whether the command takes ``--slip`` (frictionless contact).
    model : bool
        Whether the command takes ``--model`` and the finite-strain options.
    options : callable, optional
        ``options(parser)`` adds the command's own options after the section's.
    """
    parser = subparsers.add_parser(name, help=help, description=description, epilog=epilog,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    add_section_options(parser, ratio=ratio)
    if slip:
        parser.add_argument("--slip", action="store_true", help="frictionless contact (default: no slip)")
    if model:
        add_model_options(parser)
    if options is not None:
        options(parser)
    add_units_option(parser)
    add_json_option(parser)
    parser.set_defaults(run=run)
    return parser


@dataclass(frozen=True)
class FECase:
    """What an FE command reads from its options: the unit system, the section (SI) and the element size [m]."""

    units: object  #: the :class:`~core.units.UnitSystem` of inputs and outputs
    section: object  #: the :class:`~core.mechanics.section.TreadSection`
    element_size: float | None  #: FE element size [m], or None for the solver's own choice

    @property
    def small(self):
        """The label of small lengths in these units (mm or in)."""
        return self.units.label("small_length")

    def report(self, fields):
        """The JSON report: the unit system, then ``fields``, then the section."""
        return {"units": self.units.name, **fields, "section": section_report(self.section, self.units)}


def open_fe_case(args, default_element_size):
    """The :class:`FECase` of the parsed options (``default_element_size`` [m] when none is given, or None)."""
    units = units_of(args)
    return FECase(units, section_from_args(args, units), element_size_of(args, default_element_size))


def contact_of(args):
    """The contact the command solved: ``"slip"`` (``--slip``) or ``"grip"``."""
    return "slip" if args.slip else "grip"
