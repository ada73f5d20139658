"""``treadex roll``: roll a tread over a road through a footprint (Eq. 7-8 at every step)."""

import math
import sys
import warnings

from ..errors import TreadexError
from ..roundoff import relative_error_text
from ..units import NEWTON_PER_CUBIC_MILLIMETRE, unit_system
from ._common import DesignHelpFormatter, add_json_option, emit_json, tty_progress
from ._design_args import add_design_options, design_from_args

EPILOG = """examples:
  treadex roll summer-4rib --load-n 4000 --speed-kmh 80 --json
  treadex roll block-tiebar --road-kind aggregate --road-mpd-mm 1.2 --load-n 4500 --speed-kmh 100 --out run.nc
  treadex roll --tread tread.npz --patch-length-mm 140 --patch-cop-shift 0.03 --load-lbf 900 --speed-mph 50 --units us
  treadex roll --project design.treadex.json --speed-kmh 100 --json     # a saved design at another speed

Without --project, SOURCE (or --tread), the load and the speed are required; every
other value left out is the design's default (see each option). With --project the
options given override the project.

The total force is constant by construction (Eq. 5 at every step); the excitation
that a treadless tire model receives lives in how that force is distributed:
its centre, its moments and the forces of the zones.
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "roll",
        help="rolling tire: force histories, spectra and exports (Eq. 7-8 at each step)",
        description="Shift the tread band and the road through the contact patch one element per step "
        "(dt = dx/V), solve Eq. 7-8 at each step, and report the histories and their spectra.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_design_options(parser)
    out = parser.add_argument_group("output")
    out.add_argument("--out", metavar="result.nc", help="write the histories: .nc (NetCDF) or .csv")
    out.add_argument("--force-field", metavar="FIELD.nc",
                     help="write the force field (t, x, y): .nc, .csv (long) or .npz")
    out.add_argument("--window-ms", metavar="START,STOP",
                     help="time window of --force-field [ms] (default the first 10 steps)")
    add_json_option(out)
    parser.set_defaults(run=run)


def _window(text, kinematics):
    if text is None:
        return 0, min(10, kinematics.steps)
    try:
        start, stop = (float(v) * 1e-3 for v in text.split(","))
    except ValueError:
        raise TreadexError(f"window-ms: expected START,STOP in ms, got {text!r}") from None
    if not (math.isfinite(start) and math.isfinite(stop)):
        raise TreadexError(f"window-ms: START and STOP must be finite, got {text!r}")
    first, last = int(round(start / kinematics.time_step)), int(round(stop / kinematics.time_step))
    if not 0 <= first < last <= kinematics.steps:
        raise TreadexError(
            f"window-ms: {text} must lie inside the run, 0 to {kinematics.duration * 1e3:.6g} ms, with START < STOP"
        )
    return first, last


def _check_suffix(name, path, allowed):
    if path and not path.lower().endswith(allowed):
        raise TreadexError(f"{name}: unknown format of {path!r} (use {' or '.join(allowed)})")


def simulate_args(args):
    """The design of the command line and its simulation; the warnings are kept in ``notes``, not printed."""
    from ..simulation import simulate

    design = design_from_args(args)
    progress = tty_progress(f"treadex {args.command}" if hasattr(args, "command") else "treadex",
                            lambda fraction, message: message)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # simulate lists every stage's warnings in Simulation.notes
            return simulate(design, progress=progress)
    finally:
        if progress is not None:
            progress.close()


def contact_report(roll, units):
    """How the run's R was made, as JSON values: the model and, for the half-space, the solve's figures."""
    texture = roll.texture
    if texture is None:
        return {"contact": roll.contact}
    return {"contact": roll.contact, "halfspace": {
        "nominal_pressure": units.from_si("pressure", texture.nominal_pressure),
        "poisson": texture.poisson,
        "effective_modulus_mpa": texture.effective_modulus / 1e6,
        "contact_element_mm": [texture.contact_cell[0] * 1e3, texture.contact_cell[1] * 1e3],
        "contact_fraction": texture.contact_fraction,
        "pressure_max": units.from_si("pressure", texture.pressure_max),
        "mean_gap_um": texture.mean_gap * 1e6,
        "solver_iterations": texture.iterations,
        "segments": texture.segments,
        "solve_s": texture.solve_s,
    }}


def spectral_lines(run, force):
    """The leading zone's dominant line and pitch tone as JSON values (``force``: the display unit system)."""
    peak, tone = run.dominant_peak("leading"), run.pitch_tone("leading")
    return {
        "periodic": run.periodic,
        "spectrum_window": run.spectrum_window,
        "dominant_frequency_hz": peak.frequency,
        "dominant_amplitude": force.from_si("force", peak.amplitude),
        "dominant_reason": peak.reason or None,
        "pitch_tone_frequency_hz": tone.frequency,
        "pitch_tone_amplitude": force.from_si("force", tone.amplitude),
        "pitch_tone_reason": tone.reason or None,
    }


def describe_lines(lines, force_unit):
    """The dominant line and the pitch tone as one line of text."""
    if lines["dominant_frequency_hz"] is None:
        dominant = f"no dominant line: {lines['dominant_reason']}"
    else:
        dominant = (f"dominant leading-edge line {lines['dominant_frequency_hz']:.6g} Hz "
                    f"({lines['dominant_amplitude']:.4g} {force_unit})")
    if lines["pitch_tone_frequency_hz"] is None:
        tone = f"no pitch tone: {lines['pitch_tone_reason']}"
    else:
        tone = (f"pitch tone {lines['pitch_tone_frequency_hz']:.6g} Hz "
                f"({lines['pitch_tone_amplitude']:.4g} {force_unit})")
    return f"{dominant}; {tone}"


def run(args):
    _check_suffix("out", args.out, (".nc", ".csv"))
    _check_suffix("force-field", args.force_field, (".nc", ".csv", ".npz"))
    simulation = simulate_args(args)
    design, roll = simulation.design, simulation.run
    units = unit_system(design.units)
    result, kin = roll.result, roll.kinematics
    window = _window(args.window_ms, kin) if args.force_field else None
    if args.out:
        if args.out.lower().endswith(".nc"):
            result.to_xarray().to_netcdf(args.out, engine="h5netcdf")
        else:
            result.to_dataframe().to_csv(args.out)
    if args.force_field:
        result.export_force_field(args.force_field, *window)
    for note in simulation.notes:  # after every check, so bad input still prints one line
        print(f"treadex roll: warning: {note}", file=sys.stderr)
    force = units.label("force")
    lines = spectral_lines(roll, units)
    report = {
        "units": units.name,
        "design_key": design.key,
        "pattern": roll.tread.name,
        "dt_s": kin.time_step,
        "steps": kin.steps,
        "duration_s": kin.duration,
        "distance_m": kin.distance,
        "speed_m_s": kin.speed,
        "nyquist_hz": kin.nyquist,
        "frequency_resolution_hz": kin.frequency_resolution,
        "rotation_frequency_hz": kin.rotation_frequency,
        "segmentation": simulation.tread.segmentation(),  # method, threshold, quality, rotation_deg, crop_box
        "pitch_count": roll.tread.pitch_count,
        "pitch_frequency_hz": roll.pitch_frequency,
        **lines,
        "max_equilibrium_error": result.equilibrium_error,
        "tread_natural_frequency_hz": roll.tread_natural_frequency,
        "quasi_static_below_hz": roll.tread_natural_frequency,
        "patch_shape": list(roll.footprint.shape),
        "element_mm": [roll.tread.dx * 1e3, roll.tread.dy * 1e3],
        "load": units.from_si("force", roll.result.setup.load),
        "force_unit": force,
        "p_avg_mean": units.from_si("pressure", float(result.p_avg.mean())),
        "pressure_unit": units.label("pressure"),
        "zones": {
            name: {"mean": units.from_si("force", float(f.mean())), "std": units.from_si("force", float(f.std()))}
            for name, f in result.zone_force.items()
        },
        "cop_x_std": units.from_si("length", float(result.cop_x.std())),
        "length_unit": units.label("length"),
        "reference_height_mm": None if roll.reference_height is None else roll.reference_height * 1e3,
        "stiffness_n_per_mm3": None if roll.stiffness is None else roll.stiffness / NEWTON_PER_CUBIC_MILLIMETRE,
        **contact_report(roll, units),
        "warnings": list(simulation.notes),
    }
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    speed = f"{units.from_si('vehicle_speed', kin.speed):.4g} {units.label('vehicle_speed')}"
    out.write(f"{roll.tread.name}: {kin.steps} steps of {kin.time_step * 1e6:.4g} µs at {speed} "
              f"({kin.distance:.4g} m, {kin.duration * 1e3:.4g} ms), patch {roll.footprint.shape[0]} x "
              f"{roll.footprint.shape[1]} elements\n")
    out.write(f"Nyquist {kin.nyquist:.6g} Hz, resolution {kin.frequency_resolution:.4g} Hz, "
              f"rotation {kin.rotation_frequency:.4g} Hz\n")
    out.write(f"spectra: {roll.spectrum_note}\n")
    out.write(f"pitch: {roll.tread.pitch_count} pitches, {roll.pitch_frequency:.6g} Hz; "
              f"{describe_lines(lines, force)}\n")
    out.write(f"tread natural frequency {roll.tread_natural_frequency:.6g} Hz: the method is quasi-static below it\n")
    out.write(f"total force {units.from_si('force', float(result.total_force.mean())):.6g} {force} at every step "
              f"(max equilibrium error {relative_error_text(result.equilibrium_error)}); "
              "the excitation is in its distribution:\n")
    for name, stats in report["zones"].items():
        out.write(f"  {name:<10} mean {stats['mean']:10.4g} {force}   std {stats['std']:9.4g} {force}\n")
    if roll.texture is not None:
        h, pressure = report["halfspace"], units.label("pressure")
        out.write(f"R from an elastic half-space (Tamaas): E* = {h['effective_modulus_mpa']:.4g} MPa, p0 = "
                  f"{h['nominal_pressure']:.4g} {pressure}, contact {100 * h['contact_fraction']:.3g} % of the road, "
                  f"p max {h['pressure_max']:.4g} {pressure}; {h['segments']} segments, {h['solver_iterations']} "
                  f"iterations, {h['solve_s']:.3g} s\n")
    out.write(f"design key {design.key}\n")
    return 0
