"""``treadex pressures``: Eq. 4-8 on a table of elements (the paper's Table 1 format)."""

import sys

import numpy as np

from .. import _checks
from ..contact.excitation import solve_excitation
from ..errors import TreadexError
from ..roundoff import relative_error_text
from ._common import (
    add_json_option,
    add_units_option,
    emit_json,
    positive,
    read_csv_table,
    units_of,
)

EPILOG = """example (the paper's Table 1):
  treadex pressures patterns/paper_table1.csv --load 75 --area 0.125 --units us
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "pressures",
        help="element pressures and forces from R, G, T, IT (Eq. 4-8)",
        description="Solve Eq. 4-8 for a table of equal elements with columns R, G, T, IT "
        "(any case; R and IT may be absent for Eq. 4-6) and optionally 'element'.",
        epilog=EPILOG,
        formatter_class=__import__("argparse").RawDescriptionHelpFormatter,
    )
    parser.add_argument("table", metavar="TABLE.csv", help="CSV with columns R, G, T, IT")
    parser.add_argument("--load", type=positive, required=True, help="wheel load F_t [N or lbf]")
    parser.add_argument("--area", type=positive, required=True, help="element area A [m² or in²]")
    parser.add_argument("--out", metavar="P.csv", help="write the table with P and force here")
    add_units_option(parser)
    add_json_option(parser)
    parser.set_defaults(run=run)


def _columns(table, path):
    """Map the table's columns, in any case, to G, T and optional R, IT, element."""
    by_name = {}
    for column in table.columns:
        key = str(column).strip().upper()
        if key in by_name:
            raise TreadexError(f"TABLE: column {column!r} appears twice in {path}")
        by_name[key] = column
    for needed in ("G", "T"):
        if needed not in by_name:
            raise TreadexError(
                f"TABLE: missing column {needed!r} in {path} (has {list(map(str, table.columns))})"
            )
    if "IT" not in by_name and "R" in by_name:
        raise TreadexError(f"TABLE: column 'R' needs column 'IT' in {path} (Eq. 7)")

    def numbers(key):
        values = np.asarray(table[by_name[key]])
        try:
            return values.astype(float)
        except (TypeError, ValueError):
            raise TreadexError(f"TABLE: column {key!r} holds non-numbers in {path}") from None

    columns = {key: numbers(key) for key in ("G", "T", "R", "IT") if key in by_name}
    if "ELEMENT" in by_name:
        columns["element"] = table[by_name["ELEMENT"]].tolist()
    else:
        columns["element"] = list(range(1, len(table) + 1))
    return columns


def run(args):
    units = units_of(args)
    table = read_csv_table(args.table)
    if table.empty:
        raise TreadexError(f"TABLE: no rows in {args.table}")
    cols = _columns(table, args.table)
    R = cols.get("R")
    IT = cols.get("IT")
    if R is None and IT is not None:
        R = np.zeros_like(IT)
    if R is not None:  # check in the user's units so the message quotes their value
        _checks.non_negative("R", _checks.as_finite_array("R", R))
        R = units.to_si("pressure", R)
    result = solve_excitation(
        units.to_si("force", args.load), units.to_si("area", args.area), cols["G"], cols["T"], R, IT
    )
    pressure = units.from_si("pressure", result.pressure)
    force = units.from_si("force", result.force)
    p_unit, f_unit = units.label("pressure"), units.label("force")
    if args.out:
        import pandas as pd

        out = pd.DataFrame({"element": cols["element"]})
        for key in ("R", "G", "T", "IT"):
            if key in cols:
                out[key] = cols[key]
        out[f"P [{p_unit}]"] = pressure
        out[f"force [{f_unit}]"] = force
        out.to_csv(args.out, index=False)
    if args.json:
        emit_json(
            {
                "units": units.name,
                "pressure_unit": p_unit,
                "force_unit": f_unit,
                "p_avg": units.from_si("pressure", result.p_avg),
                "element": cols["element"],
                "pressure": pressure,
                "force": force,
                "total_force": units.from_si("force", result.total_force),
                "load": args.load,
                "equilibrium_error": result.equilibrium_error,
            }
        )
        return 0
    out = sys.stdout
    out.write(f"P_avg = {units.from_si('pressure', result.p_avg):.6g} {p_unit}\n")
    out.write(f"{'element':>8} {'P [' + p_unit + ']':>12} {'force [' + f_unit + ']':>14}\n")
    for element, p, f in zip(cols["element"], pressure, force):
        out.write(f"{str(element):>8} {p:12.4f} {f:14.5f}\n")
    out.write(
        f"sum(P*A) = {units.from_si('force', result.total_force):.10g} {f_unit} "
        f"(load {args.load:g} {f_unit}, relative error {relative_error_text(result.equilibrium_error)})\n"
    )
    return 0
