"""The design: construction checks, the project format (v2, and v1 as the app wrote it), keys and dotted replacement."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from core import Design, simulate
from core.design import (
    AnalysisDesign,
    EmbeddedFile,
    FootprintDesign,
    OperatingDesign,
    RoadDesign,
    TreadDesign,
)
from core.embedded import safe_filename
from core.errors import TreadexError
from core.mechanics.section import TreadSection
from core.rolling.run import TreadCompound
from core.units import KMH

DATA = Path(__file__).parent / "data"


def test_defaults_are_the_designs_own():
    d = Design()
    assert d.tread.pattern == "summer-4rib" and d.tread.element_size == 1e-3
    assert (d.footprint.length, d.footprint.width) == (0.14, 0.14)
    assert d.operating.load == 4000.0 and d.operating.speed == 80 * KMH and d.operating.revolutions == 1.0
    assert d.road.kind == "random" and d.road.seed == 1 and d.road.stiffness is None
    assert d.units == "SI"


def test_json_round_trip_is_exact_and_keeps_the_key(tmp_path):
    d = Design().replace({
        "road.seed": 7, "operating.speed": 31.3, "analysis.probes": [[3, 4], (5, 6)],
        "tread.annotations": [{"at_mm": [15, 14], "rib_height_ratio": 0.4}], "mechanics.section.rib_ratio": 0.25,
        "compound.modulus": 4.1e6, "units": "US",
    })
    again = Design.from_json(d.to_json())
    assert again == d and again.key == d.key
    assert again.analysis.probes == ((3, 4), (5, 6))
    assert again.tread.annotations[0].at == (0.015, 0.014)
    path = d.save(tmp_path / "d.treadex.json")
    assert Design.load(path) == d
    body = json.loads(path.read_text())
    assert body["format"] == "treadex-project" and body["version"] == 2
    assert body["tread"]["annotations"][0]["at_m"] == [0.015, 0.014]  # SI in the file


def test_key_follows_what_determines_the_result():
    base = Design()
    keys = {base.key}
    for path, value in (("road.seed", 2), ("operating.load", 4001.0), ("tread.element_size", 2e-3),
                        ("footprint.cop_shift", 0.01), ("compound.depth", 8e-3), ("analysis.lateral_bands", 4)):
        changed = base.replace(path, value)
        assert changed.key not in keys, path
        keys.add(changed.key)
    assert base.replace("units", "US").key == base.key  # presentation only
    assert Design().key == base.key  # reproducible


def test_key_covers_the_bytes_of_embedded_files():
    a = TreadDesign.from_image("t.png", b"\x89PNG one", width=0.1)
    b = TreadDesign.from_image("t.png", b"\x89PNG two", width=0.1)
    assert Design(tread=a).key != Design(tread=b).key
    assert a.image.sha256 != b.image.sha256


def test_replace_applies_all_changes_at_once():
    csv = EmbeddedFile("g.csv", b"1,1\n1,1\n")
    d = Design().replace({"footprint.kind": "measured", "footprint.map": csv})  # neither alone is valid
    assert d.footprint.kind == "measured" and d.footprint.map is csv
    with pytest.raises(TreadexError, match="measured kind needs a pressure map"):
        Design().replace("footprint.kind", "measured")


@pytest.mark.parametrize("path, value, message", [
    ("road.seed", -1, r"road.seed: must lie in \[0, 9.0072e\+15\], got -1$"),
    ("road.seed", 2.5, r"road.seed: expected an integer, got 2.5"),
    ("operating.load", "heavy", r"operating.load: expected a number, got 'heavy'"),
    ("operating.load", [1, 2], r"operating.load: expected a number, got \[1, 2\]"),
    ("operating.speed", 0, r"operating.speed: must lie in \[0.0277778, 138.889\] m/s, got 0.0 m/s"),
    ("operating.speed", float("nan"), r"operating.speed: must be finite"),
    ("road.kind", "gravel", r"road.kind: 'gravel' is not one of smooth, sine, random, aggregate, file"),
    ("road.colour", 1, r"road.colour: unknown setting; valid: kind, mpd"),
    ("roads.seed", 1, r"roads: unknown section; valid: tread, footprint"),
    ("tread.pattern", "no-such", r"tread.pattern: unknown library pattern 'no-such'"),
    ("tread.tire_size", "205/55", r"tire_size: expected an ISO metric size"),
    ("analysis.probes", [[1]], r"analysis.probes\[0\]: expected \[row, column\]"),
    ("analysis.ribs", 1, r"analysis.ribs: expected true or false, got 1"),
    ("mechanics.section.rib_ratio", 1.0, r"mechanics.section.rib_ratio: must lie in \[0, 1\)"),
    ("compound.modulus", -3.0, r"compound.modulus: must lie in \[1000, 1e\+12\] Pa, got -3.0 Pa"),
    ("units", "metric", r"units: expected 'SI' or 'US'"),
])
def test_bad_values_give_one_line_naming_path_and_value(path, value, message):
    with pytest.raises(TreadexError, match=message) as caught:
        Design().replace(path, value)
    assert "\n" not in str(caught.value)


def test_tread_needs_exactly_one_source():
    with pytest.raises(TreadexError, match="give one source"):
        TreadDesign(pattern=None)
    with pytest.raises(TreadexError, match="pattern and image"):
        TreadDesign(image=EmbeddedFile("a.png", b"x"))


def test_run_length_is_one_of_three():
    assert OperatingDesign(revolutions=None, distance=5.0).run_length == {"distance": 5.0}
    with pytest.raises(TreadexError, match="exactly one run length"):
        OperatingDesign(distance=5.0)


def test_library_values_fill_unset_tread_fields():
    t = TreadDesign(pattern="variable-pitch")
    assert t.width is None
    r = t.resolved()
    assert r.width == pytest.approx(0.16) and r.length == pytest.approx(0.09)
    assert r.band == "tire_size" and r.tire_size == "205/55R16" and len(r.pitch_sequence) == 66
    assert r.image_pitches == pytest.approx((0.024, 0.030, 0.036))
    # an explicit value wins, and a scale given replaces the library's scale
    own = dataclasses.replace(t, resolution=4000.0).resolved()
    assert own.width is None and own.length is None and own.resolution == 4000.0
    assert dataclasses.replace(t, circumference=1.9).resolved().tire_size is None


def test_an_image_needs_its_physical_size():
    t = TreadDesign.from_image("scan.png", b"data")
    with pytest.raises(TreadexError, match=r"physical size of image 'scan'"):
        t.resolved()


def test_embedded_file_checks_its_sha256():
    record = EmbeddedFile("a.csv", b"1,2").to_dict()
    assert EmbeddedFile.from_dict(record, "f") == EmbeddedFile("a.csv", b"1,2")
    with pytest.raises(TreadexError, match="does not match its sha256"):
        EmbeddedFile.from_dict(dict(record, sha256="0" * 64), "f")
    with pytest.raises(TreadexError, match="base64 content is corrupt"):
        EmbeddedFile.from_dict(dict(record, base64="*not base64*"), "f")
    unchecked = {k: v for k, v in record.items() if k != "sha256"}
    with pytest.raises(TreadexError, match="f: no sha256 given"):
        EmbeddedFile.from_dict(unchecked, "f")


@pytest.mark.parametrize("name, safe", [("../../etc/passwd", "passwd"), ("..", "upload"), ("a b.png", "a_b.png"),
                                        ("C:\\x\\y.png", "y.png"), ("<img src=x onerror=alert(1)>.png",
                                                                    "_img_src_x_onerror_alert_1_.png")])
def test_materialised_files_have_safe_names(name, safe):
    assert safe_filename(name) == safe
    with EmbeddedFile(name, b"abc").materialised() as path:
        assert path.name == safe and path.read_bytes() == b"abc"


# ---------------------------------------------------------------------------- project files that fail
def _text(value):
    return json.dumps(value)


def _project(**sections):
    return {"format": "treadex-project", "version": 2, **sections}


@pytest.mark.parametrize("text, message", [
    ("{", "not a valid JSON project file"),
    ("[" * 100_000 + "]" * 100_000, "nested more than 12 levels deep"),
    (_text({"format": "treadex-project", "version": 2, "road": {"a": [[[[[[[[[[[[[1]]]]]]]]]]]]]}}),
     "nested more than"),
    (_text({"format": "other"}), "not a treadex project"),
    (_text([1, 2]), "not a treadex project"),
    (_text({"format": "treadex-project", "version": 3}), "unsupported project version 3"),
    (_text({"format": "treadex-project", "version": "2"}), "unsupported project version '2'"),
    (_text(_project(wheels={})), "unknown section 'wheels'"),
    (_text(_project(operating={"load": "4000"})), r"project: operating.load: expected a number, got '4000'"),
    (_text(_project(operating={"load": [4000]})), r"project: operating.load: expected a number, got \[4000\]"),
    (_text(_project(operating={"load": None})), r"operating.load: must be given"),
    (_text(_project(operating=[1])), r"project: operating: expected an object of settings"),
    (_text(_project(compound={"modulus": "x"})), r"project: compound.modulus: expected a number"),
    (_text(_project(compound={"hardness": 1})), r"project: compound: unknown setting 'hardness'"),
    (_text(_project(tread={"image": {"filename": "a.png", "base64": "eA==",
                                     "sha256": EmbeddedFile("a.png", b"x").sha256}})),
     "give one source"),
    (_text(_project(tread={"pattern": None, "image": {"filename": "a.png", "base64": "eA=="}})), "no sha256 given"),
    (_text(_project(road={"kind": "file"})), "the file kind needs a road height file"),
], ids=lambda v: v[:40] if isinstance(v, str) else v)
def test_bad_project_files_give_one_line(text, message):
    with pytest.raises(TreadexError, match=message) as caught:
        Design.from_json(text)
    assert "\n" not in str(caught.value)


def test_project_bytes_must_be_utf8():
    with pytest.raises(TreadexError, match="not UTF-8"):
        Design.from_json(b"\xff\xfe{}")


def test_load_refuses_missing_files(tmp_path):
    with pytest.raises(TreadexError, match="file not found"):
        Design.load(tmp_path / "none.treadex.json")


# ---------------------------------------------------------------------------- version 1, as the app wrote it
def test_version_1_default_is_the_apps_opening_design():
    d = Design.load(DATA / "v1-default.treadex.json")
    assert d.tread.pattern == "summer-4rib" and d.tread.threshold is None and d.tread.band == "tire_size"
    assert d.operating.speed == pytest.approx(80 * KMH, rel=1e-15) and d.operating.load == 4000.0
    assert d.road.kind == "random" and d.road.seed == 1 and d.road.stiffness is None
    assert [a.at for a in d.tread.annotations] == [(0.015, 0.014), (0.015, 0.146)]
    assert d.mechanics.section.rib_ratio == 0.5


@pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")
def test_version_1_sine_project_gives_the_old_apps_histories_bit_for_bit():
    # written and rolled by the app of commit 20be435 (tests/core/data/README.md)
    d = Design.load(DATA / "v1-sine.treadex.json")
    assert d.tread.pattern == "block-tiebar" and d.road.kind == "sine" and d.analysis.probes == ((10, 20),)
    old = np.load(DATA / "v1-sine.histories.npz")
    result = simulate(d).result
    assert np.array_equal(result.p_avg, old["p_avg"])
    assert np.array_equal(result.probe_force, old["probe_force"])
    for zone, force in result.zone_force.items():
        assert np.array_equal(force, old[f"zone_{zone}"]), zone


@pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")
def test_version_1_upload_project_embeds_its_files_and_gives_the_old_histories():
    d = Design.load(DATA / "v1-upload.treadex.json")
    assert d.units == "US" and d.tread.image.filename == "scan.png"
    assert d.footprint.kind == "measured" and d.footprint.map.filename == "film.csv"
    assert d.road.kind == "file" and d.road.file.filename == "chip.npy" and d.road.file_spacing == pytest.approx(4e-3)
    assert d.tread.band == "circumference" and d.tread.circumference == pytest.approx(1.2)
    assert len(d.tread.annotations) == 1 and d.tread.annotations[0].rib_height_ratio == 0.3
    old = np.load(DATA / "v1-upload.histories.npz")
    result = simulate(d).result
    # the old app cropped the road file from a road one element wider each side: the same
    # cells, averaged with other round-off
    assert result.p_avg == pytest.approx(old["p_avg"], rel=1e-13)
    for zone, force in result.zone_force.items():
        assert force == pytest.approx(old[f"zone_{zone}"], rel=1e-12, abs=1e-9), zone


def test_version_1_without_annotations_keeps_the_patterns_own():
    body = json.loads((DATA / "v1-default.treadex.json").read_text())
    del body["annotations"]
    assert Design.from_json(json.dumps(body)).tread.resolved().annotations == Design().tread.resolved().annotations
    body["annotations"] = []
    assert Design.from_json(json.dumps(body)).tread.annotations == ()  # an empty list is no annotation at all


def test_version_1_unknown_section_is_refused_not_applied_halfway():
    body = json.loads((DATA / "v1-default.treadex.json").read_text())
    body["settings"]["weather"] = {"rain": True}
    with pytest.raises(TreadexError, match="unknown section 'weather'"):
        Design.from_json(json.dumps(body))
    body = json.loads((DATA / "v1-default.treadex.json").read_text())
    body["settings"]["operating"]["colour"] = "red"
    with pytest.raises(TreadexError, match="settings.operating: unknown setting 'colour'"):
        Design.from_json(json.dumps(body))


def test_sections_have_units_and_docs_for_every_setting():
    for cls in (TreadDesign, FootprintDesign, RoadDesign, OperatingDesign, AnalysisDesign):
        for f in dataclasses.fields(cls):
            assert f.metadata["doc"], (cls.__name__, f.name)
    lengths = [f.name for f in dataclasses.fields(FootprintDesign) if f.metadata["unit"] == "m"]
    assert lengths == ["length", "width"]
    assert isinstance(Design().compound, TreadCompound) and isinstance(Design().mechanics.section, TreadSection)
