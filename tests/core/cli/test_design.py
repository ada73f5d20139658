"""One design from the command line: ``treadex design``, ``--project`` with overrides, bad project files, shared
parts."""

import base64
import json
import subprocess
import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
import xarray as xr

from core.cli import build_parser, main
from core.cli._design_args import design_from_args, footprint_from_args, road_from_args, tread_from_args
from core.design import Design, EmbeddedFile, FootprintDesign, RoadDesign, TreadDesign
from core.units import KMH, MILLIMETRE, MPH, POUND_FORCE

DATA = Path(__file__).resolve().parents[1] / "data"
FAST = ["--element-mm", "2", "--revolutions", "0.5"]


def treadex(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "core", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def parse(*argv):
    return build_parser().parse_args([str(a) for a in argv])


def histories(path):
    with xr.open_dataset(path, engine="h5netcdf") as data:
        return {name: data[name].values.copy() for name in data.data_vars} | {"time": data["time"].values.copy()}


def assert_identical(a, b):
    assert sorted(a) == sorted(b)
    for name in a:
        assert a[name].dtype == b[name].dtype and np.array_equal(a[name], b[name]), name  # bit for bit


def _files(folder):
    """A tread image, a measured footprint map and a road height file."""
    image = np.full((60, 160), 255, dtype=np.uint8)
    image[:, 50:58] = 0
    image[:, 102:110] = 0
    image[20:30, 10:40] = 0
    iio.imwrite(folder / "scan.png", image)
    pressure = np.zeros((70, 70))
    pressure[5:65, 5:65] = 1.0 + np.linspace(0, 1, 60)[:, None]
    np.savetxt(folder / "film.csv", pressure, delimiter=",")
    np.save(folder / "road.npy", np.random.default_rng(3).normal(0, 0.3, (1500, 160)))
    return folder


LIBRARY = ["roll", "block-tiebar", *FAST, "--load-lbf", "900", "--speed-mph", "50", "--units", "us",
           "--road-kind", "aggregate", "--road-mpd-mm", "1.1", "--road-seed", "4", "--probe", "30,40",
           "--patch-length-mm", "120", "--patch-cop-shift", "0.02", "--stiffness", "0.4", "--fmax", "1500"]
FILES = ["roll", "scan.png", "--width-mm", "160", "--tire-size", "205/55R16 91V", "--element-mm", "2",
         "--distance-m", "1.2", "--load-n", "3500", "--speed-kmh", "60", "--patch-map", "film.csv",
         "--patch-length-mm", "140", "--patch-width-mm", "140", "--road-kind", "file", "--road-file", "road.npy",
         "--road-file-dx-mm", "1", "--tread-modulus-mpa", "5", "--tread-depth-mm", "8"]


@pytest.mark.parametrize("options", [LIBRARY, FILES], ids=["library", "files"])
def test_a_written_design_rolls_to_the_same_histories_bit_for_bit(tmp_path, options):
    _files(tmp_path)
    wrote = treadex("design", *options[1:], "--out", "d.treadex.json", cwd=tmp_path)
    assert wrote.returncode == 0, wrote.stderr
    key = wrote.stdout.split("design key ")[1].split()[0]
    direct = treadex(*options, "--out", "direct.nc", "--json", cwd=tmp_path)
    assert direct.returncode == 0, direct.stderr
    # from another folder: the project holds its input files
    other = tmp_path / "elsewhere"
    other.mkdir()
    again = treadex("roll", "--project", tmp_path / "d.treadex.json", "--out", "project.nc", "--json", cwd=other)
    assert again.returncode == 0, again.stderr
    assert json.loads(direct.stdout)["design_key"] == json.loads(again.stdout)["design_key"] == key
    assert_identical(histories(tmp_path / "direct.nc"), histories(other / "project.nc"))
    assert json.loads(direct.stdout)["warnings"] == json.loads(again.stdout)["warnings"]


def test_the_options_override_the_project(tmp_path):
    base = ["summer-4rib", "--element-mm", "2", "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "sine"]
    assert main(["design", *base, "--revolutions", "0.5", "--out", str(tmp_path / "d.treadex.json")]) == 0
    project = design_from_args(parse("roll", "--project", tmp_path / "d.treadex.json", "--speed-mph", "60",
                                     "--road-amplitude-mm", "0.3", "--distance-m", "1.5", "--units", "us"))
    # the same design stated directly (--speed-mph in place of the project's km/h)
    direct = design_from_args(parse("roll", "summer-4rib", "--element-mm", "2", "--load-n", "4000", "--speed-mph",
                                    "60", "--road-kind", "sine", "--road-amplitude-mm", "0.3", "--distance-m",
                                    "1.5", "--units", "us"))
    assert project == direct and project.key == direct.key
    assert project.operating.speed == 60 * MPH and project.road.amplitude == 0.3 * MILLIMETRE
    assert project.operating.revolutions is None and project.operating.distance == 1.5  # one run length
    assert project.road.kind == "sine" and project.tread.element_size == 2 * MILLIMETRE  # kept from the project
    assert project.units == "US"


def test_design_prints_its_key_and_json(tmp_path, capsys):
    out = tmp_path / "d.treadex.json"
    assert main(["design", "slick", "--load-n", "3000", "--speed-kmh", "50", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    design = Design.load(out)
    assert report == {"out": str(out), "design_key": design.key, "tread": "slick"}
    assert design.operating.load == 3000 and design.operating.speed == 50 * KMH
    assert design.footprint == FootprintDesign()  # every option left out is the design's default
    assert main(["design", "--project", str(out), "--load-lbf", "700", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert text == f"wrote {out}\ndesign key {Design.load(out).key}\n"
    assert Design.load(out).operating.load == 700 * POUND_FORCE


def test_roll_json_reports_the_key_the_lines_and_a_flat_spectrum(capsys):
    assert main(["roll", "slick", *FAST, "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth",
                 "--fmax", "1500", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    design = design_from_args(parse("roll", "slick", *FAST, "--load-n", "4000", "--speed-kmh", "80",
                                    "--road-kind", "smooth", "--fmax", "1500"))
    assert out["design_key"] == design.key
    assert out["dominant_frequency_hz"] is None
    assert out["dominant_reason"] == "the leading zone's force is constant over the run: its spectrum is flat"
    # a slick has no pitch tone: the same flat spectrum, the same reason
    assert out["pitch_tone_frequency_hz"] is None and out["pitch_tone_reason"] == out["dominant_reason"]
    assert out["pitch_tone_amplitude"] < 1e-9 * 4000
    assert out["warnings"] == []
    assert main(["roll", "slick", *FAST, "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth",
                 "--fmax", "1500"]) == 0
    text = capsys.readouterr().out
    assert "no dominant line: the leading zone's force is constant over the run: its spectrum is flat" in text
    assert "dominant leading-edge line" not in text
    assert f"design key {design.key}" in text


def test_roll_json_names_the_dominant_line_and_the_pitch_tone(capsys):
    assert main(["roll", "summer-4rib", *FAST, "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["dominant_reason"] is None and out["pitch_tone_reason"] is None
    assert out["dominant_frequency_hz"] == pytest.approx(out["pitch_frequency_hz"], rel=0.02)
    assert out["pitch_tone_frequency_hz"] == out["dominant_frequency_hz"]  # the pitch line dominates a smooth road
    assert out["pitch_tone_amplitude"] == pytest.approx(out["dominant_amplitude"], rel=1e-12)
    assert out["dominant_amplitude"] > 1.0  # N


@pytest.mark.parametrize("name, rtol", [("sine", 0.0), ("upload", 1e-12)])
def test_a_v1_project_rolls_to_the_histories_the_app_recorded(tmp_path, capsys, name, rtol):
    # the sine-road project reproduces the app's histories bit for bit; the uploaded image's to round-off
    assert main(["roll", "--project", str(DATA / f"v1-{name}.treadex.json"), "--out", str(tmp_path / "h.nc")]) == 0
    capsys.readouterr()
    recorded = np.load(DATA / f"v1-{name}.histories.npz")
    with xr.open_dataset(tmp_path / "h.nc", engine="h5netcdf") as data:
        got = {"time": data["time"].values, "p_avg": data["p_avg"].values}
        got |= {key: data["zone_force"].sel(zone=key[5:]).values for key in recorded.files if key.startswith("zone_")}
    assert len(got) > 6
    for key, values in got.items():
        expected = recorded[key]
        if rtol == 0.0:
            assert np.array_equal(values, expected), key
        else:
            np.testing.assert_allclose(values, expected, rtol=rtol, atol=rtol * np.abs(expected).max(), err_msg=key)


def test_a_tire_size_with_its_service_description_is_accepted(tmp_path, capsys):
    run = ["--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth"]
    plain = design_from_args(parse("roll", "summer-4rib", "--tire-size", "205/55R16", *run))
    service = design_from_args(parse("roll", "summer-4rib", "--tire-size", "205/55R16 91V", *run))
    assert service.tread.tire_size == "205/55R16 91V" and service.tread.band == "tire_size"
    text = json.loads(plain.to_json())
    text["tread"]["tire_size"] = "205/55R16 91V"
    path = tmp_path / "service.treadex.json"
    path.write_text(json.dumps(text), encoding="utf-8")
    assert main(["roll", "--project", str(path), *FAST, "--json"]) == 0
    a = json.loads(capsys.readouterr().out)
    assert main(["roll", "summer-4rib", *FAST, "--tire-size", "205/55R16", *run, "--json"]) == 0
    b = json.loads(capsys.readouterr().out)
    assert a["rotation_frequency_hz"] == b["rotation_frequency_hz"] and a["design_key"] != b["design_key"]


def _good():
    return json.loads(Design().replace("tread.element_size", 2e-3).to_json())


def _with_road_file():
    road = EmbeddedFile("road.npy", b"\x93NUMPY" + bytes(200))
    return json.loads(Design().replace({"road.kind": "file", "road.file": road, "road.file_spacing": 1e-3}).to_json())


def _damaged():
    data = _with_road_file()
    raw = bytearray(base64.b64decode(data["road"]["file"]["base64"]))
    raw[-1] ^= 1
    data["road"]["file"]["base64"] = base64.b64encode(bytes(raw)).decode("ascii")  # valid base64, wrong SHA-256
    return data


def _edit(section, **values):
    data = _good()
    data[section] = dict(data.get(section, {}), **values)  # a section at its defaults is left out
    return data


BAD_PROJECTS = {
    "deeply nested JSON": ("[" * 100_000 + "]" * 100_000, "nested more than 12 levels deep"),
    "nested annotations": (dict(_good(), tread=dict(_good().get("tread", {}),
                                                    annotations=json.loads("[" * 20 + "]" * 20))),
                           "nested more than 12 levels deep"),
    "an unknown section": (dict(_good(), colour={}), "unknown section 'colour'"),
    "an unknown setting": (_edit("road", colour=1), "road: unknown setting 'colour'"),
    "a load as a string": (_edit("operating", load="4000"), "operating.load: expected a number, got '4000'"),
    "a load as a list": (_edit("operating", load=[4000]), "operating.load: expected a number, got [4000]"),
    "a negative load": (_edit("operating", load=-1), "operating.load: must lie in [1, 1e+06] N, got -1.0 N"),
    "two run lengths": (_edit("operating", distance=3.0), "give exactly one run length"),
    "a wrong version": (dict(_good(), version=3), "unsupported project version 3 (this treadex reads 1..2)"),
    "a version as text": (dict(_good(), version="2"), "unsupported project version '2'"),
    "another format": ({"format": "x"}, "not a treadex project (format 'x'"),
    "a damaged embedded file": (_damaged(), "road.file: content does not match its sha256 (file damaged)"),
    "corrupt base64": (dict(_with_road_file(), road=dict(_with_road_file()["road"], file={
        "filename": "road.npy", "base64": "!!!"})), "road.file: base64 content is corrupt"),
    "a bad tire size": (_edit("tread", tire_size="205/55"), "expected an ISO metric size like '205/55R16'"),
    "not UTF-8": (b"\xff\xfe{\x00", "not UTF-8 text"),
    "empty": (b"", "not a valid JSON project file"),
    "a missing file": (None, "--project: file not found"),
    "a directory": ("directory", "is a directory, not a .treadex.json file"),
}


@pytest.mark.parametrize("command", ["roll", "report", "design"])
@pytest.mark.parametrize("case", sorted(BAD_PROJECTS))
def test_a_bad_project_file_is_one_line_and_status_2(tmp_path, capsys, command, case):
    content, message = BAD_PROJECTS[case]
    path = tmp_path / "bad.treadex.json"
    if content == "directory":
        path.mkdir()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    elif isinstance(content, str):
        path.write_text(content, encoding="utf-8")
    elif content is not None:
        path.write_text(json.dumps(content), encoding="utf-8")
    extra = {"roll": [], "report": ["--out", str(tmp_path / "r.html")], "design": ["--out", str(tmp_path / "d.json")]}
    assert main([command, "--project", str(path), *extra[command]]) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and captured.out == ""
    assert lines[0].startswith(f"treadex {command}: error: ")
    assert message in lines[0]
    assert str(path) in lines[0]  # the message names the file
    assert not (tmp_path / "r.html").exists() and not (tmp_path / "d.json").exists()


def test_a_bad_project_fails_cleanly_in_a_real_process(tmp_path):
    path = tmp_path / "deep.treadex.json"
    path.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    done = treadex("report", "--project", path, "--out", tmp_path / "r.html")
    assert done.returncode == 2 and "Traceback" not in done.stderr and done.stdout == ""
    assert done.stderr.strip() == (f"treadex report: error: {path}: nested more than 12 levels deep: "
                                   "not a JSON project file")


# ------------------------------------------------------------------ one part, one meaning


def test_the_tread_options_mean_the_same_in_tread_and_roll():
    options = ["--element-mm", "2", "--pitch-sequence", "SMLLMS", "--circumference-mm", "180", "--rib-law", "table",
               "--it-threshold", "0.4", "--cleanup-mm2", "0.5"]
    alone = tread_from_args(parse("tread", "summer-4rib", *options))
    rolled = design_from_args(parse("roll", "summer-4rib", *options, "--load-n", "1", "--speed-kmh", "1")).tread
    assert alone == rolled == TreadDesign(pattern="summer-4rib", element_size=2e-3, pitch_sequence="SMLLMS",
                                          circumference=0.18, band="circumference", tire_size=None,
                                          rib_factor_law="table", it_threshold=0.4, cleanup_area=0.5e-6)


def test_the_footprint_options_mean_the_same_in_footprint_and_roll(tmp_path):
    _files(tmp_path)
    stems = ["--length-mm", "120", "--width-mm", "130", "--shoulder-ratio", "0.8", "--profile", "power",
             "--exponent", "4", "--lateral", "saddle", "--lateral-strength", "0.3", "--cop-shift", "0.02"]
    alone = footprint_from_args(parse("footprint", *stems))
    prefixed = [f"--patch-{a[2:]}" if a.startswith("--") else a for a in stems]
    rolled = design_from_args(parse("roll", "slick", *prefixed, "--load-n", "1", "--speed-kmh", "1")).footprint
    assert alone == rolled == FootprintDesign(length=0.12, width=0.13, shoulder_ratio=0.8, profile="power",
                                              exponent=4.0, lateral="saddle", lateral_strength=0.3, cop_shift=0.02)
    measured = footprint_from_args(parse("footprint", "--map", tmp_path / "film.csv", "--invert", "--threshold", "0.1"))
    assert measured.kind == "measured" and measured.map.filename == "film.csv" and measured.map_invert
    assert measured.map.data == (tmp_path / "film.csv").read_bytes() and measured.map_threshold == 0.1


def test_the_road_options_mean_the_same_in_road_and_roll(tmp_path):
    _files(tmp_path)
    stems = ["--kind", "random", "--mpd-mm", "1.2", "--seed", "7", "--hurst", "0.6", "--rolloff-mm", "15"]
    alone = road_from_args(parse("road", *stems, "--stiffness", "0.5", "--reference-percentile", "60"))
    prefixed = [f"--road-{a[2:]}" if a.startswith("--") else a for a in stems]
    rolled = design_from_args(parse("roll", "slick", *prefixed, "--stiffness", "0.5", "--reference-percentile", "60",
                                    "--load-n", "1", "--speed-kmh", "1")).road
    assert alone == rolled == RoadDesign(kind="random", mpd=1.2e-3, seed=7, hurst=0.6, rolloff=15e-3, stiffness=0.5e9,
                                         reference_percentile=60.0)
    from_file = road_from_args(parse("road", "--kind", "file", "--file", tmp_path / "road.npy", "--file-dx-mm", "1"))
    assert from_file.file.filename == "road.npy" and from_file.file_spacing == 1e-3


def test_help_states_the_designs_defaults(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "250")  # one help text to a line
    with pytest.raises(SystemExit):
        main(["roll", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "(default: the design's 140 mm)" in text  # the patch length and width
    assert "--road-kind smooth|sine|random|aggregate|file" in text and "(default: the design's random)" in text
    assert "none: the paper's 2.5 kHz" in text and "(default: the design's none)" in text  # --fmax
    assert "(default: the design's 75 %)" in text
    assert "--set PATH=VALUE" in text
    with pytest.raises(SystemExit):
        main(["footprint", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "--profile uniform|parabolic|power|half-sine|trapezoid" in text
    assert "Longitudinal family of G (default: the design's parabolic)" in text


# ------------------------------------------------------------------ what a command line must say


@pytest.mark.parametrize(
    "args, message",
    [
        (["roll", "summer-4rib", "--speed-kmh", "80"], "load: give --load-n or --load-lbf (or --project)"),
        (["roll", "summer-4rib", "--load-n", "4000"], "speed: give --speed-kmh or --speed-mph (or --project)"),
        (["roll", "--load-n", "4000", "--speed-kmh", "80"],
         "SOURCE: give an image path or a library pattern name, or --tread tread.npz (or --project)"),
        (["design", "--load-n", "4000", "--speed-kmh", "80", "--out", "d.json"], "SOURCE: give an image path"),
        (["roll", "slick", "--tread", "t.npz", "--load-n", "1", "--speed-kmh", "1"],
         "--tread: give either SOURCE ('slick') or --tread, not both"),
        (["roll", "slick", "--start-row", "-1", "--load-n", "1", "--speed-kmh", "1"],
         "--start-row: must be >= 0, got -1"),
        (["roll", "slick", "--probe=-1,3", "--load-n", "1", "--speed-kmh", "1"], "--probe: -1,3 must name"),
        (["roll", "slick", "--road-seed", "-2", "--load-n", "1", "--speed-kmh", "1"], "--road-seed: must lie in [0, "),
        (["roll", "slick", "--reference-percentile", "101", "--load-n", "1", "--speed-kmh", "1"],
         "--reference-percentile: must lie in [0, 100] %, got 101 %"),
        (["roll", "slick", "--stiffness", "-3", "--load-n", "1", "--speed-kmh", "1"],
         "--stiffness: must lie in [0, 1e+06] N/mm³, got -3 N/mm³"),
        (["roll", "slick", "--road-coverage", "1", "--load-n", "1", "--speed-kmh", "1"],
         "--road-coverage: must lie in (0, 0.99], got 1"),
        (["roll", "slick", "--patch-kind", "measured", "--load-n", "1", "--speed-kmh", "1"],
         "--patch-kind measured: needs --patch-map FILE"),
        (["roll", "slick", "--patch-exponent", "3", "--load-n", "1", "--speed-kmh", "1"],
         "exponent: 3 is used only by --patch-profile power (got --patch-profile parabolic)"),
        (["roll", "slick", "--road-file", "road.npy", "--load-n", "1", "--speed-kmh", "1"],
         "file: --road-file is read only with --road-kind file (got --road-kind random)"),
        (["roll", "slick", "--road-kind", "file", "--load-n", "1", "--speed-kmh", "1"],
         "file: --road-kind file needs --road-file F"),
        (["roll", "slick", "--patch-map", "none.csv", "--load-n", "1", "--speed-kmh", "1"],
         "--patch-map: none.csv: file not found"),
        (["roll", "slick", "--road-kind", "fog", "--load-n", "1", "--speed-kmh", "1"],
         "--road-kind: 'fog' is not one of smooth, sine, random, aggregate, file"),
        (["roll", "scan.png", "--width-mm", "160", "--pitch-sequence", "SML", "--load-n", "1", "--speed-kmh", "1"],
         "--pitch-sequence: 'SML' needs --tire-size or --circumference-mm"),
        (["roll", "--tread", "saved.npz", "--element-mm", "1", "--load-n", "1", "--speed-kmh", "1"],
         "tread: a saved pattern keeps its own T, IT and grid; element_size cannot be changed"),
    ],
)
def test_a_bad_command_line_is_one_line_and_status_2(tmp_path, monkeypatch, capsys, args, message):
    _files(tmp_path)
    from core.tread.pattern import TreadPattern

    TreadPattern(np.ones((400, 80)), np.ones((400, 80)), 2e-3, 2e-3, name="flat").to_npz(tmp_path / "saved.npz")
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and captured.out == ""
    assert lines[0] == f"treadex {args[0]}: error: {message}" or lines[0].startswith(
        f"treadex {args[0]}: error: {message}"), lines[0]


def test_report_from_options_and_from_a_project(tmp_path):
    from dashboard.offline import external_tags, remaining_cdn_links

    options = ["slick", "--element-mm", "2", "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth",
               "--fmax", "1500", "--revolutions", "0.5"]
    done = treadex("report", *options, "--out", tmp_path / "a.html", "--title", "<i>slick</i>")
    assert done.returncode == 0, done.stderr
    design = design_from_args(parse("roll", *options))
    lines = done.stdout.splitlines()
    assert lines[0].startswith(f"wrote {tmp_path / 'a.html'} (") and lines[0].endswith(" MB, self-contained)")
    assert lines[1].startswith("no dominant line: the leading zone's force is constant over the run")
    assert lines[2] == f"design key {design.key}"
    page = (tmp_path / "a.html").read_text(encoding="utf-8")
    assert remaining_cdn_links(page) == [] and external_tags(page) == []
    assert "<title>&lt;i&gt;slick&lt;/i&gt;</title>" in page
    design.save(tmp_path / "d.treadex.json")
    again = treadex("report", "--project", tmp_path / "d.treadex.json", "--out", tmp_path / "b.html")
    assert again.returncode == 0, again.stderr
    assert again.stdout.splitlines()[1:] == lines[1:]  # the same design says the same things


def test_report_compare_with_a_baseline_project(tmp_path):
    base = Design().replace({"tread.element_size": 2e-3, "road.kind": "smooth", "analysis.upper_frequency": 1500.0})
    base.save(tmp_path / "a.treadex.json")
    base.replace("operating.load", 5000.0).save(tmp_path / "b.treadex.json")
    done = treadex("report", "--project", tmp_path / "b.treadex.json", "--compare-with", tmp_path / "a.treadex.json",
                   "--out", tmp_path / "ab.html")
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "ab.html").read_text(encoding="utf-8")
    assert "Compared with" in page and "operating.load" in page and base.key in page
    missing = treadex("report", "--project", tmp_path / "b.treadex.json", "--compare-with", tmp_path / "none.json",
                      "--out", tmp_path / "x.html")
    assert missing.returncode == 2
    assert missing.stderr.strip() == f"treadex report: error: --compare-with: file not found: {tmp_path / 'none.json'}"
    assert not (tmp_path / "x.html").exists()


def test_a_project_needs_no_load_speed_or_source(tmp_path, capsys):
    path = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": 0.5}).save(tmp_path / "d.json")
    assert main(["roll", "--project", str(path), "--fmax", "1500", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["load"] == 4000.0 and out["speed_m_s"] == pytest.approx(80 * KMH, rel=1e-15)
    assert out["pattern"] == "summer-4rib" and out["units"] == "si"
