"""`treadex footprint` and `treadex road`, run as real commands."""

import json
import math
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
SMALL_ROAD = ["--length-m", "0.3", "--width-mm", "170", "--element-mm", "1"]


def treadex(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "core", *map(str, args)], cwd=cwd or ROOT, capture_output=True, text=True, timeout=300
    )


def as_json(*args):
    done = treadex(*args, "--json")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


# ------------------------------------------------------------------ footprint


def test_footprint_json_keys_and_values():
    report = as_json("footprint", "--length-mm", 150, "--width-mm", 160, "--shoulder-ratio", 0.9,
                     "--profile", "parabolic", "--exponent", 2, "--lateral", "crowned", "--lateral-strength", 0.2,
                     "--cop-shift", 0.03, "--element-mm", 1)
    for key in ("contact_area_mm2", "cop_x_mm", "cop_y_mm", "g_mean", "g_max"):
        assert key in report
    assert report["cop_x_mm"] == pytest.approx(0.03 * 150, rel=0.01)
    assert abs(report["cop_y_mm"]) < 1e-9
    assert report["g_mean"] == pytest.approx(1.0, abs=1e-12)
    assert report["rows"] == 150 and report["cols"] == 160
    assert 0.9 * 150 * 160 < report["contact_area_mm2"] < 150 * 160


def test_footprint_ellipse_area_from_cli():
    report = as_json("footprint", "--length-mm", 150, "--width-mm", 160, "--shoulder-ratio", 0)
    assert report["contact_area_mm2"] == pytest.approx(math.pi / 4 * 150 * 160, rel=1e-4)


def test_footprint_defaults_are_the_designs():
    from core.design import FootprintDesign

    report = as_json("footprint")  # the design's 140 x 140 mm parabolic patch on 1 mm elements
    default = FootprintDesign()
    assert (report["rows"], report["cols"]) == (round(default.length * 1e3), round(default.width * 1e3))
    assert (report["rows"], report["cols"]) == (140, 140)
    assert report["parameters"]["profile"] == "parabolic" and report["model"] == "parametric"


def test_footprint_preview_and_csv(tmp_path):
    png, csv = tmp_path / "g.png", tmp_path / "g.csv"
    done = treadex("footprint", "--length-mm", 100, "--width-mm", 80, "--element-mm", 2, "--preview", png, "--out", csv)
    assert done.returncode == 0, done.stderr
    assert "contact area" in done.stdout
    image = iio.imread(png)
    assert image.ndim == 3 and image.shape[2] == 3 and image.shape[0] >= 300
    G = np.loadtxt(csv, delimiter=",")
    assert G.shape == (50, 40) and G.mean() == pytest.approx(1.0, abs=1e-9)


def test_footprint_from_measured_map(tmp_path):
    values = np.zeros((60, 40))
    values[10:50, 5:35] = 300.0
    path = tmp_path / "map.csv"
    np.savetxt(path, values, delimiter=",")
    report = as_json("footprint", "--map", path, "--length-mm", 120, "--width-mm", 80, "--element-mm", 2)
    assert report["model"] == "measured"
    assert report["parameters"]["file"] == "map.csv"  # the map's name, not where it was read from
    assert report["contact_area_mm2"] == pytest.approx(80 * 60)
    assert report["g_mean"] == pytest.approx(1.0)


# ------------------------------------------------------------------ road


@pytest.mark.parametrize("kind", ["smooth", "sine", "random", "aggregate"])
def test_road_json_keys(kind):
    report = as_json("road", "--kind", kind, *SMALL_ROAD)
    for key in ("mpd_mm", "etd_mm", "rms_mm", "length_m"):
        assert key in report
    assert report["length_m"] == pytest.approx(0.3)
    assert report["etd_mm"] == pytest.approx(0.2 + 0.8 * report["mpd_mm"])
    if kind in ("random", "aggregate"):
        assert report["mpd_mm"] == pytest.approx(0.8, rel=0.02)
    if kind == "smooth":
        assert report["mpd_mm"] == 0 and report["texture_load_n"] == 0


def test_road_kind_defaults_to_the_designs():
    report = as_json("road", *SMALL_ROAD)
    assert report["kind"] == "random" and report["seed"] == 1
    assert report["mpd_mm"] == pytest.approx(0.8, rel=0.02)


def test_road_seed_reproducible_through_files(tmp_path):
    a, b, c = tmp_path / "a.npy", tmp_path / "b.npy", tmp_path / "c.npy"
    for path, seed in ((a, 5), (b, 5), (c, 6)):
        assert treadex("road", "--kind", "random", *SMALL_ROAD, "--seed", seed, "--out", path).returncode == 0
    assert np.array_equal(np.load(a), np.load(b))
    assert not np.array_equal(np.load(a), np.load(c))


def test_road_file_round_trip(tmp_path):
    out = tmp_path / "chip.npy"
    first = as_json("road", "--kind", "aggregate", *SMALL_ROAD, "--mpd-mm", 1.1, "--out", out)
    again = as_json("road", "--kind", "file", "--file", out, "--file-dx-mm", 1, "--element-mm", 1)
    assert again["parameters"]["file"] == "chip.npy" and again["kind"] == "file"
    assert again["mpd_mm"] == pytest.approx(first["mpd_mm"], rel=1e-12)
    assert again["texture_load_n"] == pytest.approx(first["texture_load_n"], rel=1e-9)


def test_road_from_opencrg_file(tmp_path):
    import pyopencrg

    heights = np.random.default_rng(4).normal(0, 0.5e-3, (400, 180))
    path = tmp_path / "road.crg"
    pyopencrg.CrgRoad(heights, u_inc=1e-3, v=(np.arange(180) - 89.5) * 1e-3).save(str(path), fmt="LDFI")
    report = as_json("road", "--kind", "file", "--file", path, "--element-mm", 1)
    assert report["length_m"] == pytest.approx(0.4) and report["width_mm"] == pytest.approx(180)
    from core.road.texture import mean_profile_depth

    assert report["mpd_mm"] == pytest.approx(mean_profile_depth(heights, 1e-3) * 1e3, rel=1e-9)


def test_footprint_from_film_image(tmp_path):
    film = np.full((90, 80), 255, dtype=np.uint8)  # white film, darker where pressed
    film[15:75, 10:70] = 55
    path = tmp_path / "film.png"
    iio.imwrite(path, film)
    report = as_json("footprint", "--map", path, "--invert", "--threshold", 0.05,
                     "--length-mm", 180, "--width-mm", 160, "--element-mm", 2)
    assert report["contact_area_mm2"] == pytest.approx(120 * 120)
    assert report["g_max"] == pytest.approx(1.0)


def test_road_profile_is_extruded_with_warning(tmp_path):
    path = tmp_path / "laser.csv"
    x = np.arange(400) * 1.0
    # cell-centred samples: symmetric about each baseline centre, crests half a sample off
    np.savetxt(path, np.column_stack([x, 0.5 * np.cos(2 * np.pi * (x + 0.5) / 10)]), delimiter=",", header="x,z",
               comments="")
    done = treadex("road", "--kind", "file", "--file", path, "--element-mm", 1, "--json")
    assert done.returncode == 0, done.stderr
    assert done.stderr.startswith("treadex road: warning: 1-D profile extruded laterally")
    report = json.loads(done.stdout)
    assert report["warnings"] and report["width_mm"] == pytest.approx(200)
    assert report["mpd_mm"] == pytest.approx(0.5 * np.cos(np.pi * 0.1), rel=1e-9)


def test_road_load_uses_eq_8():
    report = as_json("road", "--kind", "random", *SMALL_ROAD, "--load", 4000)
    assert 0 < report["texture_share"] < 1
    area = report["patch_mm"][0] * report["patch_mm"][1] * 1e-6
    assert report["p_avg_kpa"] * 1e3 * area < 4000  # G·T part carries the rest of the load


# ------------------------------------------------------------------ bad input: exit 2, one line


def _bad_files(tmp_path):
    nan = tmp_path / "nan.csv"
    nan.write_text("1,2,3\n4,nan,6\n7,8,9\n")
    ragged = tmp_path / "ragged.csv"
    ragged.write_text("1,2,3\n4,5\n7,8,9\n")
    objects = tmp_path / "objects.npy"
    np.save(objects, np.array([None, {"a": 1}], dtype=object), allow_pickle=True)
    short = tmp_path / "short.npy"
    np.save(short, np.zeros((200, 200)))
    return nan, ragged, objects, short


BAD = [
    ("footprint", ["--length-mm", 0, "--width-mm", 160], "--length-mm: must lie in [10, 1000] mm, got 0 mm"),
    ("footprint", ["--length-mm", 150, "--width-mm", -1], "--width-mm: must lie in [10, 1000] mm, got -1 mm"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--element-mm", 0], "--element-mm: must be > 0"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--shoulder-ratio", 3],
     "--shoulder-ratio: must lie in [0, 2], got 3"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--shape-exponent", 0.2],
     "--shape-exponent: must lie in [1, 50], got 0.2"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--profile", "power", "--exponent", 0],
     "--exponent: must lie in [0.1, 50], got 0"),
    ("footprint", ["--profile", "oval"], "--profile: 'oval' is not one of uniform, parabolic, power, half-sine"),
    ("footprint", ["--kind", "measured"], "--kind measured: needs --map FILE"),
    ("footprint", ["--kind", "parametric", "--map", "{nan}"],
     "--map: a pressure map is read only with --kind measured"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--exponent", 3], "used only by --profile power"),
    ("footprint", ["--length-mm", 10, "--width-mm", 160, "--element-mm", 12], "shorter than one element"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--cop-shift", 0.3], "cop_shift"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--map", "{nan}"], "must be finite"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--map", "{ragged}"], "not a numeric grid"),
    ("footprint", ["--length-mm", 150, "--width-mm", 160, "--map", "{missing}"], "missing.csv: file not found"),
    ("road", ["--kind", "random", "--element-mm", -1], "--element-mm: must be > 0"),
    ("road", ["--kind", "file", "--file", "{missing}"], "missing.csv: file not found"),
    ("road", ["--kind", "file", "--file", "{nan}", "--file-dx-mm", 1], "must be finite"),
    ("road", ["--kind", "file", "--file", "{ragged}", "--file-dx-mm", 1], "not a numeric grid"),
    ("road", ["--kind", "file", "--file", "{objects}", "--file-dx-mm", 1], "holds Python objects"),
    ("road", ["--kind", "file", "--file", "{short}", "--file-dx-mm", 1, "--length-m", 1],
     "shorter than the 1 m needed"),
    ("road", ["--kind", "random", "--length-m", 0.12], "shorter than the 0.15 m needed"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--stiffness", -1],
     "--stiffness: must lie in [0, 1e+06] N/mm³, got -1 N/mm³"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--reference-percentile", 120],
     "--reference-percentile: must lie in [0, 100] %, got 120 %"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--reference-percentile", -5],
     "--reference-percentile: must lie in [0, 100] %, got -5 %"),
    ("road", ["--kind", "sine", *SMALL_ROAD, "--amplitude-mm", -1],
     "--amplitude-mm: must lie in [0, 100] mm, got -1 mm"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--file", "{nan}"],
     "--file is read only with --kind file (got --kind random)"),
    ("road", ["--file", "{nan}"], "--file is read only with --kind file (got --kind random)"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--seed", -1], "--seed: must lie in [0, 9.0072e+15], got -1"),
    ("road", ["--kind", "aggregate", *SMALL_ROAD, "--coverage", 1.5], "--coverage: must lie in (0, 0.99], got 1.5"),
    ("road", ["--kind", "file"], "file: --kind file needs --file F"),
    ("road", ["--kind", "random", *SMALL_ROAD, "--mpd-mm", 3, "--stiffness", 5, "--reference-percentile", 5,
              "--load", 100], "lower the bedding stiffness"),
]


@pytest.mark.parametrize("command, args, message", BAD, ids=[f"{c}-{m[:30]}" for c, _, m in BAD])
def test_bad_input_exits_2_with_one_line(tmp_path, command, args, message):
    nan, ragged, objects, short = _bad_files(tmp_path)
    names = dict(nan=nan, ragged=ragged, objects=objects, short=short, missing=tmp_path / "missing.csv")
    args = [str(a).format(**names) for a in args]
    done = treadex(command, *args)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(f"treadex {command}: error:")
    assert message in lines[0]
    assert "Traceback" not in done.stderr and done.stdout == ""
