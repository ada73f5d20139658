"""Thresholds, the cleanup of specks and holes, and depth maps (core.tread.segmentation), on images of known truth."""

import numpy as np
import pytest

from core.errors import TreadexError
from core.tread.image import decode_tread_image, image_to_grey
from core.tread.segmentation import cleanup_pixels, contact_mask, depth_ratios, otsu_threshold, remove_small_components

from .test_image import pattern_u8, write


class TestSegmentation:
    def test_otsu_splits_two_populations(self):
        rng = np.random.default_rng(3)
        grey = np.concatenate([rng.normal(0.2, 0.03, 5000), rng.normal(0.8, 0.03, 5000)]).clip(0, 1)
        threshold = otsu_threshold(grey)
        assert (grey[:5000] <= threshold).all() and (grey[5000:] > threshold).all()

    def test_otsu_matches_skimage_on_overlapping_populations(self):
        from skimage.filters import threshold_otsu

        rng = np.random.default_rng(4)
        grey = np.concatenate([rng.normal(0.35, 0.1, 6000), rng.normal(0.7, 0.12, 4000)]).clip(0, 1)
        assert otsu_threshold(grey) == pytest.approx(threshold_otsu(grey), abs=2e-3)

    def test_otsu_uniform_and_binary(self):
        assert otsu_threshold(np.ones((4, 4))) == 0.5
        assert otsu_threshold(np.array([0.2, 0.2, 0.6])) == pytest.approx(0.4)

    def test_manual_threshold_and_invert(self):
        grey = np.array([[0.1, 0.3, 0.6, 0.9]], dtype=np.float32)
        image = image_to_grey(grey)
        assert contact_mask(image, threshold=0.5)[0].tolist() == [[False, False, True, True]]
        assert contact_mask(image, threshold=0.2)[0].tolist() == [[False, True, True, True]]
        # ink footprint: dark is contact
        assert contact_mask(image, threshold=0.5, invert=True)[0].tolist() == [[True, True, False, False]]

    @pytest.mark.parametrize("value", [-0.1, 1.5, float("nan"), "x"])
    def test_bad_threshold(self, value):
        with pytest.raises(TreadexError, match="threshold"):
            contact_mask(image_to_grey(pattern_u8()), threshold=value)

    def test_cleanup_removes_specks_and_holes_up_to_size(self):
        pixels = pattern_u8()
        pixels[2, 2] = 255  # 1-px contact speck in the groove
        pixels[10:12, 20:22] = 0  # 4-px hole in the land
        pixels[15:18, 20:23] = 0  # 9-px hole: kept with size 4
        image = image_to_grey(pixels)
        raw, _ = contact_mask(image, threshold=0.5)
        clean, _ = contact_mask(image, threshold=0.5, cleanup_px=4)
        assert raw[2, 2] and not clean[2, 2]
        assert not raw[10, 20] and clean[10:12, 20:22].all()
        assert not clean[15:18, 20:23].any()

    @pytest.mark.parametrize("connectivity", [1, 2])
    @pytest.mark.parametrize("size", [1, 4, 30])
    def test_cleanup_matches_skimage(self, connectivity, size):
        from skimage.morphology import remove_small_objects

        mask = np.random.default_rng(size).random((120, 90)) > 0.55
        expected = remove_small_objects(mask, max_size=size, connectivity=connectivity)
        assert np.array_equal(remove_small_components(mask, size, connectivity), expected)

    def test_cleanup_size_in_pixels(self):
        # 0.25 mm² at 0.1 mm pixels is 25 pixels
        assert cleanup_pixels(0.25e-6, (0.1e-3) ** 2) == 25
        assert cleanup_pixels(0.0, 1e-8) == 0
        with pytest.raises(TreadexError, match="cleanup_area"):
            cleanup_pixels(-1, 1e-8)


class TestDepthMaps:
    @pytest.mark.parametrize("dtype, full", [(np.uint8, 255), (np.uint16, 65535)])
    @pytest.mark.parametrize("suffix", [".png", ".tif"])
    def test_levels_decode(self, tmp_path, dtype, full, suffix):
        levels = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
        pixels = np.rint(np.tile(levels, (3, 1)) * full).astype(dtype)
        image = decode_tread_image(write(tmp_path / f"d{suffix}", pixels))
        ratios, contact = depth_ratios(image)
        assert np.allclose(ratios[0], levels, atol=1e-6)
        assert contact[0].tolist() == [False, False, False, False, True]

    def test_noise_is_quantised(self):
        rng = np.random.default_rng(0)
        height = np.repeat([[0.0, 0.5, 1.0]], 50, axis=0) + rng.normal(0, 0.004, (50, 3))
        image = image_to_grey(np.rint(height.clip(0, 1) * 65535).astype(np.uint16))
        ratios, contact = depth_ratios(image)
        assert np.allclose(ratios[:, 0], 0) and np.allclose(ratios[:, 1], 0.5)
        assert contact[:, 2].all() and not contact[:, :2].any()

    def test_contact_level(self):
        image = image_to_grey(np.array([[0.5, 0.8, 1.0]], dtype=np.float32))
        assert depth_ratios(image, contact_level=0.8)[1].tolist() == [[False, True, True]]
