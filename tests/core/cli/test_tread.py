"""``treadex tread`` run as a real command."""

import json
import struct
import subprocess
import sys
import zlib

import imageio.v3 as iio
import numpy as np
import pytest

from core.tread.pattern import TreadPattern


def treadex(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "core", "tread", *map(str, args)], capture_output=True, text=True, cwd=cwd
    )


def ribs_png(tmp_path):
    image = np.full((100, 80), 255, dtype=np.uint8)
    image[:, 20:30] = 0
    image[:, 50:60] = 0
    image[20:28, 2:18] = 0  # closed slot: 4 x 8 mm at 0.5 mm/px
    path = tmp_path / "ribs.png"
    iio.imwrite(path, image)
    return path


def test_json_report_keys_and_values(tmp_path):
    done = treadex(ribs_png(tmp_path), "--width-mm", 40, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    for key in ("shape", "element_size_mm", "contact_ratio", "t_mean", "pitch_count", "circumference_mm", "regions"):
        assert key in report
    assert report["shape"] == [50, 40] and report["element_size_mm"] == pytest.approx([1.0, 1.0])
    assert report["contact_ratio"] == pytest.approx(0.75 - 128 / 8000)
    assert report["pitch_count"] == 1 and report["circumference_mm"] == pytest.approx(50.0)
    assert len(report["regions"]) == 3
    for region in report["regions"]:
        assert set(region) >= {"id", "area_mm2", "width_mm", "rib_height_ratio", "t"}
    # ids in raster order of first pixel: both grooves start on row 0, the slot on row 20
    assert [r["width_mm"] for r in report["regions"]] == pytest.approx([5.0, 5.0, 4.0])


def test_annotations_out_and_preview(tmp_path):
    notes = tmp_path / "a.json"
    notes.write_text(json.dumps([{"at_mm": [12.0, 5.0], "rib_height_ratio": 0.25}]))
    out, preview = tmp_path / "t.npz", tmp_path / "t.png"
    done = treadex(ribs_png(tmp_path), "--width-mm", 40, "--annotations", notes, "--out", out,
                   "--preview", preview, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert sorted(r["t"] for r in report["regions"]) == pytest.approx([0.0, 0.0, 0.6])
    pattern = TreadPattern.from_npz(out)
    assert pattern.shape == (50, 40) and pattern.t_mean == pytest.approx(report["t_mean"])
    assert iio.imread(preview).shape == (200, 160)


def test_save_annotations_then_edit_and_reload(tmp_path):
    image = ribs_png(tmp_path)
    saved = tmp_path / "regions.json"
    assert treadex(image, "--width-mm", 40, "--save-annotations", saved).returncode == 0
    data = json.loads(saved.read_text())
    data["regions"][2]["rib_height_ratio"] = 0.75  # the slot
    saved.write_text(json.dumps(data))
    report = json.loads(treadex(image, "--width-mm", 40, "--annotations", saved, "--json").stdout)
    assert [r["t"] for r in report["regions"]] == pytest.approx([0.0, 0.0, 0.95])


def test_library_pattern_with_pitch_sequence():
    done = treadex("summer-4rib", "--pitch-sequence", "SMLLMS", "--circumference-mm", 180, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["pitch_count"] == 6 and report["circumference_mm"] == pytest.approx(180.0)
    assert sum(report["pitch_lengths_mm"]) == pytest.approx(180.0)
    assert report["pitch_lengths_mm"][:3] == pytest.approx([24.0, 30.0, 36.0])


def test_tire_size_and_text_output():
    done = treadex("block-tiebar", "--tire-size", "205/55R16", "--element-mm", 2)
    assert done.returncode == 0, done.stderr
    assert "1985.17 mm" in done.stdout and "0.950" in done.stdout and "0.600" in done.stdout
    assert "row 0 enters first" in done.stdout


def test_a_tire_size_with_its_service_description():
    plain = json.loads(treadex("block-tiebar", "--tire-size", "205/55R16", "--element-mm", 2, "--json").stdout)
    done = treadex("block-tiebar", "--tire-size", "205/55R16 91V", "--element-mm", 2, "--json")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["circumference_mm"] == plain["circumference_mm"] == pytest.approx(1985.17, abs=0.01)


def test_an_image_is_named_by_its_file_and_keeps_its_circumference_options(tmp_path):
    report = json.loads(treadex(ribs_png(tmp_path), "--width-mm", 40, "--pitch-sequence", "SML",
                                "--circumference-mm", 150, "--json").stdout)
    assert report["source"] == "ribs.png" and report["name"] == "ribs"  # the file's name, not the folder's path
    assert report["pitch_count"] == 3 and report["pitch_lengths_mm"] == pytest.approx([40.0, 50.0, 60.0])


def test_depth_map_flag(tmp_path):
    height = np.ones((40, 40))
    height[:, 10:18] = 0.0
    height[10:20, 10:18] = 0.75
    path = tmp_path / "d.tif"
    import tifffile

    tifffile.imwrite(path, np.rint(height * 65535).astype(np.uint16))
    report = json.loads(treadex(path, "--width-mm", 20, "--depth-map", "--json").stdout)
    assert sorted(r["rib_height_ratio"] for r in report["regions"]) == [0.0, 0.75]


def test_list():
    done = treadex("--list")
    assert done.returncode == 0 and "summer-4rib" in done.stdout.split()


def _bomb(tmp_path):
    small = tmp_path / "small.png"
    iio.imwrite(small, np.zeros((8, 8), dtype=np.uint8))
    data = bytearray(small.read_bytes())
    data[16:24] = struct.pack(">II", 100_000, 100_000)
    data[29:33] = struct.pack(">I", zlib.crc32(bytes(data[12:29])))
    path = tmp_path / "bomb.png"
    path.write_bytes(bytes(data))
    return path


def _bad_sources(tmp_path):
    text = tmp_path / "notes.png"
    text.write_text("not an image")
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    corrupt = tmp_path / "corrupt.png"
    good = ribs_png(tmp_path).read_bytes()
    corrupt.write_bytes(good[:60])
    black = tmp_path / "black.png"
    iio.imwrite(black, np.zeros((20, 20), dtype=np.uint8))
    outside = tmp_path / "outside.json"
    outside.write_text(json.dumps([{"at_mm": [80.0, 5.0], "rib_height_ratio": 0.5}]))
    high = tmp_path / "high.json"
    high.write_text(json.dumps([{"at_mm": [12.0, 5.0], "rib_height_ratio": 1.5}]))
    word = tmp_path / "word.json"
    word.write_text(json.dumps([{"at_mm": [12.0, 5.0], "rib_height_ratio": "tall"}]))
    ribs = ribs_png(tmp_path)
    return {
        "not an image": ([text, "--width-mm", 10], "not an image"),
        "empty file": ([empty, "--width-mm", 10], "empty file"),
        "corrupt file": ([corrupt, "--width-mm", 10], "cannot"),
        "missing file": ([tmp_path / "none.png", "--width-mm", 10], "file not found"),
        "pixel limit": ([_bomb(tmp_path), "--width-mm", 10], "too large|above the limit"),
        "no contact": ([black, "--width-mm", 10], "no contacting area at all"),
        "element larger than image": ([ribs, "--width-mm", 12, "--element-mm", 15], "larger than the image"),
        "annotation outside": ([ribs, "--width-mm", 40, "--annotations", outside], "outside the image"),
        "ratio above 1": ([ribs, "--width-mm", 40, "--annotations", high], r"must lie in \[0, 1\]"),
        "ratio not a number": ([ribs, "--width-mm", 40, "--annotations", word], "expected a finite number"),
        "unknown pattern": (["nosuch"], "valid: .*summer-4rib"),
        "invalid tire size": (["slick", "--tire-size", "205/55"], "tire_size"),
        "bad pitch letter": (["slick", "--pitch-sequence", "SMX"], "unknown pitch letter"),
        "no scale": ([ribs], r"tread: give the physical size of image 'ribs' \(width, length or resolution\)"),
        "threshold out of range": ([ribs, "--width-mm", 40, "--threshold", 2], r"\[0, 1\]"),
        "negative width": ([ribs, "--width-mm", -4], r"must be > 0|must lie in \[10, 1000\] mm"),
        "unknown law": (["slick", "--rib-law", "magic"], "--rib-law: 'magic' is not one of paper, table, fe"),
        "pitch sequence without circumference": ([ribs, "--width-mm", 40, "--pitch-sequence", "SML"],
                                                 "--pitch-sequence: 'SML' needs --tire-size or --circumference-mm"),
        "directory": ([tmp_path, "--width-mm", 10], "SOURCE: file not found"),
        "no source": ([], "SOURCE"),
        "both circumferences": (["slick", "--tire-size", "205/55R16", "--circumference-mm", 9], "not allowed with"),
    }


BAD = [
    "not an image", "empty file", "corrupt file", "missing file", "pixel limit", "no contact",
    "element larger than image", "annotation outside", "ratio above 1", "ratio not a number",
    "unknown pattern", "invalid tire size", "bad pitch letter", "no scale", "threshold out of range",
    "negative width", "unknown law", "no source", "both circumferences", "pitch sequence without circumference",
    "directory",
]


@pytest.mark.parametrize("case", BAD)
def test_bad_input_exits_2_with_one_line(tmp_path, case):
    args, message = _bad_sources(tmp_path)[case]
    done = treadex(*args)
    assert done.returncode == 2, (case, done.stdout, done.stderr)
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "Traceback" not in done.stderr
    import re

    assert re.search(message, lines[0]), lines[0]
    assert done.stdout == ""
