"""Helpers shared by the subcommands: units option, JSON and table output, help with the design's defaults."""

import argparse
import csv
import io
import json
import math
import re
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


class _Progress:
    """One status line on a terminal, rewritten in place (``\\r``) and cleared by :meth:`close`."""

    def __init__(self, command, describe, stream):
        self.command, self.describe, self.stream, self.width = command, describe, stream, 0

    def __call__(self, *args):
        text = f"{self.command}: {self.describe(*args)}"
        self.stream.write("\r" + text.ljust(self.width))
        self.stream.flush()
        self.width = len(text)

    def close(self):
        if self.width:
            self.stream.write("\r" + " " * self.width + "\r")
            self.stream.flush()
            self.width = 0


def tty_progress(command, describe, stream=None):
    """A progress callback that shows ``describe(*args)`` on stderr, or None when stderr is not a terminal.

    Files, pipes and the tests see no progress: only the results and the one-line
    errors are printed there.
    """
    stream = sys.stderr if stream is None else stream
    isatty = getattr(stream, "isatty", None)
    if isatty is None or not isatty():
        return None
    return _Progress(command, describe, stream)


def bounded_int(low, high):
    """argparse type: a whole number in [low, high]."""
    def parse(text):
        if not re.fullmatch(r"\s*\d+\s*", str(text)):
            raise argparse.ArgumentTypeError(f"expected a whole number in {low}..{high}, got {text!r}")
        value = int(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must lie in {low}..{high}, got {value}")
        return value

    parse.__name__ = "whole_number"
    return parse


def bounded_float(low, high, unit=""):
    """argparse type: a finite number in [low, high] (``unit`` for the message)."""
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(value) or not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must lie in [{low:g}, {high:g}]{unit}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def add_units_option(parser, default="si", help=None):
    """Add ``--units si|us``; the command reads and writes in that system."""
    parser.add_argument(
        "--units",
        type=str.lower,
        choices=("si", "us"),
        default=default,
        help=help or f"unit system of inputs and outputs (default: {default})",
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

    from ..jsonfile import read_user_file

    data = read_user_file(path, name)
    try:
        header = next(csv.reader(io.StringIO(data.decode("utf-8"))), [])
        table = pd.read_csv(io.BytesIO(data))
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError, csv.Error) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise TreadexError(f"{name}: cannot read CSV {path}: {first}") from None
    seen = {}
    for column in header:
        key = column.strip().lower()
        if key in seen:  # pandas would rename the second one and the first would be used silently
            also = "" if seen[key] == column.strip() else f" (also as {seen[key]!r})"
            raise TreadexError(f"{name}: {path}: column {column.strip()!r} appears twice{also}")
        seen[key] = column.strip()
    from .._checks import complete_table

    return complete_table(f"{name}: {path}", table)


class DesignHelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Help that states the design's own defaults and choices, read from :mod:`core.design` when shown.

    An option made by :mod:`core.cli._design_args` carries ``design_field =
    (section, field, scale, unit)``; ``{default}`` in its help becomes "default:
    the design's 140 mm" and ``{choices}`` the field's valid values. The design is
    imported only here, so building the parser stays fast.
    """

    def _expand_help(self, action):
        text = super()._expand_help(action)
        where = getattr(action, "design_field", None)
        if where is None:
            return text
        return text.replace("{default}", "default: the design's " + design_default(*where)).replace(
            "{choices}", ", ".join(design_choices(*where[:2])))


def design_default(section, field, scale=1.0, unit=""):
    """The default of a design field as an option shows it: ``design_default("footprint", "length", 1e-3, "mm")``."""
    import dataclasses

    from ..design import Design

    value = getattr(getattr(Design(), section), field)
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, (int, float)):
        number = value / scale if scale != 1.0 else value
        return f"{number:.6g}" + (f" {unit}" if unit else "")
    if value is None:
        return "none"
    if isinstance(value, tuple) and not value:
        return "none"
    return str(value) if not dataclasses.is_dataclass(value) else type(value).__name__


def design_choices(section, field):
    """The valid values of a text field of the design."""
    import dataclasses

    from ..design import Design

    cls = type(getattr(Design(), section))
    spec = {f.name: f.metadata for f in dataclasses.fields(cls)}[field]
    return [str(c) for c in spec.get("choices") or ()]
