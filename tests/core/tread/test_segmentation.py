"""Segmentation methods, quality and refusal, on images whose truth is known."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import TreadexError
from core.tread.image import image_to_grey
from core.tread.pipeline import analyse_tread_image
from core.tread.segmentation import (
    QUALITY_FLOOR,
    block_mean,
    illumination,
    otsu_threshold,
    segment,
    segmentation_outline,
    segmentation_quality,
    upsample,
)

from .realistic_cases import GROOVE_CENTRES, LENGTH, PIXEL, WIDTH, circumferential_groove_centres, image, iou, truth


def analysed(kind, method, rotation_deg=0.0, **options):
    """The pipeline on a realistic image, deskewed and cropped, at 1 mm elements."""
    found = image(kind, rotation_deg)
    return analyse_tread_image(image_to_grey(found.pixels), width=WIDTH, length=LENGTH, method=method,
                               invert=kind == "print", deskew=True, crop="auto", **options)


def truth_pattern():
    contact, _ = truth()
    return analyse_tread_image(image_to_grey(contact), width=WIDTH, length=LENGTH)


class TestAgainstTheTruth:
    @pytest.mark.parametrize(("kind", "method"), [("photo", "local"), ("photo", "ridge"), ("photo", "auto"),
                                                  ("print", "otsu"), ("print", "local"), ("print", "ridge"),
                                                  ("print", "auto")])
    def test_it_matches_the_truth(self, kind, method):
        result = analysed(kind, method, rotation_deg=2.0)
        reference = truth_pattern().pattern
        assert result.pattern.shape == reference.shape
        assert iou(result.pattern.IT, reference.IT) >= 0.9
        # the grooves too, not only the land (Sauvola's local threshold is the weakest on blotchy ink)
        assert iou(result.pattern.IT == 0, reference.IT == 0) >= (0.85 if method in ("auto", "ridge") else 0.7)

    @pytest.mark.parametrize("kind", ["photo", "print"])
    @pytest.mark.parametrize("rotation_deg", [0.0, 3.0, -5.0])
    def test_circumferential_groove_centres_within_2_mm(self, kind, rotation_deg):
        result = analysed(kind, "auto", rotation_deg=rotation_deg)
        found = circumferential_groove_centres(result.contact, result.pixel_size[1])
        assert len(found) == len(GROOVE_CENTRES)
        assert np.abs(np.subtract(found, GROOVE_CENTRES)).max() <= 2e-3

    def test_otsu_fails_on_uneven_light_and_auto_does_not(self):
        # the reason for the other methods: one threshold follows the light across a photograph
        plain = analysed("photo", "otsu")
        chosen = analysed("photo", "auto")
        reference = truth_pattern().pattern
        assert iou(plain.pattern.IT == 0, reference.IT == 0) < 0.7
        assert chosen.method in ("local", "ridge") and chosen.quality > plain.quality
        assert iou(chosen.pattern.IT == 0, reference.IT == 0) >= 0.85

    def test_clean_image_keeps_otsu(self):
        contact, _ = truth()
        grey = contact.astype(np.float32)
        found = segment(grey, "auto", pixel_size=(PIXEL, PIXEL))
        assert found.method == "otsu" and found.threshold == 0.5
        assert np.array_equal(found.contact, contact)
        assert found.quality > 0.8 and set(found.scores) == {"otsu", "local", "ridge"}

    def test_reported_in_the_result(self):
        result = analysed("photo", "auto", rotation_deg=2.0)
        report = result.segmentation()
        assert set(report) == {"method", "threshold", "quality", "rotation_deg", "crop_box"}
        assert report["method"] == result.method and 0 < report["quality"] <= 1
        assert abs(report["rotation_deg"] - 2.0) <= 0.5
        r0, r1, c0, c1 = report["crop_box"]
        assert abs((c1 - c0) - truth()[0].shape[1]) <= 6 and abs((r1 - r0) - truth()[0].shape[0]) <= 6


class TestBadInput:
    @pytest.mark.parametrize("method", ["otsu", "local", "ridge", "auto"])
    def test_pure_noise_is_refused_saying_what_was_found(self, method):
        noise = np.random.default_rng(5).random((200, 300)).astype(np.float32)
        with pytest.raises(TreadexError, match=r"no groove structure found in noise.png \(quality 0\.\d\d"):
            segment(noise, method, cleanup_px=4, source="noise.png")

    @pytest.mark.parametrize("level", [0.0, 0.5, 0.9])
    def test_uniform_image_is_refused(self, level):
        with pytest.raises(TreadexError, match=rf"no groove structure found: it is uniform \(grey {level:g}"):
            segment(np.full((40, 60), level, dtype=np.float32), "auto")

    def test_a_white_image_is_a_slick(self):
        found = segment(np.ones((40, 60), dtype=np.float32), "auto")
        assert found.contact.all() and found.quality == 1.0

    def test_refused_through_the_pipeline(self):
        noise = (np.random.default_rng(6).random((120, 160)) * 255).astype(np.uint8)
        with pytest.raises(TreadexError, match="no groove structure found"):
            analyse_tread_image(image_to_grey(noise), width=0.04, method="auto", source="noise.png")

    def test_unknown_method(self):
        with pytest.raises(TreadexError, match="method: 'best' is not one of auto, otsu, local, ridge"):
            segment(np.zeros((4, 4), dtype=np.float32), "best")


class TestQuality:
    def test_clean_two_tone_scores_high_and_noise_low(self):
        contact, _ = truth()
        grey = contact.astype(np.float32)
        assert segmentation_quality(grey, grey) > 0.8
        noise = np.random.default_rng(0).random(contact.shape)
        assert segmentation_quality(noise > 0.5, noise) < QUALITY_FLOOR / 2

    @settings(max_examples=25, deadline=None)
    @given(st.integers(0, 2**32 - 1), st.floats(0.05, 0.95))
    def test_quality_is_a_share(self, seed, level):
        grey = np.random.default_rng(seed).random((24, 30))
        q = segmentation_quality(grey > level, grey)
        assert 0.0 <= q <= 1.0

    def test_inverse_mask_scores_the_same(self):
        # a squared correlation: the sign of the relation does not count
        grey = np.tile(np.repeat([0.9, 0.2], 6), (20, 3))
        assert segmentation_quality(grey > 0.5, grey) == pytest.approx(segmentation_quality(grey < 0.5, grey))


class TestFastPaths:
    @settings(max_examples=20, deadline=None)
    @given(st.integers(1, 40), st.integers(1, 40), st.integers(1, 5), st.integers(0, 2**32 - 1))
    def test_block_mean_matches_a_loop(self, rows, cols, k, seed):
        values = np.random.default_rng(seed).random((rows, cols)).astype(np.float32)
        padded = np.pad(values, ((0, -rows % k), (0, -cols % k)), mode="edge")
        expected = np.array([[padded[i:i + k, j:j + k].mean() for j in range(0, padded.shape[1], k)]
                             for i in range(0, padded.shape[0], k)])
        np.testing.assert_allclose(block_mean(values, k), expected, rtol=1e-5, atol=1e-6)
        mask = values > 0.5  # a mask is counted in whole numbers: the same means
        np.testing.assert_allclose(block_mean(mask, k), block_mean(mask.astype(np.float32), k), rtol=0, atol=1e-7)

    @settings(max_examples=20, deadline=None)
    @given(st.integers(2, 30), st.integers(2, 30), st.integers(1, 4), st.integers(0, 2**32 - 1))
    def test_upsample_matches_pointwise_bilinear(self, rows, cols, k, seed):
        small = np.random.default_rng(seed).random((-(-rows // k), -(-cols // k))).astype(np.float32)
        fast = upsample(small, (rows, cols), k)

        def at(position, blocks):  # block-centre coordinate of a pixel centre, clamped at the edges
            p = min(max((position + 0.5) / k - 0.5, 0), blocks - 1)
            low = int(np.floor(p))
            return low, min(low + 1, blocks - 1), p - low

        for r in range(rows):
            r0, r1, wr = at(r, small.shape[0])
            for c in range(cols):
                c0, c1, wc = at(c, small.shape[1])
                expected = ((1 - wr) * ((1 - wc) * small[r0, c0] + wc * small[r0, c1])
                            + wr * ((1 - wc) * small[r1, c0] + wc * small[r1, c1]))
                assert fast[r, c] == pytest.approx(expected, abs=1e-5)

    def test_illumination_recovers_the_light_under_grooves(self):
        rows, cols = 120, 200
        v, u = np.mgrid[0:rows, 0:cols] / np.array([rows - 1, cols - 1])[:, None, None]
        light = 0.9 - 0.5 * u + 0.2 * (v - 0.5) ** 2
        grooves = (np.arange(cols) % 40 < 8)[None, :].repeat(rows, axis=0)
        grey = light * np.where(grooves, 0.3, 1.0)
        assert np.abs(illumination(grey) - light).max() < 0.02

    def test_otsu_method_is_todays_threshold(self):
        grey = (0.8 + 0.1 * np.random.default_rng(2).random((60, 80))).astype(np.float32)
        grey[:, 20:30] *= 0.2
        found = segment(grey, "otsu", threshold=None)
        assert found.threshold == otsu_threshold(grey)
        assert np.array_equal(found.contact, grey > found.threshold)

    def test_outline_is_the_boundary(self):
        contact = np.ones((6, 8), dtype=bool)
        contact[:, 3:5] = False
        outline = segmentation_outline(contact)
        assert outline[:, 2:6].all() and not outline[:, [0, 1, 6, 7]].any()


@pytest.mark.parametrize("kind", ["photo", "print"])
def test_the_cleanups_groove_labels_are_the_regions_own(kind):
    # the regions reuse the labels the hole cleanup found: the same regions as labelling again
    from core.tread.regions import label_grooves

    found = image(kind, 0.0)
    grey = found.pixels.astype(np.float32) / 255
    grey = 1 - grey if kind == "print" else grey
    segmented = segment(grey, "otsu", cleanup_px=4, pixel_size=(PIXEL, PIXEL), dotted=kind == "print")
    labels, count = segmented.groove_labels
    assert count == int(labels.max()) and np.array_equal(labels > 0, ~segmented.contact)
    reused = label_grooves(segmented.contact, (PIXEL, PIXEL), labels=segmented.groove_labels)
    fresh = label_grooves(segmented.contact, (PIXEL, PIXEL))
    assert np.array_equal(reused.labels, fresh.labels) and reused.regions == fresh.regions


@pytest.mark.parametrize("shape", [(1, 40), (2, 3), (5, 7), (3, 200)])
@pytest.mark.parametrize("method", ["otsu", "local", "ridge", "auto"])
def test_tiny_images_give_an_answer_or_a_clear_refusal(shape, method):
    # a few pixels: the light is a lower-degree polynomial, nothing is turned, the groove column is found
    pixels = np.full(shape, 255, dtype=np.uint8)
    pixels[:, shape[1] // 3] = 0
    try:
        result = analyse_tread_image(image_to_grey(pixels), width=shape[1] * 1e-3, method=method, deskew=True,
                                     crop="auto")
    except TreadexError as error:
        assert "no groove structure found" in str(error)
    else:
        assert result.rotation_deg == 0.0 and not result.contact[:, shape[1] // 3].any()
