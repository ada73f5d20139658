"""``treadex tread-frf``: transient FE of a tread block, carcass-line FRF (paper Fig. 4-7)."""

import sys
import warnings

from ..paper import UPPER_FREQUENCY
from ._common import emit_json, positive
from ._fe_args import add_fe_command, open_fe_case

EPILOG = """example (the paper's tread and compound):
  treadex tread-frf --tread-height-in 0.3 --modulus 520 --weight-density 0.0415 --units us
"""

NODES = ("A", "B", "C", "D")


def register(subparsers):
    add_fe_command(
        subparsers, "tread-frf",
        help="FRF carcass line / driving point of a tread block and its natural frequency (Fig. 4-7)",
        description="Band-limited impulsive contact pressure on the block's symmetry line, Newmark "
        "average-acceleration integration on a reflection-free base, FRF of the carcass-line "
        "vertical stress at nodes A-D over the driving-point stress; compared with the quarter-wave "
        "rod C/(4H) and the FE modal estimate (block clamped at the carcass line).",
        epilog=EPILOG, run=run, options=_options,
    )


def _options(parser):
    parser.add_argument("--steps", type=int, default=128, help="time steps N (default 128; any count >= 8)")
    parser.add_argument("--fmax", type=positive, default=UPPER_FREQUENCY,
                        help="upper frequency [Hz] (default %(default)g)")
    parser.add_argument("--time-step-ms", type=positive, help="time step [ms] (default Eq. 3)")


def run(args):
    from ..mechanics.fe_dynamic import tread_frf, tread_modes
    from ..mechanics.section import TreadMeshWarning

    case = open_fe_case(args, None)
    units, section, size = case.units, case.section, case.element_size
    step = None if args.time_step_ms is None else args.time_step_ms * 1e-3
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", TreadMeshWarning)
        frf = tread_frf(section, size, step, args.steps, args.fmax)
    for warning in caught:  # one line each, like the errors
        print(f"treadex tread-frf: warning: {warning.message}", file=sys.stderr)
    modes = tread_modes(section, frf.element_size)
    report = case.report({
        "peak_frequency_hz": frf.peak_frequency,
        "rod_frequency_hz": frf.rod_frequency,
        "modal_frequency_hz": modes.vertical_frequency,
        "frequency_resolution_hz": frf.frequency_resolution,
        "frequencies_hz": frf.frequencies,
        "magnitude": {n: frf.magnitude[:, k] for k, n in enumerate(NODES)},
        "phase_deg": {n: frf.phase_deg[:, k] for k, n in enumerate(NODES)},
        "node_x_mm": frf.node_x * 1e3,
        "time_ms": frf.time * 1e3,
        "drive_stress": units.from_si("pressure", frf.drive_stress),
        "carcass_stress": {n: units.from_si("pressure", frf.carcass_stress[:, k]) for k, n in enumerate(NODES)},
        "pressure_unit": units.label("pressure"),
        "time_step_ms": frf.time_step * 1e3,
        "steps": len(frf.time),
        "element_size_mm": frf.element_size * 1e3,
        "base_depth_mm": frf.base_depth * 1e3,
        "base_width_mm": frf.base_width * 1e3,
        "reflection_time_ms": frf.reflection_time * 1e3,
        "window_ms": frf.time[-1] * 1e3,
        "degrees_of_freedom": frf.degrees_of_freedom,
    })
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"FRF peak (node A)      {frf.peak_frequency:8.1f} Hz   (line spacing {frf.frequency_resolution:g} Hz)\n")
    out.write(f"rod estimate C/(4H)    {frf.rod_frequency:8.1f} Hz\n")
    out.write(f"FE modal estimate      {modes.vertical_frequency:8.1f} Hz   (block clamped at the carcass line)\n")
    out.write(f"base {frf.base_depth * 1e3:.0f} mm deep, {frf.base_width * 1e3:.0f} mm wide: first reflection "
              f"at {frf.reflection_time * 1e3:.3f} ms > window {frf.time[-1] * 1e3:.3f} ms\n")
    out.write("f [Hz]    " + "  ".join(f"|H_{n}|  phase_{n}" for n in NODES) + "\n")
    for i, f in enumerate(frf.frequencies):
        cells = "  ".join(f"{frf.magnitude[i, k]:5.3f} {frf.phase_deg[i, k]:7.1f}" for k in range(4))
        out.write(f"{f:7.0f}   {cells}\n")
    return 0
