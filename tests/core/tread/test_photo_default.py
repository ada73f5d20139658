"""Photos work by default: an upload segments with ``auto``, ridge ignores shadows, a refusal names what would pass,
and an old project keeps its otsu."""

import io
import json

import imageio.v3 as iio
import numpy as np
import pytest

from core.design import Design, TreadDesign
from core.errors import TreadexError
from core.simulation import build_tread
from core.tread.image import image_to_grey
from core.tread.pipeline import analyse_tread_image
from core.tread.segmentation import QUALITY_FLOOR, segment
from tests.core.cli.in_process import run

from .realistic_cases import LENGTH, PIXEL, WIDTH, iou, shaded_photo, truth


def png(pixels):
    buffer = io.BytesIO()
    iio.imwrite(buffer, pixels, extension=".png")
    return buffer.getvalue()


@pytest.fixture(scope="module")
def reference():
    contact, _ = truth()
    return analyse_tread_image(image_to_grey(contact), width=WIDTH, length=LENGTH).pattern


@pytest.fixture(scope="module")
def shaded_upload():
    return TreadDesign.from_image("shaded.png", png(shaded_photo().pixels), width=WIDTH, length=LENGTH)


def wide_void():
    """Two 50 mm shoulders around a 60 mm void (an off-road lug), 4 px/mm: no groove line for ridge, nor for local."""
    grey = np.full((240, 640), 0.8, dtype=np.float32)
    grey[:, 200:440] = 0.2
    return grey + np.random.default_rng(0).normal(0, 0.02, grey.shape).astype(np.float32)


class TestTheDefault:
    def test_an_upload_segments_with_auto(self, shaded_upload):
        assert shaded_upload.method == "auto" and shaded_upload.resolved().method == "auto"

    def test_a_chosen_method_stays(self):
        assert TreadDesign.from_image("a.png", png(shaded_photo().pixels), width=WIDTH, method="otsu").method == "otsu"

    @pytest.mark.parametrize(("name", "own"), [("summer-4rib", "otsu"), ("photo-summer", "auto")])
    def test_a_library_pattern_keeps_its_own(self, name, own):
        tread = TreadDesign(pattern=name)
        assert tread.method is None and tread.resolved().method == own

    def test_a_photo_with_uneven_light_matches_its_truth_with_no_options(self, shaded_upload, reference):
        result = build_tread(shaded_upload)
        assert result.method in ("local", "ridge")
        assert iou(result.pattern.IT, reference.IT) >= 0.9
        assert result.pattern.contact_ratio == pytest.approx(reference.contact_ratio, abs=0.04)

    def test_otsu_alone_does_not(self, shaded_upload, reference):
        # what the default was: one threshold takes the shadow and the dark right side for groove
        plain = build_tread(TreadDesign.from_image("s.png", shaded_upload.image.data, width=WIDTH, length=LENGTH,
                                                   method="otsu"))
        assert iou(plain.pattern.IT, reference.IT) < 0.7


class TestRidgeInShadow:
    def test_the_dark_lower_third_stays_contact(self):
        grey = shaded_photo().pixels.astype(np.float32) / 255
        found = segment(grey, "ridge", cleanup_px=4, pixel_size=(PIXEL, PIXEL))
        contact, _ = truth()
        lower = slice(grey.shape[0] * 3 // 4, grey.shape[0])
        assert iou(found.contact[lower], contact[lower]) >= 0.9

    def test_a_given_threshold_is_one_level(self):
        grey = shaded_photo().pixels.astype(np.float32) / 255
        assert segment(grey, "ridge", threshold=0.4, pixel_size=(PIXEL, PIXEL)).threshold == pytest.approx(0.4)


class TestRefusals:
    @pytest.mark.parametrize("method", ["ridge", "local"])
    def test_name_the_method_that_would_pass(self, method):
        with pytest.raises(TreadexError) as refused:
            segment(wide_void(), method, cleanup_px=4, pixel_size=(PIXEL, PIXEL), source="lug.png")
        message = str(refused.value)
        passing = segment(wide_void(), "otsu", cleanup_px=4, pixel_size=(PIXEL, PIXEL)).quality
        assert passing >= QUALITY_FLOOR
        assert "(quality 0.1" in message
        assert f"with {method}; otsu {passing:.2f} would pass: `--method otsu`)" in message

    def test_say_when_none_would(self):
        noise = np.random.default_rng(5).random((200, 300)).astype(np.float32)
        with pytest.raises(TreadexError, match=r"\(quality 0\.\d\d with otsu; at best (local|ridge) 0\.\d\d, below "
                                               r"0\.25\): is it a tread image\?"):
            segment(noise, "otsu", cleanup_px=4, source="noise.png")

    def test_on_the_command_line(self, tmp_path):
        path = tmp_path / "lug.png"
        iio.imwrite(path, np.rint(np.clip(wide_void(), 0, 1) * 255).astype(np.uint8))
        status, out, err = run("tread", path, "--width-mm", 160, "--method", "ridge")
        assert status == 2 and out == ""
        assert err.strip().splitlines()[-1].endswith("would pass: `--method otsu`): is it a tread image?")
        status, out, _ = run("tread", path, "--width-mm", 160, "--json")  # the default, auto, finds it
        assert status == 0 and json.loads(out)["method"] == "otsu"


class TestOldProjects:
    def test_an_upload_saved_without_a_method_keeps_otsu(self, shaded_upload):
        # written before uploads defaulted to auto: the canonical form left the method (then None) out
        old = Design(tread=shaded_upload).to_dict()
        del old["tread"]["method"]
        design = Design.from_dict(old, "old.treadex.json")
        assert design.tread.method == "otsu"
        kept = build_tread(design.tread).pattern
        otsu = build_tread(TreadDesign.from_image("s.png", shaded_upload.image.data, width=WIDTH, length=LENGTH,
                                                  method="otsu")).pattern
        np.testing.assert_array_equal(kept.T, otsu.T)
        assert not np.array_equal(kept.IT, build_tread(shaded_upload).pattern.IT)  # the rule is what keeps it

    def test_a_new_project_names_the_method_and_reads_back(self, shaded_upload):
        design = Design(tread=shaded_upload)
        assert design.to_dict()["tread"]["method"] == "auto"
        assert Design.from_json(design.to_json()) == design

    def test_a_library_pattern_is_unaffected(self):
        design = Design.from_dict({"format": "treadex-project", "version": 2, "tread": {"pattern": "photo-summer"}})
        assert design.tread.method is None and design == Design(tread=TreadDesign(pattern="photo-summer"))

    def test_a_version_1_upload_keeps_otsu(self):
        from pathlib import Path

        design = Design.load(Path(__file__).parents[1] / "data" / "v1-upload.treadex.json")
        assert design.tread.method == "otsu"
