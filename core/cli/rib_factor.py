"""``treadex rib-factor``: FE rib factor of two blocks joined by a rib (paper Fig. 9-11)."""

import sys

from ._common import emit_json
from ._fe_args import add_fe_command, mechanics_of, model_report, open_fe_case

EPILOG = """example (the paper's Fig. 9 case, 0.2 in spacing, 25 % rib):
  treadex rib-factor --ratio 0.25 --spacing-in 0.2 --units us
  treadex rib-factor --ratio 0.25 --spacing-in 0.2 --model finite-strain --friction 0   # frictionless road
"""


def register(subparsers):
    add_fe_command(
        subparsers, "rib-factor",
        help="FE rib factor T of a non-contacting rib (Fig. 9-11)",
        description="Plane-strain FE of two blocks joined by a connecting rib under uniform contact "
        "displacement: carcass-line stress at the paper's 5 nodes (rib centre → block centre, "
        "normalised to the least under contact) and the rib factor = stress at the rib centre / "
        "mean stress under contact.",
        epilog=EPILOG, run=run, ratio=True, slip=True, model=True,
    )


def run(args):
    from ..mechanics.fe_static import STATIC_ELEMENT_SIZE, rib_analysis

    mechanics = mechanics_of(args)
    case = open_fe_case(args, STATIC_ELEMENT_SIZE)
    units, section, size, small = case.units, case.section, case.element_size, case.small
    finite = None
    if mechanics.model == "finite-strain":
        from ..mechanics import finite_strain

        finite = finite_strain.rib_analysis(section, size, **mechanics.finite_strain_options())
        result = finite.result
    else:
        result = rib_analysis(section, size, grip=not args.slip)
    report = case.report({
        "rib_factor": result.rib_factor,
        "normalised_stress": result.normalised_stress,
        f"node_x_{small}": units.from_si("small_length", result.node_x),
        "node_pressure": units.from_si("pressure", result.node_pressure),
        "mean_contact_pressure": units.from_si("pressure", result.mean_contact_pressure),
        "pressure_unit": units.label("pressure"),
        "compression_" + small: units.from_si("small_length", result.carcass.compression),
        "element_size_mm": size * 1e3,
        **model_report(args, finite),
    })
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"rib factor T = {result.rib_factor:.4f}  (r = {section.rib_ratio:g}, "
              f"s = {units.from_si('small_length', section.groove_spacing):.4g} {small})\n")
    out.write("node  x [" + small + "]   pressure [" + units.label("pressure") + "]   normalised\n")
    for k, (x, p, n) in enumerate(zip(report[f"node_x_{small}"], report["node_pressure"],
                                      result.normalised_stress), start=1):
        out.write(f"{k:4d}  {x:9.4g}   {p:12.5g}   {n:8.4f}\n")
    out.write("node 1 = rib centre; nodes 2-5 = block edge to block centre (under contact)\n")
    if finite is not None:
        out.write(f"finite strain ({finite.model}), μ = {finite.friction:g}, "
                  f"compression {100 * finite.compression:g} % "
                  f"of the tread height, {len(finite.steps)} load steps\n")
    return 0
