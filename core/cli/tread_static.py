"""``treadex tread-static``: carcass-line stress of a square-edged block (paper Fig. 8)."""

import sys

from ._common import emit_json
from ._fe_args import add_fe_command, mechanics_of, model_report, open_fe_case

EPILOG = """examples:
  treadex tread-static --block-width-in 0.6
  treadex tread-static --block-width-in 0.6 --undertread-in 0 --json   # block bonded at its root
  treadex tread-static --model finite-strain --friction 0.6 --compression 10   # rigid road, Coulomb friction
"""


def register(subparsers):
    add_fe_command(
        subparsers, "tread-static",
        help="carcass-line stress and edge-to-centre ratio of a square block (Fig. 8)",
        description="Plane-strain FE of a square-edged block under uniform contact displacement; "
        "prints the vertical stress along the bonded carcass line and the ratio of the mean stress "
        "over the edge band (the paper's 0.060 in element) to the stress under the block centre.",
        epilog=EPILOG, run=run, slip=True, model=True,
    )


def run(args):
    from ..mechanics.fe_static import STATIC_ELEMENT_SIZE, single_block

    mechanics = mechanics_of(args)
    case = open_fe_case(args, STATIC_ELEMENT_SIZE)
    units, section, size, small = case.units, case.section, case.element_size, case.small
    finite = None
    if mechanics.model == "finite-strain":
        from ..mechanics import finite_strain

        finite = finite_strain.single_block(section, size, **mechanics.finite_strain_options())
        result = finite.result
    else:
        result = single_block(section, size, grip=not args.slip)
    carcass = result.carcass
    report = case.report({
        "edge_to_centre_ratio": result.edge_to_centre_ratio,
        "edge_pressure": units.from_si("pressure", result.edge_pressure),
        "centre_pressure": units.from_si("pressure", result.centre_pressure),
        "pressure_unit": units.label("pressure"),
        f"edge_band_{small}": units.from_si("small_length", result.edge_band),
        f"carcass_x_{small}": units.from_si("small_length", carcass.x),
        "carcass_stress": units.from_si("pressure", carcass.pressure),
        "element_size_mm": size * 1e3,
        **model_report(args, finite),
    })
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    pu = units.label("pressure")
    out.write(f"edge-to-centre ratio {result.edge_to_centre_ratio:.4f}  (paper, Fig. 8: ~1.25)\n")
    if finite is not None:
        out.write(f"finite strain ({finite.model}), μ = {finite.friction:g}, "
                  f"compression {100 * finite.compression:g} % "
                  f"of the tread height, {len(finite.steps)} load steps, {100 * report['slip_fraction']:.0f} % of "
                  "the contact sliding\n")
    out.write(f"edge band mean {report['edge_pressure']:.5g} {pu}, centre {report['centre_pressure']:.5g} {pu}"
              f"  (band {report[f'edge_band_{small}']:.4g} {small})\n")
    out.write(f"carcass line, x from the block centre [{small}] : pressure [{pu}]\n")
    step = max(1, len(carcass.x) // 12)
    for x, p in list(zip(report[f"carcass_x_{small}"], report["carcass_stress"]))[::step]:
        out.write(f"  {x:9.4g} : {p:.5g}\n")
    return 0
