"""Helpers shared by the subcommands: units option, JSON and table output."""

import argparse
import json
import math
import sys

import numpy as np

from ..errors import TreadexError
from ..units import unit_system


def positive(text):
    """argparse type: a finite number > 0, checked in the user's own units."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def add_units_option(parser, default="si"):
    """Add ``--units si|us``; the command reads and writes in that system."""
    parser.add_argument(
        "--units",
        type=str.lower,
        choices=("si", "us"),
        default=default,
        help=f"unit system of inputs and outputs (default: {default})",
    )


def add_json_option(parser):
    """Add ``--json``: print one JSON object instead of a readable table."""
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def units_of(args):
    """The :class:`~core.units.UnitSystem` chosen on the command line."""
    return unit_system(args.units)


def _plain(value):
    """Convert numpy scalars and arrays to JSON-ready Python values."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def emit_json(payload, stream=None):
    """Print ``payload`` as one JSON object (NaN/inf become null)."""
    json.dump(_plain(payload), stream or sys.stdout, indent=2, ensure_ascii=False)
    (stream or sys.stdout).write("\n")


def read_csv_table(path, name="TABLE"):
    """Read a CSV file into a DataFrame, turning parse failures into TreadexError."""
    import pandas as pd

    try:
        return pd.read_csv(path)
    except FileNotFoundError:
        raise TreadexError(f"{name}: file not found: {path}") from None
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise TreadexError(f"{name}: cannot read CSV {path}: {first}") from None


class Prefixed:
    """Adds a parser's options under a prefix: ``--length-mm`` → ``--patch-length-mm``.

    Lets one command reuse another command's option set (``treadex roll`` takes
    the footprint and road options as ``--patch-…`` and ``--road-…``).
    """

    def __init__(self, parser, prefix):
        self.parser = parser
        self.prefix = prefix

    def add_argument(self, flag, **kwargs):
        name = flag[2:]
        kwargs.setdefault("dest", f"{self.prefix}{name}".replace("-", "_"))
        return self.parser.add_argument(f"--{self.prefix}{name}", **kwargs)


def strip_prefix(args, prefix):
    """The options added through :class:`Prefixed` ``prefix``, under their plain names."""
    key = prefix.replace("-", "_")
    return argparse.Namespace(**{k[len(key):]: v for k, v in vars(args).items() if k.startswith(key)})
