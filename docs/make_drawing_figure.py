"""Writes docs/tread-drawing.png: T of a library drawing on the element grid with its outlines over it, by role.

    .venv/bin/python docs/make_drawing_figure.py
"""

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from core.tread.cad.drawing import analyse_tread_drawing  # noqa: E402
from core.tread.cad.library import drawing_metadata  # noqa: E402

FIGURE = ROOT / "docs" / "tread-drawing.png"
#: Outline colours by role (RGB).
COLOURS = {"contact": (20, 140, 60), "void": (30, 90, 230), "rib": (240, 130, 0)}


def drawing_figure(result, pixels_per_mm=4):
    """T in grey (white = contact) at ``pixels_per_mm``, the band's outlines drawn over it in their role's colour."""
    from PIL import Image, ImageDraw, ImageFont

    pattern, band = result.pattern, result.drawing
    scale = pixels_per_mm * 1e3  # px per m
    width, height = round(pattern.width * scale), round(pattern.circumferential_length * scale)
    grey = Image.fromarray(np.rint(pattern.T * 255).astype(np.uint8)).resize((width, height), Image.NEAREST)
    image = grey.convert("RGB")
    draw = ImageDraw.Draw(image)
    for role, points in band.outline_rings():
        colour = COLOURS[role.split(":")[0]]
        draw.line([(float(y * scale), float(x * scale)) for x, y in points], fill=colour, width=2)
    for start in band.pitch_starts:
        draw.line([(0, start * scale), (width, start * scale)], fill=(200, 0, 0), width=1)
    sheet = Image.new("RGB", (width, height + 24), "white")
    sheet.paste(image, (0, 24))
    font = ImageFont.load_default(size=14)
    caption = (f"T of {pattern.name} ({pattern.pitch_sequence}, {pattern.dx * 1e3:g} mm elements): "
               "contact green, void blue, rib orange, pitch starts red")
    ImageDraw.Draw(sheet).text((4, 4), caption, fill="black", font=font)
    return sheet


if __name__ == "__main__":
    meta = drawing_metadata("block-tiebar-pitch")
    result = analyse_tread_drawing(meta["path"], pitch_sequence="SML", element_size=1e-3, name=meta["name"])
    drawing_figure(result).save(FIGURE)
    print(f"{FIGURE}: {result.pattern.shape[0]} x {result.pattern.shape[1]} elements, mean T "
          f"{result.pattern.t_mean:.4f}")
