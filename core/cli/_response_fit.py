"""``treadex response fit`` and ``treadex response fit-frf``: the belt calibrated to a measured tire.

``treadex response`` stays one command (``treadex response [SOURCE] [options]``); a first
argument ``fit`` or ``fit-frf`` selects one of these actions instead.
"""

import sys
import warnings

from ..errors import TreadexError
from ._common import add_json_option, emit_json, positive

ACTIONS_EPILOG = """actions (calibrating the belt to a measured tire, docs/response.md):
  treadex response fit MODES.csv --belt-mass-kg 4.2 [--design D.treadex.json] [--out fitted.treadex.json]
  treadex response fit-frf FRF.csv --at-mm 0 [--modes MODES.csv] [--out fitted.treadex.json]
  (`treadex response fit --help` lists their options)
"""

FIT_EPILOG = """The modal CSV has the columns n, m, frequency_hz (the unit in the header) and
optionally damping_ratio or loss_factor; n and m left empty make a mode unlabelled
(matched to the model's modes). Frequencies alone fix the stiffnesses over the mass
only: give the belt's mass (--belt-mass-kg, over 2πR·b) or its mass per area, or fit
a mobility too (fit-frf). NAME is one of mass_per_area, bending_x, bending_xy,
bending_y, tension_x, tension_y, foundation, loss_factor, loss_exponent; values SI.
"""


def _fixed(texts):
    """{NAME: value} of ``--fix NAME=VALUE`` (SI)."""
    fixed = {}
    for text in texts or ():
        name, sep, value = text.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = None
        if not sep or not name.strip() or number is None:
            raise TreadexError(f"--fix: expected NAME=VALUE (SI), got {text!r}")
        fixed[name.strip()] = number
    return fixed


def _common_options(parser):
    parser.add_argument("--design", metavar="D.treadex.json", help="start from this project's belt (its tread band "
                        "gives the radius and width it leaves unset; default: the default design)")
    parser.add_argument("--belt", choices=("plate", "ring"), default=None,
                        help="belt model fitted (default: the design's)")
    mass = parser.add_mutually_exclusive_group()
    mass.add_argument("--belt-mass-kg", type=positive, metavar="M",
                      help="the belt's weighed mass: holds m'' = M / (2πR·b)")
    mass.add_argument("--mass-per-area-kg-m2", type=positive, metavar="m", help="hold m'' at this value")
    parser.add_argument("--fix", nargs="+", action="extend", metavar="NAME=VALUE",
                        help="hold a parameter at a value (SI); repeatable")
    parser.add_argument("--free", nargs="+", action="extend", metavar="NAME",
                        help="fit exactly these parameters (default: the model's stiffnesses, the mass unless "
                        "held, and the loss factor when damping or a mobility is given)")
    parser.add_argument("--out", metavar="fitted.treadex.json", help="write the design with the fitted belt")
    add_json_option(parser)


def build_action_parsers(parser_class, prog):
    """{action: parser} of ``treadex response fit`` and ``fit-frf``."""
    fit = parser_class(prog=f"{prog} fit", description="Fit the belt (Kropp's plate, or the ring) to measured "
                       "natural frequencies.", epilog=FIT_EPILOG, formatter_class=_formatter())
    fit.add_argument("modes", metavar="MODES.csv", help="the measured modes")
    _common_options(fit)
    fit.set_defaults(run=run_fit, frf=None)
    frf = parser_class(prog=f"{prog} fit-frf", description="Fit the belt to a measured driving-point mobility "
                       "(and, with --modes, to measured natural frequencies jointly); the level gives the mass.",
                       epilog=FIT_EPILOG, formatter_class=_formatter())
    frf.add_argument("frf", metavar="FRF.csv", help="frequency_hz with mobility_real_m_s_n/mobility_imag_m_s_n or "
                     "magnitude_m_s_n/phase_deg")
    frf.add_argument("--at-mm", type=float, default=0.0, metavar="Y",
                     help="lateral position of the drive from the centre line [mm] (default: 0)")
    frf.add_argument("--modes", metavar="MODES.csv", help="measured modes fitted jointly")
    frf.add_argument("--mobility-cutoff-hz", type=positive, default=None, metavar="F",
                     help="modes summed in the mobility: up to this natural frequency (default: 3 times the highest "
                     "line, at least 2000 Hz)")
    _common_options(frf)
    frf.set_defaults(run=run_fit)
    return {"fit": fit, "fit-frf": frf}


def _formatter():
    import argparse

    return argparse.RawDescriptionHelpFormatter


def attach_actions(parser):
    """Let ``parser`` (``treadex response``) hand a first argument ``fit`` or ``fit-frf`` to that action."""
    actions = build_action_parsers(type(parser), parser.prog)
    whole = parser.parse_known_args

    def parse_known_args(args=None, namespace=None):
        args = list(sys.argv[1:] if args is None else args)
        if args and args[0] in actions:
            return actions[args[0]].parse_known_args(args[1:], namespace)
        return whole(args, namespace)

    parser.parse_known_args = parse_known_args


def run_fit(args):
    from ..design import Design
    from ..response.calibration import fit_design, read_mobility, read_modes
    from ._design_args import load_project

    design = load_project(args.design, "--design") if args.design else Design()
    modes_path = args.modes
    modes = read_modes(modes_path) if modes_path else None
    mobility = read_mobility(args.frf) if args.frf else None
    lateral = getattr(args, "at_mm", 0.0) * 1e-3
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = fit_design(design, modes=modes, mobility=mobility, lateral=lateral, model=args.belt, free=args.free,
                         fixed=_fixed(args.fix), belt_mass=args.belt_mass_kg, mass_per_area=args.mass_per_area_kg_m2,
                         mobility_cutoff=getattr(args, "mobility_cutoff_hz", None))
    for warning in caught:
        print(f"treadex response: warning: {warning.message}", file=sys.stderr)
    values = fit.to_dict()
    if args.out:
        fit.apply(design).save(args.out)
        values["written"] = args.out
    if args.json:
        emit_json(values)
        return 0
    _print_fit(values, sys.stdout)
    return 0


def _print_fit(values, out):
    from ..response.calibration.model import SYMBOLS, UNITS

    what = []
    if values["modes"]:
        what.append(f"{len(values['modes'])} modes, RMS relative error {100 * values['rms_relative_error']:.3g} %")
    if values["mobility"]:
        what.append(f"{len(values['mobility']['bands'])} mobility bands, RMS error "
                    f"{values['mobility']['rms_error_db']:.3g} dB")
    out.write(f"{values['model']} belt fitted to {' and '.join(values['sources'])}: {'; '.join(what)}; condition "
              f"number {values['condition_number']:.3g}\n")
    for name, p in values["parameters"].items():
        out.write(f"  {SYMBOLS[name]:<4} {p['value']:11.5g} {UNITS[name]:<6} ± {p['standard_error']:.3g} "
                  f"({100 * p['relative_standard_error']:.2g} %)\n")
    if values["fixed"]:
        out.write("  held: " + ", ".join(f"{SYMBOLS.get(k, k)} {v:.5g} {UNITS.get(k, '')}"
                                         for k, v in values["fixed"].items()) + "\n")
    if values["modes"]:
        worst = sorted(values["modes"], key=lambda row: -abs(row["relative_error"]))[:3]
        out.write("largest errors: " + ", ".join(
            f"({r['n']},{r['m']}) {r['measured_hz']:.1f} → {r['fitted_hz']:.1f} Hz ({100 * r['relative_error']:+.2f} %)"
            for r in worst) + "\n")
        unmatched = values["unmatched_model_modes"]
        top = max(r["measured_hz"] for r in values["modes"])
        out.write(f"{len(unmatched)} model modes below {top:.0f} Hz have no measured mode\n")
    if values["mobility"]:
        out.write("mobility per 1/3-octave band, dB re 1 m/(s·N): measured, fitted, difference\n")
        for b in values["mobility"]["bands"]:
            out.write(f"  {b['centre_hz']:6g} Hz {b['measured_db']:7.2f} {b['fitted_db']:7.2f} "
                      f"{b['fitted_db'] - b['measured_db']:+6.2f}\n")
    if "written" in values:
        out.write(f"wrote {values['written']}\n")
