"""The ``treadex`` command line.

Each subcommand lives in its own module of this package and exposes
``register(subparsers)``; modules are discovered, so adding a command means
adding a module. Bad input exits with status 2 and one line on stderr.
"""

import argparse
import importlib
import pkgutil
import sys

from ..errors import TreadexError


class _Parser(argparse.ArgumentParser):
    """argparse with one-line usage errors (status 2, no usage dump)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def build_parser():
    """The full ``treadex`` parser with every discovered subcommand."""
    parser = _Parser(
        prog="treadex",
        description="Tread-pattern excitation of a rolling tire (Eq. 1-8 of the paper).",
    )
    subparsers = parser.add_subparsers(
        dest="command", required=True, metavar="COMMAND", parser_class=_Parser
    )
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if not info.name.startswith("_"):
            importlib.import_module(f"{__name__}.{info.name}").register(subparsers)
    return parser


def main(argv=None):
    """Run the CLI; returns the process exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args) or 0
    except TreadexError as exc:
        print(f"treadex {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # unreadable or unwritable files are bad input too
        where = f"{exc.filename}: " if exc.filename is not None else ""
        detail = exc.strerror or str(exc).splitlines()[0]
        print(f"treadex {args.command}: error: {where}{detail}", file=sys.stderr)
        return 2
    except (OverflowError, MemoryError) as exc:  # a finite input so large the arithmetic cannot hold it
        detail = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"treadex {args.command}: error: an input is too large to compute with ({detail})", file=sys.stderr)
        return 2
