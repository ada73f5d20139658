"""`treadex tread --list` names the library's CAD drawings after its patterns, and a drawing's name is a SOURCE."""

import json
import subprocess
import sys

import pytest

from core.tread.cad import drawing_metadata, list_drawings
from core.tread.library import list_patterns


def treadex(*args):
    return subprocess.run([sys.executable, "-m", "core", "tread", *map(str, args)], capture_output=True, text=True)


def test_the_list_names_the_patterns_then_the_drawings():
    done = treadex("--list")
    assert done.returncode == 0 and done.stdout.split() == list_patterns() + list_drawings()
    listed = json.loads(treadex("--list", "--json").stdout)
    assert listed == {"patterns": list_patterns(), "drawings": list_drawings()}


def test_a_library_drawing_by_name_is_read_as_its_file():
    meta = drawing_metadata("block-tiebar-pitch")
    by_name = json.loads(treadex("block-tiebar-pitch", "--pitch-sequence", "SML", "--element-mm", 2, "--json").stdout)
    by_file = json.loads(treadex(meta["path"], "--pitch-sequence", "SML", "--element-mm", 2, "--json").stdout)
    assert by_name["source_kind"] == "drawing" and by_name == by_file
    assert by_name["role_areas_mm2"]["rib:0.6"] == pytest.approx(meta["role_areas_mm2"]["rib:0.6"], rel=1e-9)


def test_an_unknown_source_lists_the_drawings_too():
    done = treadex("no-such-tread")
    assert done.returncode == 2 and "directional-pitch" in done.stderr and "Traceback" not in done.stderr
