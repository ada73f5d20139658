"""The parser and the opening of ``run()`` shared by the FE commands: tread-static, tread-frf and rib-factor."""

import argparse
from dataclasses import dataclass

from ._common import add_json_option, add_units_option, units_of
from ._tread_args import add_section_options, element_size_of, section_from_args, section_report


def friction_value(text):
    """``--friction``: a Coulomb coefficient >= 0, or ``inf`` (no slip)."""
    from ..errors import TreadexError
    from ..mechanics.contact_friction import friction_coefficient

    try:
        return friction_coefficient(text)
    except TreadexError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def add_model_options(parser):
    """``--model``, ``--friction``, ``--compression``, ``--material`` and ``--mooney-rivlin-share``."""
    from ..mechanics.hyperelastic import MODELS

    group = parser.add_argument_group("finite strain (--model finite-strain)")
    parser.add_argument("--model", choices=("linear", "finite-strain"), default="linear",
                        help="linear small-strain FE with imposed contact (default), or finite strain with a "
                        "rigid road and Coulomb friction")
    group.add_argument("--friction", type=friction_value, default=float("inf"), metavar="MU",
                       help="Coulomb coefficient μ of the road contact, 0 frictionless, inf no slip (default inf)")
    group.add_argument("--compression", type=float, default=10.0, metavar="PCT",
                       help="road displacement in %% of the tread height (default 10)")
    group.add_argument("--material", choices=MODELS, default=MODELS[0], help="rubber energy (default neo-hookean)")
    group.add_argument("--mooney-rivlin-share", type=float, default=0.0, metavar="BETA",
                       help="C01/(C10 + C01) of the Mooney-Rivlin energy, in [0, 1) (default 0)")


def finite_strain_options(args):
    """Keyword arguments of :mod:`core.mechanics.finite_strain` from the parsed options (compression as a ratio)."""
    from ..errors import TreadexError

    if args.slip:
        raise TreadexError("--slip: the finite-strain road has Coulomb friction; use --friction 0 for no friction")
    if not 0 < args.compression < 50:
        raise TreadexError(f"--compression: must lie in (0, 50) % of the tread height, got {args.compression!r}")
    return {"compression": args.compression / 100.0, "friction": args.friction, "model": args.material,
            "mooney_rivlin_share": args.mooney_rivlin_share}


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
