"""``treadex response``: the treadless tire's belt driven by the rolled excitation (Kropp's plate, or the ring)."""

import sys
import warnings

from ._common import DesignHelpFormatter, add_json_option, emit_json
from ._design_args import add_belt_options, add_design_options, belt_from_args, design_from_args
from ._response_fit import ACTIONS_EPILOG, attach_actions

EPILOG = """examples:
  treadex response summer-4rib --load-n 4000 --speed-kmh 80 --json
  treadex response --project design.treadex.json --belt ring
  treadex response --project design.treadex.json --belt-loss-factor 0.15 --belt-tension-x 4e4

The roll's element forces (P·A at every step) press on the belt at the contact
patch, in a frame that does not rotate; every mode of the belt below the mode
cutoff is projected on them and summed in the frequency domain. Neglected: the
belt's rotation (gyroscopic and Doppler effects), the tread's mass, the air cavity,
the rim's motion (docs/response.md). Every value is SI; the belt radius and width
default to the tread band's circumference / 2π and the tread width.
"""

def register(subparsers):
    parser = subparsers.add_parser(
        "response",
        help="belt response: Kropp's plate (or the ring) driven by the rolled excitation",
        description="Roll the design, drive the treadless tire's belt with the element forces of every step and "
        "report its modes, the radial velocity at the patch, the spindle force and a radiated-power proxy.",
        epilog=EPILOG + "\n" + ACTIONS_EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_design_options(parser)
    add_belt_options(parser.add_argument_group("belt (Kropp's tensioned orthotropic plate on an elastic foundation)"))
    add_json_option(parser.add_argument_group("output"))
    parser.set_defaults(run=run)
    attach_actions(parser)  # `treadex response fit …` and `fit-frf …`; everything else is the response as before


def design_with_belt(args):
    """The command line's design with its belt options applied (each checked as typed)."""
    return belt_from_args(args, design_from_args(args))


def run(args):
    from ..response.summary import response_summary
    from ..simulation import respond

    design = design_with_belt(args)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the run's notes are printed below
        simulation, response = respond(design)
    for note in simulation.notes:
        print(f"treadex response: warning: {note}", file=sys.stderr)
    values = response_summary(simulation, response)
    if args.json:
        emit_json(values)
        return 0
    out = sys.stdout
    p = values["parameters"]
    out.write(f"{values['pattern']}: {values['model']} belt R {p['radius_m'] * 1e3:.4g} mm, b {p['width_m'] * 1e3:.4g} "
              f"mm, m'' {p['mass_per_area_kg_m2']:.4g} kg/m², T_x {p['tension_x_n_m']:.4g} N/m, "
              f"T_y {p['tension_y_n_m']:.4g} N/m, s {p['foundation_n_m3']:.4g} N/m³, η {p['loss_factor']:.3g}\n")
    if values["calibration"]:
        out.write(f"belt fitted to {values['calibration']}\n")
    lowest = values["natural_frequencies_hz"][:5]
    out.write(f"{values['modes_used']} modes up to {values['mode_cutoff_hz']:g} Hz; lowest: "
              + ", ".join(f"({m['n']},{m['m']}) {m['f']:.1f} Hz" for m in lowest) + "\n")
    for name, point in values["velocity_levels_db"]["points"].items():
        band = response.velocity_levels(name)
        finite = [(c, lvl) for c, lvl in zip(band.centre, band.level_db) if lvl > -1e300]
        loudest = max(finite, key=lambda item: item[1]) if finite else (None, None)
        where = f"loudest band {loudest[0]:g} Hz ({loudest[1]:.1f} dB)" if finite else "no band resolved"
        out.write(f"  {name:<9} x {point['x_m'] * 1e3:7.1f} mm: {where}\n")
    peak = values["spindle_force_peak_hz"]
    out.write(f"overall velocity level {values['overall_velocity_level_db']:.1f} dB re 1e-9 m/s; spindle force peak "
              + ("none" if peak is None else f"{peak:.1f} Hz")
              + f"; radiated-power proxy {values['radiated_power_proxy_db']:.1f} dB re 1 pW\n")
    out.write(f"design key {values['design_key']}\n")
    return 0
