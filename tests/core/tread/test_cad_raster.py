"""A drawing and a 20 px/mm raster export of it roll to the same spectra (within 0.5 dB per 1/3-octave band),
and the drawing's T is the exact one (the raster's is within its pixels' staircase)."""

import numpy as np
import pytest
import shapely

from core.design import Design, TreadDesign
from core.simulation import simulate
from core.spectra import third_octave_levels
from core.tread.cad.drawing import read_drawing
from core.tread.cad.outlines import pitch_outlines
from patterns.drawings import write_svg

SHAPES = [("rect", "TREAD", 0.0, 0.0, 30.0, 60.0), ("rect", "GROOVE", 0.0, 14.3, 30.0, 5.6),
          ("rect", "GROOVE", 0.0, 40.2, 30.0, 6.1), ("polygon", "GROOVE", [(11.0, 0.0), (15.5, 0.0), (17.0, 14.3),
                                                                          (12.5, 14.3)]),
          ("circle", "GROOVE", 6.0, 30.0, 3.3), ("rect", "GROOVE", 20.0, 46.3, 3.1, 13.7)]
PITCH = (30.0, 60.0)
SEQUENCE = "SMLMSLMSMLLSMSML"
PX_PER_MM = 20
SETTINGS = {"tread.element_size": 2e-3, "footprint.length": 0.05, "footprint.width": 0.05, "road.kind": "smooth",
            "analysis.upper_frequency": 1500.0}


def raster_export(outlines):
    """The drawn pitch as a black-and-white PNG at 20 px/mm: a pixel is white where its centre is contact."""
    rows, cols = round(outlines.length * 1e3 * PX_PER_MM), round(outlines.width * 1e3 * PX_PER_MM)
    x = (np.arange(rows) + 0.5) * outlines.length / rows
    y = (np.arange(cols) + 0.5) * outlines.width / cols
    inside = shapely.contains_xy(outlines.contact, x[:, None], y[None, :])
    return np.where(inside, 255, 0).astype(np.uint8)


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    import imageio.v3 as iio

    folder = tmp_path_factory.mktemp("raster")
    svg = folder / "pitch.svg"
    write_svg(svg, SHAPES, PITCH)
    outlines = pitch_outlines(read_drawing(svg))
    png = folder / "pitch.png"
    iio.imwrite(png, raster_export(outlines))
    drawn = TreadDesign.from_drawing("pitch.svg", svg.read_bytes(), pitch_sequence=SEQUENCE)
    image = TreadDesign.from_image("pitch.png", png.read_bytes(), width=PITCH[1] * 1e-3, length=PITCH[0] * 1e-3,
                                   pitch_sequence=SEQUENCE)
    runs = [simulate(Design().replace({"tread": tread}).replace(SETTINGS), warn=False) for tread in (drawn, image)]
    return outlines, runs


def test_the_drawing_and_its_raster_give_the_same_spectra(both):
    _, (drawn, raster) = both
    assert drawn.pattern.shape == raster.pattern.shape
    assert drawn.kinematics.time_step == raster.kinematics.time_step
    for zone in drawn.result.zone_force:
        a = third_octave_levels(drawn.result.zone_force[zone], drawn.kinematics.time_step)
        b = third_octave_levels(raster.result.zone_force[zone], raster.kinematics.time_step)
        heard = np.isfinite(a.level_db) & (a.level_db > a.level_db[np.isfinite(a.level_db)].max() - 40)
        assert heard.sum() >= 5
        assert np.abs(a.level_db[heard] - b.level_db[heard]).max() <= 0.5, zone


def test_the_drawings_t_is_exact_and_the_rasters_is_near_it(both):
    outlines, (drawn, raster) = both
    ratios = {"S": 0.8, "M": 1.0, "L": 1.2}
    exact = outlines.contact.area * sum(ratios[c] for c in SEQUENCE)
    area = drawn.pattern.element_area
    assert drawn.pattern.T.sum() * area == pytest.approx(exact, rel=1e-9)
    # the raster's staircase: within half a pixel along the outline's length
    pixel = 1e-3 / PX_PER_MM
    assert abs(raster.pattern.T.sum() * area - exact) <= 0.5 * pixel * outlines.contact.length * 4.8 * 1.0
