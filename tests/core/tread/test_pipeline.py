"""Image → TreadPattern end to end, on synthetic images written in each format."""

import imageio.v3 as iio
import numpy as np
import pytest
import tifffile

from core.errors import TreadexError
from core.tread.image import image_to_grey
from core.tread.pattern import TreadPattern
from core.tread.pipeline import analyse_tread_file, analyse_tread_image, tread_pattern_from_image
from core.tread.regions import Annotation
from core.tread.rib_factor import ANCHORED_TABLE, TableRibFactorLaw


def ribs_image():
    """100 x 80 px at 0.5 mm: 40 x 50 mm; two 10-px (5 mm) circumferential grooves.

    Land = 60 of 80 columns → contact ratio 0.75.
    """
    image = np.full((100, 80), 255, dtype=np.uint8)
    image[:, 20:30] = 0
    image[:, 50:60] = 0
    return image


def tiebar_image():
    """Ribs plus two closed lateral slots (4 mm x 10 mm) for tie-bars; land 0.75 − 2·80/8000."""
    image = ribs_image()
    image[20:28, 2:18] = 0  # slot A: 8 x 16 px = 4 x 8 mm
    image[60:68, 62:78] = 0  # slot B
    return image


def write(path, pixels):
    if path.suffix == ".tif":
        tifffile.imwrite(path, pixels)
    elif path.suffix == ".jpg":
        iio.imwrite(path, pixels, quality=95)
    else:
        iio.imwrite(path, pixels)
    return path


class TestKnownRatios:
    @pytest.mark.parametrize("suffix", [".png", ".bmp", ".tif", ".jpg"])
    def test_land_sea_ratio(self, tmp_path, suffix):
        path = write(tmp_path / f"ribs{suffix}", ribs_image())
        result = analyse_tread_file(path, width=40e-3)
        p = result.pattern
        assert p.shape == (50, 40) and (p.dx, p.dy) == pytest.approx((1e-3, 1e-3))
        assert len(p.annotations) == 2
        if suffix == ".jpg":  # lossy: edges may move by a pixel
            assert result.contact.mean() == pytest.approx(0.75, abs=0.03)
            assert p.t_mean == pytest.approx(0.75, abs=0.03)
            assert [r["width_mm"] for r in p.annotations] == pytest.approx([5.0, 5.0], abs=0.6)
            return
        assert p.contact_ratio == pytest.approx(0.75)
        assert p.t_mean == pytest.approx(0.75, abs=1e-6)
        assert [r["width_mm"] for r in p.annotations] == pytest.approx([5.0, 5.0])

    def test_pattern_shortcut(self, tmp_path):
        pattern = tread_pattern_from_image(write(tmp_path / "r.png", ribs_image()), width=40e-3, element_size=2e-3)
        assert isinstance(pattern, TreadPattern) and pattern.shape == (25, 20)
        assert pattern.source.endswith("r.png")

    def test_rgba_and_16bit(self, tmp_path):
        rgba = np.stack([ribs_image()] * 4, axis=-1).astype(np.uint16) * 257
        rgba[..., 3] = 65535
        rgba[:, :10, 3] = 0  # transparent strip is groove even though white
        rgba[:, :10, :3] = 65535
        path = tmp_path / "x.tif"  # Pillow cannot write 16-bit RGBA PNG; tifffile can
        tifffile.imwrite(path, rgba, photometric="rgb", extrasamples=["unassalpha"])
        p = analyse_tread_file(path, width=40e-3).pattern
        assert p.contact_ratio == pytest.approx(50 / 80)

    def test_tie_bar_areas_and_factors(self):
        image = image_to_grey(tiebar_image())
        notes = [Annotation((12.0e-3, 5.0e-3), 0.25), Annotation((32.0e-3, 35.0e-3), 0.75)]
        result = analyse_tread_image(image, width=40e-3, annotations=notes)
        slots = [r for r in result.regions.regions if r.annotated]
        assert [r.area_m2 for r in slots] == pytest.approx([32e-6, 32e-6])
        assert [r.width_m for r in slots] == pytest.approx([4e-3, 4e-3])  # ≤ 5.08 mm: paper rule
        assert [r.t for r in slots] == pytest.approx([0.6, 0.95])
        land = 0.75 - 2 * 128 / 8000
        assert result.pattern.contact_ratio == pytest.approx(land, abs=1e-9)
        # pixel-level mean: land + 0.6·A + 0.95·B over the image
        expected_t = land + (0.6 + 0.95) * 128 / 8000
        assert result.pixel_t.mean() == pytest.approx(expected_t, rel=1e-6)
        assert result.pattern.t_mean == pytest.approx(expected_t, rel=1e-6)  # 1 mm divides the image

    def test_rib_factor_law_option(self):
        image = image_to_grey(tiebar_image())
        notes = [Annotation((12.0e-3, 5.0e-3), 0.375)]
        paper = analyse_tread_image(image, width=40e-3, annotations=notes)
        table = analyse_tread_image(image, width=40e-3, annotations=notes, rib_factor_law="table")
        linear = TableRibFactorLaw([0, 1], [0.005], [[0.0], [1.0]], name="linear")
        own = analyse_tread_image(image, width=40e-3, annotations=notes, rib_factor_law=linear)
        t_of = lambda r: [x.t for x in r.regions.regions if x.annotated][0]  # noqa: E731
        assert t_of(paper) == pytest.approx(0.6)
        assert t_of(table) == pytest.approx(float(ANCHORED_TABLE.factor(0.375, 4e-3)))
        assert t_of(own) == pytest.approx(0.375)

    def test_invert_ink_footprint(self):
        ink = 255 - ribs_image()  # dark ink where the tread contacts
        p = analyse_tread_image(image_to_grey(ink), width=40e-3, invert=True).pattern
        assert p.contact_ratio == pytest.approx(0.75)

    def test_manual_threshold(self):
        image = ribs_image()
        image[:, 0:10] = 150  # mid grey: contact at 0.5, groove at 0.7
        at_half = analyse_tread_image(image_to_grey(image), width=40e-3, threshold=0.5).pattern
        at_high = analyse_tread_image(image_to_grey(image), width=40e-3, threshold=0.7).pattern
        assert at_half.contact_ratio == pytest.approx(0.75)
        assert at_high.contact_ratio == pytest.approx(0.625)


class TestOrientation:
    def test_top_row_is_row_zero_and_left_is_column_zero(self):
        image = np.zeros((40, 60), dtype=np.uint8)
        image[:10, :] = 255  # contact band at the top
        image[:, :6] = 255  # and at the left
        p = analyse_tread_image(image_to_grey(image), width=60e-3).pattern
        assert p.IT[:10].all() and not p.IT[10:, 6:].any()
        assert p.IT[:, :6].all()
        assert p.T.shape == (40, 60)  # rows (rolling) x columns (lateral)

    def test_pitch_layout_keeps_image_row_order(self):
        image = np.zeros((20, 10), dtype=np.uint8)
        image[:5] = 255  # leading quarter of each pitch is contact
        p = analyse_tread_image(image_to_grey(image), width=10e-3, circumference=60e-3).pattern
        assert p.pitch_count == 3
        assert p.IT[:5].all() and not p.IT[5:20].any() and p.IT[20:25].all()


class TestDepthMap:
    @pytest.mark.parametrize("dtype, full, suffix",
                             [(np.uint8, 255, ".png"), (np.uint16, 65535, ".png"), (np.uint16, 65535, ".tif")])
    def test_tie_bars_from_heights(self, tmp_path, dtype, full, suffix):
        height = np.ones((80, 60))
        height[:, 20:28] = 0.0  # 8-px (4 mm at 0.5 mm) groove
        height[30:40, 20:28] = 0.25  # tie-bar at 25 %
        height[60:70, 20:28] = 0.75  # tie-bar at 75 %
        pixels = np.rint(height * full).astype(dtype)
        result = analyse_tread_file(write(tmp_path / f"d{suffix}", pixels), width=30e-3, depth_map=True)
        regions = sorted(result.regions.regions, key=lambda r: r.rib_height_ratio)
        # the bars split the floor in two (rows 40-60, and 70-30 across the wrap)
        assert [r.rib_height_ratio for r in regions] == pytest.approx([0.0, 0.0, 0.25, 0.75])
        assert [r.t for r in regions] == pytest.approx([0.0, 0.0, 0.6, 0.95])
        assert [r.area_m2 for r in regions] == pytest.approx([80e-6, 40e-6, 20e-6, 20e-6])
        assert [r.width_m for r in regions] == pytest.approx([4e-3] * 4)
        assert result.pattern.contact_ratio == pytest.approx(52 / 60)
        expected = (52 * 80 + 80 * 0.6 + 80 * 0.95) / (80 * 60)
        assert result.pattern.t_mean == pytest.approx(expected, rel=1e-6)

    def test_annotation_overrides_depth(self):
        height = np.ones((40, 40))
        height[:, 10:18] = 0.25
        image = image_to_grey(np.rint(height * 255).astype(np.uint8))
        result = analyse_tread_image(image, width=20e-3, depth_map=True, annotations=[Annotation((5e-3, 7e-3), 0.8)])
        assert result.regions.regions[0].rib_height_ratio == 0.8


class TestConservation:
    @pytest.mark.parametrize("element_mm", [1.0, 2.0, 2.5, 5.0])
    def test_element_mean_equals_pixel_mean(self, element_mm):
        result = analyse_tread_image(
            image_to_grey(tiebar_image()), width=40e-3, element_size=element_mm * 1e-3,
            annotations=[Annotation((12.0e-3, 5.0e-3), 0.25)],
        )
        assert result.pattern.t_mean == pytest.approx(float(result.pixel_t.mean()), rel=0.01)
        assert result.pattern.t_mean == pytest.approx(float(result.pixel_t.mean()), rel=1e-6)

    def test_pitch_sequence_lengths_sum_to_circumference(self):
        result = analyse_tread_image(
            image_to_grey(ribs_image()), width=40e-3, pitch_sequence="SMLLMS" * 7, tire_size="205/55R16"
        )
        p = result.pattern
        assert p.pitch_count == 42
        assert sum(p.pitch_lengths) == pytest.approx(p.circumferential_length)
        assert p.circumferential_length == pytest.approx(np.pi * 0.6319, rel=1e-9)
        assert p.t_mean == pytest.approx(0.75, abs=1e-3)  # stretching keeps the land share


class TestBadInput:
    def test_no_contact(self):
        with pytest.raises(TreadexError, match="no contacting area at all"):
            analyse_tread_image(image_to_grey(np.zeros((10, 10), dtype=np.uint8)), width=10e-3)

    def test_transparent_only(self):
        rgba = np.full((10, 10, 4), 255, dtype=np.uint8)
        rgba[..., 3] = 0
        with pytest.raises(TreadexError, match="no contacting area"):
            analyse_tread_image(image_to_grey(rgba), width=10e-3)

    def test_element_larger_than_image(self):
        with pytest.raises(TreadexError, match="larger than the image"):
            analyse_tread_image(image_to_grey(ribs_image()), width=40e-3, element_size=60e-3)

    def test_annotation_outside_image(self):
        with pytest.raises(TreadexError, match="outside the image"):
            analyse_tread_image(image_to_grey(ribs_image()), width=40e-3,
                                annotations=[Annotation((55.0e-3, 5.0e-3), 0.5)])

    def test_circumference_and_tire_size_exclusive(self):
        with pytest.raises(TreadexError, match="not both"):
            analyse_tread_image(image_to_grey(ribs_image()), width=40e-3, circumference=100e-3, tire_size="205/55R16")

    def test_invalid_tire_size(self):
        with pytest.raises(TreadexError, match="tire_size"):
            analyse_tread_image(image_to_grey(ribs_image()), width=40e-3, tire_size="205/55")

    def test_missing_scale(self):
        with pytest.raises(TreadexError, match="scale"):
            analyse_tread_image(image_to_grey(ribs_image()))
