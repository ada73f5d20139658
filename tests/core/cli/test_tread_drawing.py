"""CAD drawings on every face: `treadex tread/roll drawing.dxf|svg`, the design's embedded drawing, the layer table,
and bad drawings refused in one line naming the entity, its layer and where (exit 2)."""

import json

import numpy as np
import pytest

from core.design import Design, TreadDesign
from core.errors import TreadexError
from patterns.drawings import write_dxf, write_svg
from tests.core.cli.in_process import run

SHAPES = [("rect", "TREAD", 0.0, 0.0, 30.0, 60.0), ("rect", "GROOVE", 0.0, 14.0, 30.0, 6.0),
          ("rect", "GROOVE", 0.0, 40.0, 30.0, 6.0), ("rect", "GROOVE", 12.0, 0.0, 4.0, 14.0),
          ("rect", "TIEBAR", 10.0, 40.0, 8.0, 6.0), ("circle", "GROOVE", 6.0, 30.0, 3.0)]
PITCH = (30.0, 60.0)


@pytest.fixture(scope="module")
def drawings(tmp_path_factory):
    folder = tmp_path_factory.mktemp("faces")
    dxf, svg = folder / "pitch.dxf", folder / "pitch.svg"
    write_dxf(dxf, SHAPES, PITCH)
    write_svg(svg, SHAPES, PITCH)
    return {"dxf": dxf, "svg": svg, "folder": folder}


def test_tread_json_reports_the_drawing(drawings):
    status, out, err = run("tread", drawings["dxf"], "--pitch-sequence", "SMLMS", "--json")
    assert status == 0, err
    report = json.loads(out)
    assert report["source_kind"] == "drawing" and report["drawing_format"] == "dxf"
    assert report["pitch_count"] == 5 and report["pitch_sequence"] == "SMLMS"
    areas = report["role_areas_mm2"]
    assert areas["rib:0.6"] == pytest.approx(8 * 6, rel=1e-12)
    assert areas["void"] == pytest.approx(2 * 30 * 6 - 8 * 6 + 4 * 14 + np.pi * 9, rel=1e-3)
    assert areas["contact"] + areas["void"] + areas["rib:0.6"] == pytest.approx(30 * 60, rel=1e-12)
    assert report["circumference_mm"] == pytest.approx(30 * 4.8)
    status, out, _ = run("tread", drawings["svg"], "--pitch-length-mm", "40", "--pitch-sequence", "SML", "--json")
    assert status == 0 and json.loads(out)["drawn_pitch_mm"] == pytest.approx([40, 60])
    assert json.loads(out)["pitch_starts_mm"] == pytest.approx([0, 32, 72])


def test_layers_option_and_set_give_the_roles(drawings):
    status, out, _ = run("tread", drawings["svg"], "--layers", "TREAD=contact,GROOVE=void,TIEBAR=rib:0.3", "--json")
    assert status == 0
    assert json.loads(out)["ribs"][0]["rib_height_ratio"] == 0.3
    status, out, _ = run("tread", drawings["svg"], "--json", "--layers", "TREAD=contact")
    assert status == 0
    assert set(json.loads(out)["role_areas_mm2"]) == {"contact", "void"}  # the grooves are rubber now
    assert json.loads(out)["role_areas_mm2"]["void"] == 0
    from core.design.edit import parse_assignment

    path, value = parse_assignment('tread.layers={"TREAD": "contact", "CUT": "void"}')
    assert path == "tread.layers" and dict(value) == {"TREAD": "contact", "CUT": "void"}
    assert dict(parse_assignment("tread.layers=TREAD=contact,CUT=rib:0.5")[1]) == {"TREAD": "contact", "CUT": "rib:0.5"}
    status, _, err = run("tread", drawings["svg"], "--layers", "TREAD=rubber")
    assert status == 2 and "unknown role 'rubber'" in err and "Traceback" not in err
    status, _, err = run("tread", drawings["svg"], "--layers", "TREAD")
    assert status == 2 and "KEY=VALUE" in err


def test_the_design_embeds_the_drawing_with_its_sha256(drawings):
    data = drawings["svg"].read_bytes()
    design = Design().replace({"tread": TreadDesign.from_drawing("pitch.svg", data, pitch_sequence="SML")})
    record = design.to_dict()["tread"]["drawing"]
    import hashlib

    assert record["sha256"] == hashlib.sha256(data).hexdigest()
    again = Design.from_dict(json.loads(json.dumps(design.to_dict())))
    assert again.tread.drawing.data == data and again.tread == design.tread
    record["base64"] = record["base64"][:-8] + "AAAAAAA="
    with pytest.raises(TreadexError, match="sha256"):
        Design.from_dict(json.loads(json.dumps({**design.to_dict(), "tread": {"drawing": record}})))


def test_the_schema_takes_the_layer_table():
    import jsonschema

    from core.design.schema import project_schema

    layers = project_schema()["$defs"]["tread"]["properties"]["layers"]
    jsonschema.validate({"TREAD": "contact", "TIEBAR": "rib:0.6"}, layers)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"TREAD": 1}, layers)
    assert layers["default"]["GROOVE"] == "void"


# --------------------------------------------------------------------------- bad drawings, exit 2
def _refused(*argv):
    status, out, err = run("tread", *argv)
    assert status == 2 and "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    return lines[0]


def test_an_open_outline_names_its_entity_layer_gap_and_place(tmp_path):
    path = tmp_path / "open.dxf"
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4
    space = doc.modelspace()
    for start, end in (((0, 0), (20, 0)), ((20, 0), (20, -20)), ((20, -20), (0, -20))):
        space.add_line(start, end, dxfattribs={"layer": "TREAD"})
    doc.saveas(path)
    line = _refused(path)
    assert "LINE #" in line and "layer 'TREAD'" in line and "gap of 20 mm" in line and "at (0, -20) mm" in line


@pytest.mark.parametrize("suffix", [".dxf", ".svg"])
def test_a_self_intersecting_outline_names_its_entity_and_place(tmp_path, suffix):
    bow = [("polygon", "TREAD", [(0.0, 0.0), (10.0, 10.0), (10.0, 0.0), (0.0, 10.0)])]
    path = tmp_path / f"bow{suffix}"
    (write_dxf if suffix == ".dxf" else write_svg)(path, bow, (10.0, 10.0))
    line = _refused(path)
    assert "self-intersecting" in line and "layer 'TREAD'" in line
    assert ("LWPOLYLINE #" in line) if suffix == ".dxf" else ("polygon id=tread-0" in line)
    assert "at (5, -5) mm" in line if suffix == ".dxf" else "at (5, 5) mm" in line


def test_no_outline_on_a_known_layer_lists_the_layers_found(tmp_path):
    path = tmp_path / "layers.dxf"
    write_dxf(path, [("rect", "BLOCKS-1", 0.0, 0.0, 10.0, 10.0), ("rect", "Cuts", 2.0, 2.0, 2.0, 2.0)], None)
    line = _refused(path)
    assert "no outline on a known layer" in line and "'BLOCKS-1', 'Cuts'" in line


@pytest.mark.parametrize("suffix", [".dxf", ".svg"])
def test_no_units_is_refused_unless_given(tmp_path, suffix):
    path = tmp_path / f"plain{suffix}"
    if suffix == ".dxf":
        write_dxf(path, SHAPES, PITCH, insunits=False)
    else:
        write_svg(path, SHAPES, PITCH, physical=False)
    line = _refused(path)
    assert "no unit" in line or "no physical size" in line
    assert "--unit" in line
    status, out, _ = run("tread", path, "--unit", "mm", "--json")
    assert status == 0 and json.loads(out)["width_mm"] == pytest.approx(60)


def test_more_elements_than_the_memory_budget_are_refused(drawings, monkeypatch):
    monkeypatch.setenv("TREADEX_MEMORY_MB", "1")
    line = _refused(drawings["dxf"], "--element-mm", "0.05", "--circumference-mm", "3000")
    assert "element_size" in line and "budget" in line


def test_more_outline_edges_than_the_memory_budget_are_refused_before_they_are_placed(drawings, monkeypatch):
    from core.tread.cad.band import drawing_layout, drawing_on_grid
    from core.tread.cad.drawing import read_drawing
    from core.tread.cad.outlines import pitch_outlines
    from core.tread.rib_factor import rib_factor_law

    outlines = pitch_outlines(read_drawing(drawings["dxf"]))
    layout = drawing_layout(outlines, "M" * 400)
    monkeypatch.setenv("TREADEX_MEMORY_MB", "1")
    with pytest.raises(TreadexError, match=r"drawing: .*pitch.dxf: .* outline edges around the band need"):
        drawing_on_grid(outlines, layout, 20e-3, rib_factor_law("paper"), 0.5)


@pytest.mark.parametrize("name, text", [("bad.dxf", "this is no DXF\n"), ("bad.svg", "<svg><g></svg"),
                                        ("root.svg", "<html/>")])
def test_a_malformed_file_is_refused(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    line = _refused(path)
    assert name in line and ("not a readable" in line or "not an SVG" in line)
