"""``treadex tread``: a tread image or library pattern → T and IT on the element grid.

The options build the tread of a design (:class:`~core.design.TreadDesign`, the same
options as ``treadex roll``'s) and :func:`core.simulation.build_tread` analyses it.
"""

import sys

from ._common import DesignHelpFormatter, add_json_option, emit_json
from ._design_args import add_tread_options, tread_from_args

EPILOG = """examples:
  treadex tread summer-4rib --json
  treadex tread block-tiebar --element-mm 2 --out tread.npz --preview tread.png
  treadex tread scan.png --width-mm 160 --annotations ribs.json --tire-size 205/55R16
  treadex tread footprint.jpg --width-mm 150 --invert --threshold 0.4
  treadex tread photo.jpg --width-mm 160 --method auto --deskew --crop auto --json
  treadex tread pitch.dxf --pitch-sequence SMLMS --layers TREAD=contact,GROOVE=void,TIEBAR=rib:0.6 --json
  treadex tread --list

orientation: image rows are the rolling direction, the top row enters the contact
patch first; columns are lateral (column 0 = image left).
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "tread",
        help="tread image or library pattern → T and IT matrices with rib annotations",
        description="Segment a tread image (PNG, JPEG, TIFF, BMP; bright = contact) or a depth "
        "map, label the groove regions, apply rib-height annotations through the rib-factor "
        "law, lay out pitches around the circumference and average onto the element grid.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
    )
    add_tread_options(parser)
    parser.add_argument("--list", action="store_true",
                        help="list the library patterns, then the library's CAD drawings, and exit")
    parser.add_argument("--save-annotations", metavar="A.json",
                        help="write every region as an editable annotation file")
    parser.add_argument("--out", metavar="tread.npz", help="write the TreadPattern (.npz, no pickles)")
    parser.add_argument("--preview", metavar="tread.png", help="write T on the element grid as a PNG")
    add_json_option(parser)
    parser.set_defaults(run=run)


def _write_preview(path, pattern):
    """T as an 8-bit grey PNG (white = contact), 4 px per element unless that exceeds 8192 px."""
    import imageio.v3 as iio
    import numpy as np

    scale = max(1, min(4, 8192 // max(pattern.shape)))
    pixels = np.rint(pattern.T * 255).astype(np.uint8)
    pixels = np.repeat(np.repeat(pixels, scale, axis=0), scale, axis=1)
    iio.imwrite(path, pixels)


def run(args):
    from ..simulation import build_tread
    from ..tread.library import list_patterns
    from ..tread.regions import save_annotations
    from ..tread.rib_factor import rib_factor_law

    if args.list:
        from ..tread.cad.library import list_drawings

        names, drawings = list_patterns(), list_drawings()  # a drawing's name is a SOURCE too
        if args.json:
            emit_json({"patterns": names, "drawings": drawings})
        else:
            sys.stdout.write("\n".join(names + drawings) + "\n")
        return 0
    tread = tread_from_args(args)
    settings = tread.resolved()
    law = rib_factor_law(settings.rib_factor_law)
    result = build_tread(tread)
    pattern = result.pattern
    if args.out:
        pattern.to_npz(args.out)
    if args.preview:
        _write_preview(args.preview, pattern)
    if args.save_annotations and result.regions is not None:
        save_annotations(args.save_annotations, result.regions.regions)
    report = pattern.summary()
    if result.drawing is not None:
        return _drawing_report(args, report, result, law)
    report["source_kind"] = "library" if tread.pattern is not None else "saved" if tread.saved is not None else "image"
    report.update(result.segmentation())  # method, threshold, quality, rotation_deg, crop_box
    report["pixel_size_mm"] = [v * 1e3 for v in result.pixel_size]
    report["image_shape"] = list(result.contact.shape)
    report["rib_factor_law"] = law.name
    report["land_sea_ratio"] = f"{100 * pattern.contact_ratio:.1f}:{100 * (1 - pattern.contact_ratio):.1f}"
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    out.write(f"pattern        {report['name']}  ({report['source']})\n")
    out.write(f"image          {report['image_shape'][0]} x {report['image_shape'][1]} px, "
              f"pixel {report['pixel_size_mm'][0]:.4g} x {report['pixel_size_mm'][1]:.4g} mm, "
              f"{'contact level' if settings.depth_map else 'threshold'} {result.threshold:.4g}\n")
    if not settings.depth_map:
        out.write(f"segmentation   {result.method}, threshold {result.threshold:.4g}, quality {result.quality:.3f}"
                  + (f"; turned back {result.rotation_deg:.2f} deg" if settings.deskew else "")
                  + (f"; tread band rows {result.crop_box[0]}..{result.crop_box[1]}, columns "
                     f"{result.crop_box[2]}..{result.crop_box[3]} px" if result.crop_box is not None else "") + "\n")
    out.write(f"element grid   {pattern.shape[0]} x {pattern.shape[1]}, "
              f"element {report['element_size_mm'][0]:.4g} x {report['element_size_mm'][1]:.4g} mm "
              "(rows = rolling direction, row 0 enters first)\n")
    out.write(f"contact ratio  {pattern.contact_ratio:.4f} (land:sea {report['land_sea_ratio']})   "
              f"mean T {pattern.t_mean:.4f}\n")
    lengths = sorted({round(v, 3) for v in report["pitch_lengths_mm"]})
    out.write(f"pitches        {pattern.pitch_count} around {report['circumference_mm']:.2f} mm; "
              f"lengths {', '.join(f'{v:g}' for v in lengths)} mm\n")
    out.write(f"rib law        {law.describe()}\n")
    if report["regions"]:
        out.write(f"{'region':>6} {'at_mm':>18} {'area mm²':>10} {'width mm':>9} {'ratio':>6} {'T':>6}\n")
        for r in report["regions"]:
            at = f"({r['at_mm'][0]:.2f}, {r['at_mm'][1]:.2f})"
            out.write(f"{r['id']:>6} {at:>18} {r['area_mm2']:10.2f} {r['width_mm']:9.2f} "
                      f"{r['rib_height_ratio']:6.2f} {r['t']:6.3f}\n")
    return 0


def _drawing_report(args, report, result, law):
    """What ``treadex tread`` says of a CAD drawing: its roles' areas, the pitch and the band."""
    band = result.drawing
    outlines = band.outlines
    pattern = result.pattern
    report.update(source_kind="drawing", drawing_format=outlines.kind, layers_found=list(outlines.layers),
                  role_areas_mm2={role: area * 1e6 for role, area in outlines.role_areas().items()},
                  drawn_pitch_mm=[outlines.length * 1e3, outlines.width * 1e3], full_band=outlines.full_band,
                  pitch_starts_mm=[v * 1e3 for v in band.pitch_starts], rib_law=law.name,
                  ribs=[{"rib_height_ratio": r, "width_mm": w * 1e3, "t": t} for r, w, t in band.rib_factors],
                  land_sea_ratio=f"{100 * pattern.contact_ratio:.1f}:{100 * (1 - pattern.contact_ratio):.1f}")
    if args.json:
        emit_json(report)
        return 0
    out = sys.stdout
    areas = ", ".join(f"{role} {area:.2f}" for role, area in report["role_areas_mm2"].items())
    out.write(f"pattern        {report['name']}  ({report['source']}, {outlines.kind.upper()} drawing)\n")
    out.write(f"drawn pitch    {outlines.length * 1e3:.4g} x {outlines.width * 1e3:.4g} mm"
              + (" (the whole band)" if outlines.full_band else "") + f"; areas mm² {areas}\n")
    out.write(f"element grid   {pattern.shape[0]} x {pattern.shape[1]}, "
              f"element {report['element_size_mm'][0]:.4g} x {report['element_size_mm'][1]:.4g} mm "
              "(rows = rolling direction, row 0 enters first; exact area fractions)\n")
    out.write(f"contact ratio  {pattern.contact_ratio:.4f} (land:sea {report['land_sea_ratio']})   "
              f"mean T {pattern.t_mean:.4f}\n")
    lengths = sorted({round(v, 3) for v in report["pitch_lengths_mm"]})
    sequence = pattern.pitch_sequence if len(pattern.pitch_sequence) <= 24 else pattern.pitch_sequence[:24] + "…"
    out.write(f"pitches        {pattern.pitch_count} ({sequence}) around "
              f"{report['circumference_mm']:.2f} mm; lengths {', '.join(f'{v:g}' for v in lengths)} mm\n")
    for rib in report["ribs"]:
        out.write(f"rib            ratio {rib['rib_height_ratio']:g}, width {rib['width_mm']:.3g} mm "
                  f"→ T {rib['t']:.3g} ({law.name} law)\n")
    return 0
