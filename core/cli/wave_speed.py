"""``treadex wave-speed``: Eq. 1-3 and the quarter-wave rod for one compound."""

import argparse
import sys

from ..mechanics.dynamics import discretise, wave_speed, wave_speed_from_density
from ..paper import UPPER_FREQUENCY
from ._common import add_json_option, add_units_option, emit_json, positive, units_of

EPILOG = """example (the paper's compound):
  treadex wave-speed --modulus 520 --weight-density 0.0415 --units us --tread-height 0.3
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "wave-speed",
        help="wave speed, FE discretisation and tread natural frequency (Eq. 1-3)",
        description="Compressive wave speed (Eq. 1), wavelength (Eq. 2), FE time step (Eq. 3), "
        "element size L/16, spectrum of N steps and quarter-wave rod natural frequencies.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--modulus", type=positive, required=True, help="modulus E [Pa or psi]")
    density = parser.add_mutually_exclusive_group(required=True)
    density.add_argument(
        "--weight-density", type=positive, help="weight density r [N/m³ or lbf/in³]"
    )
    density.add_argument("--density", type=positive, help="mass density ρ [kg/m³ or lb/in³]")
    parser.add_argument("--tread-height", type=positive, help="tread height h [m or in]")
    parser.add_argument("--modes", type=int, default=3, help="rod modes to list (default 3)")
    parser.add_argument(
        "--fmax", type=positive, default=UPPER_FREQUENCY, help="upper frequency of interest [Hz] (default %(default)g)"
    )
    parser.add_argument("--steps", type=int, default=128, help="time steps N (default 128)")
    add_units_option(parser)
    add_json_option(parser)
    parser.set_defaults(run=run)


def run(args):
    units = units_of(args)
    modulus = units.to_si("modulus", args.modulus)
    if args.weight_density is not None:
        speed = wave_speed(modulus, units.to_si("weight_density", args.weight_density))
    else:
        speed = wave_speed_from_density(modulus, units.to_si("mass_density", args.density))
    height = None if args.tread_height is None else units.to_si("length", args.tread_height)
    d = discretise(speed, args.fmax, args.steps, height, args.modes)
    length = units.label("length")
    report = {
        "units": units.name,
        "wave_speed": units.from_si("wave_speed", d.wave_speed),
        "wave_speed_unit": units.label("wave_speed"),
        "wavelength": units.from_si("length", d.wavelength),
        "element_size": units.from_si("length", d.element_size),
        "length_unit": length,
        "upper_frequency": d.upper_frequency,
        "time_step": d.time_step,
        "steps": d.steps,
        "nyquist": d.nyquist,
        "frequency_resolution": d.frequency_resolution,
        "spectral_lines": d.spectral_lines,
        "tread_height": args.tread_height,
        "natural_frequencies": list(d.natural_frequencies),
    }
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"wave speed C (Eq. 1)         {report['wave_speed']:.6g} {report['wave_speed_unit']}\n")
    out.write(f"wavelength L = C/f (Eq. 2)   {report['wavelength']:.6g} {length}  at f = {d.upper_frequency:g} Hz\n")
    out.write(f"element size L/16            {report['element_size']:.6g} {length}\n")
    out.write(f"time step t (Eq. 3)          {d.time_step * 1e3:.6g} ms\n")
    out.write(f"Nyquist frequency 1/(2t)     {d.nyquist:.6g} Hz\n")
    out.write(f"resolution 1/(N t), N={d.steps:<5d} {d.frequency_resolution:.6g} Hz, {d.spectral_lines} lines\n")
    if d.natural_frequencies:
        freqs = ", ".join(f"{f:.6g}" for f in d.natural_frequencies)
        out.write(f"rod natural frequencies      {freqs} Hz  (h = {args.tread_height:g} {length})\n")
        out.write("  below f_1 the tread responds quasi-statically: the excitation method holds there\n")
    else:
        out.write("rod natural frequencies      give --tread-height\n")
    return 0
