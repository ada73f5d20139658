"""``treadex footprint``: the global pressure distribution G over the contact patch.

The options build the footprint of a design (:class:`~core.design.FootprintDesign`,
the ``--patch-…`` options of ``treadex roll``) and :func:`core.simulation.build_footprint`
lays it on the ``--element-mm`` grid.
"""

import sys

import numpy as np

from ..units import MILLIMETRE
from ._common import DesignHelpFormatter, add_json_option, emit_json, positive
from ._design_args import add_footprint_options, footprint_from_args

EPILOG = """examples:
  treadex footprint --length-mm 150 --width-mm 160 --shoulder-ratio 0.9 --cop-shift 0.03 --json
  treadex footprint --length-mm 150 --width-mm 160 --profile power --exponent 4 \\
      --lateral saddle --lateral-strength 0.2 --preview g.png
  treadex footprint --map film.png --invert --length-mm 180 --width-mm 170 --element-mm 2
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "footprint",
        help="global pressure distribution G of the contact patch (for Eq. 4-8)",
        description="Build G on the element grid from an outline and pressure profiles, or from a "
        "measured pressure map (--map), normalised to mean 1 over the contact elements. "
        "Row 0 is the leading edge; x is forward from the patch centre.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_footprint_options(parser)
    parser.add_argument("--element-mm", type=positive, default=1.0, help="element length dx [mm] (default 1)")
    parser.add_argument("--element-width-mm", type=positive, help="element width dy [mm] (default dx)")
    parser.add_argument("--preview", metavar="G.png", help="write a colour-mapped PNG of G")
    parser.add_argument("--out", metavar="G.csv", help="write G as a CSV grid (row 0 = leading edge)")
    add_json_option(parser)
    parser.set_defaults(run=run)


def footprint_of_args(args):
    """The footprint design of the options and G built on the ``--element-mm`` grid."""
    from ..simulation import build_footprint

    design = footprint_from_args(args)
    dx = args.element_mm * MILLIMETRE
    dy = dx if args.element_width_mm is None else args.element_width_mm * MILLIMETRE
    return design, build_footprint(design, dx, dy)


def _clean(value_mm):
    """Round-off (below 1 nm) reported as 0, so a symmetric patch prints +0.0000."""
    return 0.0 if abs(value_mm) < 1e-6 else value_mm


def run(args):
    design, fp = footprint_of_args(args)
    mm = MILLIMETRE
    if args.preview:
        from ._preview import write_preview

        write_preview(args.preview, fp.G, 0.0, fp.g_max, blank=~fp.mask)
    if args.out:
        np.savetxt(args.out, fp.G, delimiter=",", fmt="%.10g")
    report = {
        "model": fp.parameters["model"],
        "rows": fp.shape[0],
        "cols": fp.shape[1],
        "element_mm": fp.dx / mm,
        "element_width_mm": fp.dy / mm,
        "contact_elements": int(fp.mask.sum()),
        "contact_area_mm2": fp.contact_area / mm**2,
        "cop_x_mm": _clean(fp.cop_x / mm),
        "cop_y_mm": _clean(fp.cop_y / mm),
        "cop_shift": _clean(fp.cop_x / mm) / (design.length / mm),
        "g_mean": fp.g_mean,
        "g_max": fp.g_max,
        "parameters": dict(fp.parameters) | ({"file": design.map.filename} if design.kind == "measured" else {}),
        "preview": args.preview,
        "out": args.out,
    }
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"G ({report['model']}) on {fp.shape[0]} x {fp.shape[1]} elements of "
              f"{report['element_mm']:g} x {report['element_width_mm']:g} mm (row 0 = leading edge)\n")
    out.write(f"contact area     {report['contact_area_mm2']:.6g} mm²  "
              f"({report['contact_elements']} contact elements)\n")
    out.write(f"centre of press. x = {report['cop_x_mm']:+.4f} mm "
              f"({100 * report['cop_shift']:+.3f} % of L, + = ahead), "
              f"y = {report['cop_y_mm']:+.4f} mm\n")
    out.write(f"G                mean {report['g_mean']:.6f} over contact, max {report['g_max']:.4f}\n")
    if args.preview:
        out.write(f"preview          {args.preview}\n")
    return 0
