"""``treadex tread`` and ``roll`` with --method, --deskew, --crop auto and --invert on photo- and print-like images."""

import json

import imageio.v3 as iio
import numpy as np
import pytest

from tests.core.cli.in_process import run
from tests.core.tread.realistic_cases import image


def written(tmp_path, kind, rotation_deg):
    path = tmp_path / f"{kind}.png"
    iio.imwrite(path, image(kind, rotation_deg).pixels)
    return path


@pytest.mark.parametrize(("kind", "extra"), [("photo", []), ("print", ["--invert"])])
def test_json_reports_the_segmentation(tmp_path, kind, extra):
    status, out, err = run("tread", written(tmp_path, kind, 3.0), "--width-mm", 160, "--length-mm", 60,
                           "--method", "auto", "--deskew", "--crop", "auto", *extra, "--json")
    assert status == 0, err
    report = json.loads(out)
    assert report["method"] in ("otsu", "local", "ridge")
    assert 0.25 <= report["quality"] <= 1 and 0 < report["threshold"] < 1
    assert abs(report["rotation_deg"] - 3.0) <= 0.5
    r0, r1, c0, c1 = report["crop_box"]
    assert abs((c1 - c0) - 640) <= 6 and abs((r1 - r0) - 240) <= 6
    assert report["shape"] == [60, 160]


def test_text_output_names_the_segmentation(tmp_path):
    status, out, _ = run("tread", written(tmp_path, "photo", 2.0), "--width-mm", 160, "--method", "ridge",
                         "--deskew", "--crop", "auto")
    assert status == 0
    line = next(text for text in out.splitlines() if text.startswith("segmentation"))
    assert line.startswith("segmentation   ridge, threshold") and "quality" in line and "turned back" in line
    assert "tread band rows" in line


def test_without_the_options_nothing_is_turned_or_cropped(tmp_path):
    status, out, _ = run("tread", written(tmp_path, "photo", 0.0), "--width-mm", 160, "--json")
    report = json.loads(out)
    assert status == 0 and report["method"] in ("local", "ridge")  # an upload's default is auto: not one threshold
    assert report["rotation_deg"] == 0.0 and report["crop_box"] is None


@pytest.mark.parametrize(("args", "message"), [
    (["--method", "best"], "--method: 'best' is not one of auto, otsu, local, ridge"),
    (["--crop", "tight"], "--crop: 'tight' is not one of none, auto"),
])
def test_bad_options_exit_2_with_one_line(tmp_path, args, message):
    status, out, err = run("tread", written(tmp_path, "photo", 0.0), "--width-mm", 160, *args)
    assert status == 2 and out == ""
    assert err.strip().splitlines() == [f"treadex tread: error: {message}"]


def test_noise_is_refused_saying_what_was_found(tmp_path):
    path = tmp_path / "noise.png"
    iio.imwrite(path, (np.random.default_rng(1).random((200, 300)) * 255).astype(np.uint8))
    status, _, err = run("tread", path, "--width-mm", 100, "--method", "auto")
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1
    assert "no groove structure found in" in lines[0] and "(quality 0." in lines[0]


def test_roll_reports_the_segmentation_of_a_library_photo():
    status, out, err = run("roll", "photo-summer", "--element-mm", 4, "--load-n", 4000, "--speed-kmh", 80,
                           "--road-kind", "smooth", "--revolutions", 0.2, "--json")
    assert status == 0, err
    segmentation = json.loads(out)["segmentation"]
    assert segmentation["method"] in ("local", "ridge") and segmentation["quality"] > 0.5
    assert abs(segmentation["rotation_deg"] - 3.0) <= 0.5 and len(segmentation["crop_box"]) == 4
