"""``treadex design``: write the design a command line describes as a ``.treadex.json`` project.

``treadex roll --project FILE`` then gives the same numbers as the same options
given to ``treadex roll`` directly: both run the one :class:`~core.design.Design`.
"""

import sys

from ..errors import TreadexError
from ._common import DesignHelpFormatter, add_json_option, emit_json
from ._design_args import add_belt_options, add_design_options, belt_from_args, design_from_args

EPILOG = """examples:
  treadex design summer-4rib --load-n 4000 --speed-kmh 80 --road-kind smooth --out smooth.treadex.json
  treadex design --project smooth.treadex.json --speed-kmh 120 --out fast.treadex.json
  treadex roll --project fast.treadex.json --json
  treadex design --schema > treadex-project.schema.json

Input files (a tread image, a measured footprint, a road file, a saved tread) are
embedded in the project with their SHA-256: the file is the whole design. The key
printed is the design's SHA-256 (the same key `treadex roll --json` prints).
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "design",
        help="write the design of a command line (the options of `treadex roll`) as a .treadex.json project",
        description="Build the design the options describe (over --project FILE when given) and write it as "
        "a .treadex.json project that the app, `treadex roll --project` and `treadex report --project` read.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_design_options(parser)
    add_belt_options(parser.add_argument_group("belt of `treadex response`"))
    parser.add_argument("--out", metavar="FILE.treadex.json", help="project file to write (required unless --schema)")
    parser.add_argument("--schema", action="store_true",
                        help="print the JSON Schema (draft 2020-12) of a project file, generated from the design's "
                        "field declarations (types, SI units, bounds, choices, defaults), and exit")
    add_json_option(parser)
    parser.set_defaults(run=run)


def run(args):
    if args.schema:
        import json

        from ..design import Design

        sys.stdout.write(json.dumps(Design.json_schema(), indent=1, ensure_ascii=False) + "\n")
        return 0
    if not args.out:
        raise TreadexError("--out: give the project file to write (or --schema)")
    design = belt_from_args(args, design_from_args(args))
    path = design.save(args.out)
    if args.json:
        emit_json({"out": str(path), "design_key": design.key, "tread": design.tread.name})
        return 0
    sys.stdout.write(f"wrote {path}\ndesign key {design.key}\n")
    return 0
