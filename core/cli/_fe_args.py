"""The parser and the opening of ``run()`` shared by the FE commands: tread-static, tread-frf and rib-factor."""

import argparse
from dataclasses import dataclass

from ._common import add_json_option, add_units_option, units_of
from ._tread_args import add_section_options, element_size_of, section_from_args, section_report


def add_fe_command(subparsers, name, *, help, description, epilog, run, ratio=False, slip=False, options=None):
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
    options : callable, optional
        ``options(parser)`` adds the command's own options after the section's.
    """
    parser = subparsers.add_parser(name, help=help, description=description, epilog=epilog,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    add_section_options(parser, ratio=ratio)
    if slip:
        parser.add_argument("--slip", action="store_true", help="frictionless contact (default: no slip)")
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
