"""``treadex report``: the designer's HTML report, headless (same options as ``treadex roll``, or a project)."""

import argparse
import warnings

from ..errors import TreadexWarning
from ._roll_args import add_roll_options, project_state, rolling_run_from_args

EPILOG = """examples:
  treadex report summer-4rib --load-n 4000 --speed-kmh 80 --out report.html
  treadex report --project design.treadex.json --out report.html

The report is one self-contained HTML file (all JavaScript and CSS inline): it opens offline.
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "report",
        help="self-contained HTML report of a rolling run (as `treadex roll`, or --project FILE)",
        description="Roll as `treadex roll` does (or restore a .treadex.json project saved by the app) and write "
        "an offline HTML report: parameters, tread maps, heatmaps, histories, spectra and validation notes.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_roll_options(parser)
    parser.add_argument("--out", metavar="report.html", required=True, help="HTML file to write")
    parser.add_argument("--title", default="treadex report", help="report title")
    parser.set_defaults(run=run)


def _from_project(path):
    state = project_state(path)
    snap = state.snapshot()
    parameters = snap["settings"] | {"annotations": {"regions": snap["annotations"]}}
    return state.run, parameters, state.tread_result, state.notes, state.operating.units


def _from_options(args):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", TreadexWarning)
        run = rolling_run_from_args(args)
    skip = {"run", "out", "title", "project", "command"}
    options = {k: v for k, v in sorted(vars(args).items()) if k not in skip and v not in (None, False, [])}
    notes = sorted({str(w.message).splitlines()[0] for w in caught})
    return run, {"command line": options}, None, notes, args.units.upper()


def run(args):
    from pathlib import Path

    from dashboard.report import write_report

    if args.project:
        run_, parameters, tread_result, notes, units = _from_project(args.project)
    else:
        run_, parameters, tread_result, notes, units = _from_options(args)
    missing = write_report(args.out, run_, parameters, tread_result, notes, units, args.title)
    size = Path(args.out).stat().st_size
    print(f"wrote {args.out} ({size / 1e6:.2f} MB, self-contained{'' if not missing else ', missing ' + ', '.join(missing)})")
    print(f"leading-zone peak {run_.dominant_frequency('leading'):.4g} Hz, {run_.kinematics.steps} steps, "
          f"equilibrium error {run_.result.equilibrium_error:.2e}")
    return 0
