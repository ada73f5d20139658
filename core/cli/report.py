"""``treadex report``: the designer's HTML report, headless (the options of ``treadex roll``, or a project)."""

import sys

from ..roundoff import relative_error_text
from ._common import DesignHelpFormatter
from ._design_args import add_design_options
from .roll import describe_lines, simulate_args, spectral_lines

EPILOG = """examples:
  treadex report summer-4rib --load-n 4000 --speed-kmh 80 --out report.html
  treadex report --project design.treadex.json --out report.html
  treadex report --project design.treadex.json --road-kind smooth --out smooth.html
  treadex report --project candidate.treadex.json --compare-with baseline.treadex.json --out ab.html

The report is one self-contained HTML file (all JavaScript and CSS inline): it opens offline.
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "report",
        help="self-contained HTML report of a rolling run (as `treadex roll`, or --project FILE)",
        description="Build the design as `treadex roll` does (a .treadex.json project, with the options given "
        "overriding it), simulate it and write an offline HTML report: the design's parameters, tread maps, "
        "heatmaps, histories, spectra and validation notes.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_design_options(parser)
    parser.add_argument("--out", metavar="report.html", required=True, help="HTML file to write")
    parser.add_argument("--title", default="treadex report", help="report title (default: treadex report)")
    parser.add_argument("--compare-with", metavar="BASE.treadex.json",
                        help="add a 'Compared with' section: this design (B) against the project's (A): the fields "
                        "that differ, each metric's change and the change per 1/3-octave band")
    parser.set_defaults(run=run)


def run(args):
    from pathlib import Path

    from ..units import unit_system
    from ._design_args import load_project

    baseline = load_project(args.compare_with, "--compare-with") if args.compare_with else None
    simulation = simulate_args(args)
    from dashboard.report import write_report  # the UI only now: the design and the run are checked

    missing = write_report(args.out, simulation, title=args.title, baseline=baseline)
    for note in simulation.notes:  # as `treadex roll` gives them; the report lists them too
        print(f"treadex report: warning: {note}", file=sys.stderr)
    sys.stderr.flush()
    run_, units = simulation.run, unit_system(simulation.design.units)
    size = Path(args.out).stat().st_size
    absent = "" if not missing else ", missing " + ", ".join(missing)
    print(f"wrote {args.out} ({size / 1e6:.2f} MB, self-contained{absent})")
    window = "rectangular" if run_.periodic else run_.spectrum_window
    print(f"{describe_lines(spectral_lines(run_, units), units.label('force'))}; {run_.kinematics.steps} steps, "
          f"{window} window, equilibrium error {relative_error_text(run_.result.equilibrium_error)}")
    print(f"design key {simulation.design.key}")
    return 0
