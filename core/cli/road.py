"""``treadex road``: a road height field, its ISO texture statistics and the texture pressure R.

The options build the road of a design (:class:`~core.design.RoadDesign`, the
``--road-…`` options of ``treadex roll``) and :func:`core.simulation.build_road`
lays it on the ``--element-mm`` grid (on the finer contact grid of
``--contact halfspace --contact-element-mm``, the elements holding its averages).
R comes from the Winkler bedding and, with ``--contact halfspace``, from the
elastic half-space too, so the two stand side by side.
"""

import sys
import time
import warnings

from ..errors import TreadexError
from ..units import MILLIMETRE
from ._common import DesignHelpFormatter, add_json_option, emit_json, positive, tty_progress
from ._design_args import add_bedding_options, add_road_options, compound_from_args, road_from_args

EPILOG = """examples:
  treadex road --kind random --mpd-mm 0.8 --length-m 5 --seed 1 --json
  treadex road --kind sine --wavelength-mm 10 --amplitude-mm 0.5 --length-m 1
  treadex road --kind aggregate --stone-mm 10 --coverage 0.7 --mpd-mm 1.2 --out chip.npy
  treadex road --kind file --file chip.npy --file-dx-mm 0.5 --load 4000
  treadex road --kind random --mpd-mm 0.8 --length-m 1 --contact halfspace --pressure-kpa 190 --json
"""

MM = MILLIMETRE
DEFAULT_WIDTH = 0.2  # m
DEFAULT_LENGTH = 5.0  # m


def register(subparsers):
    parser = subparsers.add_parser(
        "road",
        help="road height field, ISO 13473 texture statistics and texture pressure R (Eq. 7)",
        description="Generate or read a road height field on the element grid, report MPD, ETD, RMS "
        "and the 1/3-octave texture spectrum, and the texture pressure R under a patch at the road start: "
        "the Winkler R = k*max(h - h_ref, 0) and, with --contact halfspace, the excess over the nominal "
        "pressure of an elastic half-space pressed on the road.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_road_options(parser)
    parser.add_argument("--length-m", type=positive, default=None,
                        help="road length [m] (default 5; with the file kind the whole file, checked if given)")
    parser.add_argument("--width-mm", type=positive, default=None,
                        help="road width [mm] (default 200; with the file kind the whole file, or 200 for a 1-D "
                        "profile)")
    parser.add_argument("--element-mm", type=positive, default=0.5, help="element size [mm] (default 0.5)")
    texture = parser.add_argument_group("texture pressure R under a patch at the road start")
    texture.add_argument("--patch-length-mm", type=positive, default=150.0, help="patch length [mm] (default 150)")
    texture.add_argument("--patch-width-mm", type=positive, default=None,
                         help="patch width [mm] (default min(160, road width))")
    add_bedding_options(texture, density=False)
    texture.add_argument("--load", type=positive, default=None,
                         help="wheel load [N]: solve Eq. 7-8 on a parabolic rectangular patch with T = IT = 1")
    texture.add_argument("--pressure-kpa", type=positive, default=None,
                         help="nominal pressure p0 of the half-space solve [kPa] (default: the load, or the "
                         "design's 4000 N, over the patch's contact area)")
    parser.add_argument("--out", metavar="H.npy", help="write the heights [mm] as .npy (readable with --kind file)")
    add_json_option(parser)
    parser.set_defaults(run=run)


def road_of_args(args):
    """The road design of the options, its surface on the ``--element-mm`` grid and on the contact grid.

    The two surfaces are one unless ``--contact halfspace --contact-element-mm`` asks
    for a finer contact grid: the road is then built on that grid and the elements
    hold its averages.
    """
    from ..road.halfspace import contact_subdivision
    from ..road.surface import coarsen_road
    from ..simulation import build_road

    design = road_from_args(args)
    width = None if args.width_mm is None else args.width_mm * MILLIMETRE
    length = args.length_m
    if design.kind != "file":
        width = DEFAULT_WIDTH if width is None else width
        length = DEFAULT_LENGTH if length is None else length
    dx = args.element_mm * MILLIMETRE
    sx = sy = 1
    if design.contact == "halfspace":
        try:
            sx, sy = contact_subdivision(dx, dx, design.contact_element_size)
        except TreadexError:
            raise TreadexError(f"--contact-element-mm: {design.contact_element_size / MM:g} mm is larger than the "
                               f"element (--element-mm {args.element_mm:g}); give at most the element size") from None
    fine = build_road(design, length, width, dx / sx, dx / sy, profile_width=DEFAULT_WIDTH)
    return design, coarsen_road(fine, sx, sy), fine


def _texture_pressure(args, design, road):
    from ..contact.footprint import parametric_footprint
    from ..road.pressure import patch_road_pressure

    compound = compound_from_args(args)
    patch_width = args.patch_width_mm * MM if args.patch_width_mm else min(0.16, road.width)
    footprint = parametric_footprint(args.patch_length_mm * MM, patch_width, road.dx, road.dy)
    start = time.perf_counter()
    pressure = patch_road_pressure(footprint, road, 0, design.stiffness, design.reference_percentile,
                                   compound.modulus, compound.depth)
    return footprint, pressure, time.perf_counter() - start


def _nominal_pressure(args, footprint):
    """p0 [Pa]: ``--pressure-kpa``, else the load (``--load`` or the design's) over the patch's contact area."""
    if args.pressure_kpa is not None:
        return args.pressure_kpa * 1e3
    from ..design import OperatingDesign

    return (args.load if args.load is not None else OperatingDesign().load) / footprint.contact_area


def _halfspace_pressure(args, design, fine, footprint, p0):
    from ..road.halfspace import patch_halfspace_pressure

    compound = compound_from_args(args)
    progress = tty_progress("treadex road", lambda i: f"half-space contact: {i} iterations")
    try:
        return patch_halfspace_pressure(footprint, fine, 0, p0, compound.modulus, design.poisson, progress=progress)
    finally:
        if progress is not None:
            progress.close()


def run(args):
    from ..road import RoadWarning
    from ..road.comparison import halfspace_figures, r_figures, winkler_figures
    from ..road.texture import texture_spectrum

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RoadWarning)
        design, road, fine = road_of_args(args)  # the design's settings are checked before a long road is built
    for warning in caught:
        print(f"treadex road: warning: {warning.message}", file=sys.stderr)
    stats = road.statistics()
    spectrum = texture_spectrum(road.heights, road.dx)
    footprint, pressure, winkler_s = _texture_pressure(args, design, road)
    p0 = _nominal_pressure(args, footprint)
    winkler = winkler_figures(footprint, pressure, p0, winkler_s)
    halfspace = design.contact == "halfspace"
    report = {
        "kind": design.kind,
        "length_m": road.length,
        "width_mm": road.width / MM,
        "element_mm": road.dx / MM,
        "rows": road.shape[0],
        "cols": road.shape[1],
        "mpd_mm": stats.mpd / MM,
        "etd_mm": stats.etd / MM,
        "rms_mm": stats.rms / MM,
        "baselines": stats.segments,
        "seed": road.parameters.get("seed"),
        "parameters": dict(road.parameters) | ({"file": design.file.filename} if design.kind == "file" else {}),
        "warnings": list(road.warnings),
        "spectrum": {
            "wavelength_mm": spectrum.nominal_wavelength / MM,
            "level_db": spectrum.level,
        },
        "patch_mm": [footprint.shape[0] * road.dx / MM, footprint.shape[1] * road.dy / MM],
        "stiffness_n_per_mm3": pressure.stiffness / 1e9,
        "reference_percentile": pressure.percentile,
        "reference_height_mm": pressure.reference_height / MM,
        "contact": design.contact,
        "nominal_pressure_kpa": p0 / 1e3,
    }
    if not halfspace:
        report |= winkler | r_figures(footprint, pressure, args.load)
    else:
        texture = _halfspace_pressure(args, design, fine, footprint, p0)
        report |= {"poisson": texture.poisson, "effective_modulus_mpa": texture.effective_modulus / 1e6,
                   "contact_element_mm": [texture.contact_cell[0] / MM, texture.contact_cell[1] / MM],
                   "solver_residual": texture.residual}
        report |= halfspace_figures(texture) | r_figures(footprint, texture, args.load)
        winkler |= r_figures(footprint, pressure, args.load, strict=False)  # the comparison only
        report["winkler"] = winkler
    if args.out:
        from ..road import save_road_npy

        save_road_npy(road, args.out)
        report["out"] = args.out
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"road ({design.kind}) {road.length:g} m x {road.width / MM:g} mm on {road.shape[0]} x {road.shape[1]} "
              f"elements of {road.dx / MM:g} mm\n")
    out.write(f"MPD {report['mpd_mm']:.4f} mm   ETD {report['etd_mm']:.4f} mm   RMS {report['rms_mm']:.4f} mm   "
              f"({stats.segments} baselines of 100 mm, ISO 13473-1)\n")
    w = report["winkler"] if halfspace else report
    out.write(f"R = k*max(h - h_ref, 0): k = {report['stiffness_n_per_mm3']:.4g} N/mm³, h_ref = "
              f"P{pressure.percentile:g} = {report['reference_height_mm']:+.4f} mm, R max {w['r_max_kpa']:.4g} kPa, "
              f"carries {w['texture_load_n']:.4g} N over the {report['patch_mm'][0]:g} x {report['patch_mm'][1]:g} mm "
              "patch\n")
    if halfspace:
        cell = report["contact_element_mm"]
        out.write(f"half-space: E* = {report['effective_modulus_mpa']:.4g} MPa (ν {report['poisson']:g}), "
                  f"p0 = {p0 / 1e3:.4g} kPa on {cell[0]:g} x {cell[1]:g} mm cells: contact "
                  f"{100 * report['contact_fraction']:.3g} % of the patch (Winkler R > 0: "
                  f"{100 * w['contact_fraction']:.3g} %), p max {report['pressure_max_kpa']:.4g} kPa (Winkler "
                  f"{w['pressure_max_kpa']:.4g} kPa), mean gap {report['mean_gap_um']:.4g} µm\n")
        out.write(f"R = max(p - p0, 0): R max {report['r_max_kpa']:.4g} kPa, carries {report['texture_load_n']:.4g} N; "
                  f"Tamaas PolonskyKeerRey, {report['solver_iterations']} iterations, {report['solve_s']:.3g} s\n")
    if args.load is not None:
        out.write(f"Eq. 8: P_avg = {report['p_avg_kpa']:.4g} kPa; R carries {100 * report['texture_share']:.3g} % "
                  f"of the {args.load:g} N load" + (" (half-space R)" if halfspace else "") + "\n")
    return 0
