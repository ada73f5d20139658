"""A 4096 x 4096 tread image → T, IT and groove regions at 1 mm (targets: 1 s otsu, 2.5 s local/ridge).
Not collected by pytest.

    .venv/bin/python tests/benchmarks/bench_tread_image.py [--json] [--repeat N]

The image is a 200 mm wide, 200 mm long 4-rib pattern with lateral grooves and
sipes (20.48 px/mm), written as an 8-bit PNG. Figures are the best of N runs
after one warm-up run (imports excluded):

* ``decode_s``: PNG → grey levels (imageio);
* ``image_to_t_it_s``: grey → contact (Otsu, speck/hole cleanup) → T, IT at 1 mm;
* ``file_to_t_it_s``: both together, the target;
* ``with_regions_s``: the same plus groove labelling, widths (distance
  transform) and the region table that the CLI reports (otsu; 8.3 s before the
  one-pass region table);
* ``with_regions_local_s``, ``with_regions_ridge_s``, ``with_regions_auto_s``: the same
  with the other segmentation methods (targets 2.5 s for local and ridge);
* ``region_pass``: the region pass alone, by part (labelling, relabelling, widths,
  the one-pass table), on the otsu contact.
"""

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from core.tread.image import decode_tread_image  # noqa: E402
from core.tread.pipeline import analyse_tread_image  # noqa: E402

SIZE = 4096
WIDTH_MM = 200.0


def synthetic_tread(size=SIZE, width_mm=WIDTH_MM):
    """8-bit 4-rib tread: 3 circumferential grooves, lateral grooves, sipes, mild noise."""
    px = width_mm / size
    along = (np.arange(size) + 0.5) * px
    across = (np.arange(size) + 0.5) * px
    x, y = np.meshgrid(along, across, indexing="ij", sparse=True)
    groove = np.zeros((size, size), dtype=bool)
    for centre in (50.0, 100.0, 150.0):
        groove |= np.abs(y - centre) < 4.0
    groove |= (np.abs((x % 30.0) - 15.0) < 2.5) & ((y < 40.0) | (y > 160.0))
    groove |= (np.abs((x % 10.0) - 5.0) < 0.3) & (np.abs(y - 75.0) < 18.0)
    rng = np.random.default_rng(1)
    grey = np.where(groove, 30, 225).astype(np.int16) + rng.integers(-20, 21, size=(size, size), dtype=np.int16)
    return grey.clip(0, 255).astype(np.uint8)


#: The figure this benchmark printed before the one-pass region table (2 cores, December 2026).
BEFORE_WITH_REGIONS_S = 8.3


def region_pass_parts(contact, pixel_size, repeat):
    """Seconds of each part of :func:`core.tread.regions.label_grooves` (best of ``repeat``)."""
    from scipy import ndimage

    from core.tread import regions

    groove = ~contact
    labels, count = ndimage.label(groove, structure=np.ones((3, 3), dtype=bool))
    k = regions.width_reduction(groove.shape)
    measured = groove if k == 1 else regions._reduced(groove, k)
    ordered, total, boxes = regions._relabel_in_raster_order(labels.astype(np.int32), count, None, True)
    step = (k * pixel_size[0], k * pixel_size[1])
    return {
        "label": best_of(repeat, lambda: ndimage.label(groove, structure=np.ones((3, 3), dtype=bool)))[0],
        "relabel (seam, order)": best_of(repeat, lambda: regions._relabel_in_raster_order(
            labels.astype(np.int32), count, None, True))[0],
        f"reduce by {k} for widths": best_of(repeat, lambda: regions._reduced(groove, k))[0],
        "widths (distance map)": best_of(repeat, lambda: regions._ridge_widths(measured, step, True))[0],
        "table (one pass)": best_of(repeat, lambda: regions._describe(ordered, total, groove, pixel_size,
                                                                      True, regions.WIDTH_PIXELS, boxes))[0],
        "whole label_grooves": best_of(repeat, lambda: regions.label_grooves(contact, pixel_size))[0],
    }


def best_of(repeat, call):
    times = []
    result = call()  # warm-up: imports and caches
    for _ in range(repeat):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    return min(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per figure (default 3)")
    args = parser.parse_args()
    import imageio.v3 as iio

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "tread.png"
        iio.imwrite(path, synthetic_tread())
        decode_s, image = best_of(args.repeat, lambda: decode_tread_image(path))
        t_it_s, result = best_of(
            args.repeat, lambda: analyse_tread_image(image, width=WIDTH_MM * 1e-3, describe_regions=False)
        )
        file_s, _ = best_of(
            args.repeat,
            lambda: analyse_tread_image(decode_tread_image(path), width=WIDTH_MM * 1e-3, describe_regions=False),
        )
        regions_s, full = best_of(args.repeat, lambda: analyse_tread_image(image, width=WIDTH_MM * 1e-3))
        by_method = {
            method: best_of(args.repeat, lambda: analyse_tread_image(image, width=WIDTH_MM * 1e-3, method=method))
            for method in ("local", "ridge", "auto")
        }
    parts = region_pass_parts(full.contact, full.pixel_size, args.repeat)
    pattern = result.pattern
    figures = {
        "image_px": [SIZE, SIZE],
        "element_mm": 1.0,
        "grid": list(pattern.shape),
        "contact_ratio": pattern.contact_ratio,
        "decode_s": decode_s,
        "image_to_t_it_s": t_it_s,
        "file_to_t_it_s": file_s,
        "with_regions_s": regions_s,
        "regions": len(full.regions),
        **{f"with_regions_{m}_s": t for m, (t, _) in by_method.items()},
        "auto_chose": by_method["auto"][1].method,
        "region_pass": parts,
        "before_with_regions_s": BEFORE_WITH_REGIONS_S,
        "speed_up_with_regions": BEFORE_WITH_REGIONS_S / regions_s,
        "target_s": 1.0,
        "target_local_ridge_s": 2.5,
        "meets_target": regions_s <= 1.0,
        "meets_target_local_ridge": max(by_method["local"][0], by_method["ridge"][0]) <= 2.5,
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    print(f"{SIZE} x {SIZE} px tread image → T/IT at 1 mm ({pattern.shape[0]} x {pattern.shape[1]} elements)")
    print(f"  decode PNG                 {decode_s:7.3f} s")
    print(f"  grey → T, IT               {t_it_s:7.3f} s")
    print(f"  file → T, IT (target ≤ 1)  {file_s:7.3f} s  {'OK' if file_s <= 1 else 'ABOVE TARGET'}")
    print(f"  with {len(full.regions)} groove regions     {regions_s:7.3f} s  (labelling, widths, region table; "
          f"target ≤ 1: {'OK' if regions_s <= 1 else 'ABOVE TARGET'}; {BEFORE_WITH_REGIONS_S} s before, "
          f"{BEFORE_WITH_REGIONS_S / regions_s:.1f}x faster)")
    for method, (seconds, found) in by_method.items():
        target = "" if method == "auto" else f"; target ≤ 2.5: {'OK' if seconds <= 2.5 else 'ABOVE TARGET'}"
        print(f"  with regions, {method:<6}      {seconds:7.3f} s  (chose {found.method}, quality "
              f"{found.quality:.3f}{target})")
    print("  region pass by part (otsu contact):")
    for name, seconds in parts.items():
        print(f"    {name:<22} {seconds:7.3f} s")


if __name__ == "__main__":
    main()
