"""Generate the treadex pattern library reproducibly: one PNG and one JSON per pattern.

Run ``python -m patterns.generate [OUT_DIR]`` (default ``patterns/library``).
Every pattern is drawn from closed-form geometry on the pixel-centre grid (no
randomness except the seeded scanner noise and pitch sequence), so running the
script again gives the same pixels.

Conventions: image rows are the rolling direction (row 0 enters the contact
patch first), columns are lateral; "along" / "x" is mm down the rows and
"across" / "y" mm across the columns from the image's top-left corner. Image
mode: white (255) is contact, black (0) groove. Depth maps: grey = rubber
height / tread depth (1 contact, 0 groove floor).
"""

import json
import sys
from pathlib import Path

import numpy as np

#: Pixels per mm of every library image.
PX_PER_MM = 4
#: Seed of every random choice (scanner noise, pitch sequence).
SEED = 20240601
GENERATOR = "patterns/generate.py"


def _grid(length_mm, width_mm):
    """Pixel-centre coordinates (along, across) in mm, shape (rows, cols)."""
    rows, cols = round(length_mm * PX_PER_MM), round(width_mm * PX_PER_MM)
    along = (np.arange(rows) + 0.5) / PX_PER_MM
    across = (np.arange(cols) + 0.5) / PX_PER_MM
    return np.meshgrid(along, across, indexing="ij")


def _band(coordinate, centre, width):
    """True within ``width``/2 of ``centre``."""
    return np.abs(coordinate - centre) < width / 2


def _periodic_band(coordinate, centre, width, period):
    """True within ``width``/2 of ``centre`` modulo ``period``."""
    offset = (coordinate - centre + period / 2) % period - period / 2
    return np.abs(offset) < width / 2


def _image(contact):
    return np.where(contact, 255, 0).astype(np.uint8)


def summer_4rib():
    """4 ribs, 3 circumferential grooves, closed sipes, shallow shoulder slots."""
    length, width = 30.0, 160.0
    x, y = _grid(length, width)
    grooves = [40.0, 80.0, 120.0]
    groove = np.zeros(x.shape, dtype=bool)
    for centre in grooves:
        groove |= _band(y, centre, 8.0)
    # closed sipes (0.5 mm) across the two centre ribs, 3 mm short of the groove walls
    for lo, hi in ((44.0, 76.0), (84.0, 116.0)):
        inside = (y > lo + 3) & (y < hi - 3)
        groove |= inside & (_band(x, 7.5, 0.5) | _band(x, 22.5, 0.5))
    # shoulder slots, 4 mm wide, open to the tread edge, ending 8 mm before the outer groove
    slot_left = (y < 28.0) & _band(x, 15.0, 4.0)
    slot_right = (y > width - 28.0) & _band(x, 15.0, 4.0)
    groove |= slot_left | slot_right
    meta = {
        "description": "Summer 4-rib pattern: 3 circumferential grooves (8 mm), closed sipes "
        "(0.5 mm) in the centre ribs, shallow shoulder slots (4 mm, rib at 30 % depth).",
        "width_mm": width,
        "length_mm": length,
        "mode": "image",
        "tire_size": "205/55R16",
        "annotations": [
            {"at_mm": [15.0, 14.0], "rib_height_ratio": 0.3, "note": "left shoulder slot, shallow"},
            {"at_mm": [15.0, width - 14.0], "rib_height_ratio": 0.3, "note": "right shoulder slot, shallow"},
        ],
    }
    return _image(~groove), meta


def block_tiebar():
    """Block pattern (depth map) with tie-bars at 25 % and 75 % of tread depth."""
    length, width = 32.0, 160.0
    x, y = _grid(length, width)
    height = np.ones(x.shape)
    lateral = _band(x, 16.0, 5.0)
    for centre in (40.0, 80.0, 120.0):
        height[_band(y, centre, 8.0)] = 0.0
    ribs = [(0.0, 36.0), (44.0, 76.0), (84.0, 116.0), (124.0, 160.0)]
    for index, (lo, hi) in enumerate(ribs):
        in_rib = lateral & (y >= lo) & (y < hi)
        height[in_rib] = 0.0
        if index in (0, 3):  # shoulder blocks: tie-bar at 75 % depth over the whole slot
            height[in_rib] = 0.75
        else:  # centre blocks: tie-bar at 25 % over the middle half of the slot
            middle = in_rib & (y >= lo + (hi - lo) / 4) & (y < hi - (hi - lo) / 4)
            height[middle] = 0.25
    meta = {
        "description": "Block pattern, depth map: circumferential grooves 8 mm, lateral grooves "
        "5 mm with tie-bars at 75 % (shoulders) and 25 % (centre) of tread depth, so both of "
        "the paper's factors 0.95 and 0.6 appear.",
        "width_mm": width,
        "length_mm": length,
        "mode": "depth-map",
        "tire_size": "205/55R16",
        "annotations": [],
    }
    return np.rint(height * 255).astype(np.uint8), meta


def directional_v():
    """Directional V pattern: chevron grooves pointing forward, centre rib."""
    length, width = 30.0, 180.0
    x, y = _grid(length, width)
    centre = width / 2
    slope = np.tan(np.radians(35.0))
    # groove centre line x = 5 + slope·|y − centre| (mod pitch); 6 mm wide measured across the line
    offset = (x - 5.0 - slope * np.abs(y - centre) + length / 2) % length - length / 2
    groove = (np.abs(offset) * np.cos(np.arctan(slope)) < 3.0) & (np.abs(y - centre) > 12.0)
    groove |= _band(np.abs(y - centre), 14.0, 5.0)
    meta = {
        "description": "Directional V pattern: 6 mm chevron grooves at 35 degrees pointing in "
        "the rolling direction, 5 mm grooves beside a 23 mm centre rib.",
        "width_mm": width,
        "length_mm": length,
        "mode": "image",
        "tire_size": "225/45R17",
        "annotations": [],
    }
    return _image(~groove), meta


def offroad_lug():
    """Off-road lug pattern: staggered big lugs, large void."""
    length, width = 40.0, 200.0
    x, y = _grid(length, width)
    lug = ((y < 90.0) & (y > 8.0) & _periodic_band(x, 8.0, 14.0, length))
    lug |= (y > 110.0) & (y < 192.0) & _periodic_band(x, 28.0, 14.0, length)
    lug |= _band(y, 100.0, 36.0) & _periodic_band(x, 18.0, 22.0, length)
    meta = {
        "description": "Off-road lug pattern: staggered 14 mm shoulder lugs and 22 mm centre "
        "lugs, large open void.",
        "width_mm": width,
        "length_mm": length,
        "mode": "image",
        "tire_size": "265/70R17",
        "annotations": [],
    }
    return _image(lug), meta


def variable_pitch():
    """Variable pitch: the image holds an S, an M and an L pitch (24, 30, 36 mm)."""
    lengths = [24.0, 30.0, 36.0]
    width = 160.0
    x, y = _grid(sum(lengths), width)
    groove = _band(y, 53.0, 8.0) | _band(y, 107.0, 8.0)
    start = 0.0
    for pitch in lengths:
        local = x - start
        inside = (local >= 0) & (local < pitch)
        # one 5 mm lateral groove per pitch, at mid-pitch, across each rib
        groove |= inside & _band(local, pitch / 2, 5.0)
        start += pitch
    rng = np.random.default_rng(SEED)
    sequence = "".join(rng.choice(list("SML"), size=66))
    meta = {
        "description": "Variable-pitch rib-block pattern: one S, M and L pitch (24, 30, 36 mm, "
        "ratios 0.8/1.0/1.2) in the image, laid out by a 66-pitch sequence.",
        "width_mm": width,
        "length_mm": sum(lengths),
        "mode": "image",
        "image_pitches_mm": lengths,
        "image_pitch_letters": "SML",
        "pitch_sequence": sequence,
        "tire_size": "205/55R16",
        "annotations": [],
    }
    return _image(~groove), meta


def slick():
    """Slick reference: all contact."""
    length, width = 30.0, 160.0
    x, _ = _grid(length, width)
    meta = {
        "description": "Slick reference: no grooves, T = IT = 1 everywhere.",
        "width_mm": width,
        "length_mm": length,
        "mode": "image",
        "tire_size": "205/55R16",
        "annotations": [],
    }
    return np.full(x.shape, 255, dtype=np.uint8), meta


def depth_scan16():
    """16-bit depth-map example: 5 ribs, tie-bars at 50 %, a stone ejector at 20 %, scanner noise."""
    length, width = 25.0, 150.0
    x, y = _grid(length, width)
    height = np.ones(x.shape)
    for centre in (30.0, 60.0, 90.0, 120.0):
        height[_band(y, centre, 6.0)] = 0.0
    # tie-bars at 50 % across the grooves at mid-pitch, 3 mm long
    bars = _band(x, 12.5, 3.0) & (height == 0.0)
    height[bars] = 0.5
    # stone ejector: a 2 mm ridge at 20 % along the centre of the groove at 60 mm
    height[_band(y, 60.0, 2.0) & ~_band(x, 12.5, 3.0)] = 0.2
    rng = np.random.default_rng(SEED)
    noisy = np.clip(height + rng.normal(0.0, 0.004, size=height.shape), 0.0, 1.0)
    meta = {
        "description": "16-bit scanner depth map: 5 ribs, 6 mm grooves, tie-bars at 50 % depth, "
        "a stone ejector at 20 %, Gaussian scanner noise (sigma 0.4 % of depth).",
        "width_mm": width,
        "length_mm": length,
        "mode": "depth-map",
        "tire_size": "195/65R15",
        "annotations": [],
    }
    return np.rint(noisy * 65535).astype(np.uint16), meta


def _summer_strip(pitches):
    """``pitches`` pitches of ``summer-4rib`` one after the other (True on contact), and their sipes."""
    pixels, meta = summer_4rib()
    contact = np.tile(pixels > 127, (pitches, 1))
    x, y = _grid(meta["length_mm"] * pitches, meta["width_mm"])
    sipes = np.zeros(x.shape, dtype=bool)
    for lo, hi in ((44.0, 76.0), (84.0, 116.0)):  # as in summer_4rib: 0.5 mm, 3 mm short of the walls
        inside = (y > lo + 3) & (y < hi - 3)
        sipes |= inside & (_periodic_band(x, 7.5, 0.5, 30.0) | _periodic_band(x, 22.5, 0.5, 30.0))
    return contact, sipes, meta


def _realistic_meta(image, base, description, **options):
    """Metadata of a photo- or print-like strip of four summer-4rib pitches: its settings and its truth."""
    return {
        "description": description,
        "width_mm": base["width_mm"],
        "length_mm": 4 * base["length_mm"],
        "mode": "image",
        **options,
        "method": "auto",
        "deskew": True,
        "crop": "auto",
        "tire_size": "205/55R16",
        "annotations": [],
        "truth": {"pattern": "summer-4rib", "pitches": 4, "rotation_deg": image.rotation_deg,
                  "margin_px": image.margin_px, "groove_centres_mm": [40.0, 80.0, 120.0]},
    }


def photo_summer():
    """A photograph-like image of four pitches of summer-4rib: light from the left, vignetting, noise, JPEG, 3°."""
    from .realistic import photo_like

    contact, _, base = _summer_strip(4)
    image = photo_like(contact, seed=SEED, rotation_deg=3.0, margin_px=24)
    return image.pixels, _realistic_meta(
        image, base, "Photograph-like image of an unwrapped summer-4rib strip (four 30 mm pitches): light falling "
        "off from the left, vignetting, sensor noise, blur, JPEG, turned 3 degrees, a dark table around it.")


def print_summer():
    """An ink print of four pitches of summer-4rib: blotchy ink, paper texture, specks, dotted sipes, −2°."""
    from .realistic import print_like

    contact, sipes, base = _summer_strip(4)
    image = print_like(contact, seed=SEED, rotation_deg=-2.0, margin_px=24, dotted=sipes)
    return image.pixels, _realistic_meta(
        image, base, "Ink footprint of a summer-4rib strip (four 30 mm pitches) scanned from paper: blotchy ink, "
        "paper texture, ink holes and stray specks, closed sipes printed as dotted lines, turned -2 degrees.",
        invert=True)


#: Library name → generating function.
PATTERNS = {
    "summer-4rib": summer_4rib,
    "block-tiebar": block_tiebar,
    "directional-v": directional_v,
    "offroad-lug": offroad_lug,
    "variable-pitch": variable_pitch,
    "slick": slick,
    "depth-scan16": depth_scan16,
    "photo-summer": photo_summer,
    "print-summer": print_summer,
}


def generate(out_dir=None):
    """Write every pattern's PNG and JSON into ``out_dir``; returns the names written."""
    import imageio.v3 as iio

    out = Path(out_dir) if out_dir is not None else Path(__file__).resolve().parent / "library"
    out.mkdir(parents=True, exist_ok=True)
    for name, make in PATTERNS.items():
        pixels, meta = make()
        image = f"{name}.png"
        iio.imwrite(out / image, pixels)
        record = {
            "name": name,
            "image": image,
            **meta,
            "px_per_mm": PX_PER_MM,
            "provenance": {
                "generator": GENERATOR,
                "function": make.__name__,
                "seed": SEED,
                "synthetic": True,
                "bit_depth": int(pixels.dtype.itemsize * 8),
            },
        }
        (out / f"{name}.json").write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    from .drawings import generate_drawings

    generate_drawings(out / "drawings")  # CAD drawings (DXF, SVG) and their truth
    return list(PATTERNS)


if __name__ == "__main__":
    names = generate(sys.argv[1] if len(sys.argv) > 1 else None)
    print(f"wrote {len(names)} patterns: {', '.join(names)}")
