"""The tread section's segmentation fields: method, deskew, crop and the brush strokes."""

import pytest

from core.design import Design, TreadDesign
from core.errors import TreadexError
from core.tread.corrections import Stroke

STROKE = Stroke("paint", 2e-3, ((10e-3, 40e-3), (20e-3, 40e-3)))


def test_projects_written_before_load_and_keep_their_key():
    old = Design().to_dict()
    for name in ("method", "deskew", "crop", "strokes"):
        assert name not in old.get("tread", {})  # left out at their defaults, like every field
    loaded = Design.from_dict(old)
    assert loaded == Design() and loaded.key == Design().key
    assert loaded.tread.method is None and loaded.tread.strokes == ()


@pytest.mark.parametrize(("path", "value"), [("tread.method", "auto"), ("tread.deskew", True),
                                             ("tread.crop", "auto"), ("tread.strokes", (STROKE,))])
def test_each_field_changes_the_key_and_round_trips(path, value):
    changed = Design().replace(path, value)
    assert changed.key != Design().key
    again = Design.from_json(changed.to_json())
    assert again == changed and again.key == changed.key


def test_a_moved_stroke_changes_the_key():
    one = Design().replace("tread.strokes", (STROKE,))
    moved = Design().replace("tread.strokes", (Stroke("paint", 2e-3, ((10e-3, 41e-3), (20e-3, 41e-3))),))
    assert one.key != moved.key


def test_strokes_are_kept_in_metres_in_the_project():
    data = Design().replace("tread.strokes", (STROKE,)).to_dict()
    assert data["tread"]["strokes"] == [{"mode": "paint", "width": 2e-3, "points": [[10e-3, 40e-3], [20e-3, 40e-3]]}]


def test_the_library_photo_resolves_its_segmentation():
    resolved = TreadDesign(pattern="photo-summer").resolved()
    assert (resolved.method, resolved.deskew, resolved.crop) == ("auto", True, "auto")
    plain = TreadDesign(pattern="summer-4rib").resolved()
    assert (plain.method, plain.deskew, plain.crop) == ("otsu", False, "none")
    options = TreadDesign(pattern="print-summer", method="ridge").pipeline_options()
    assert options["method"] == "ridge" and options["invert"] is True and options["strokes"] == ()


@pytest.mark.parametrize(("changes", "message"), [
    ({"method": "best"}, "tread.method: 'best' is not one of auto, otsu, local, ridge"),
    ({"crop": "tight"}, "tread.crop: 'tight' is not one of none, auto"),
    ({"deskew": "yes"}, "tread.deskew: expected true or false"),
    ({"strokes": [{"mode": "smudge", "width": 1e-3, "points": [[0, 0]]}]}, r"tread.strokes\[0\].mode"),
])
def test_bad_values_name_the_field(changes, message):
    with pytest.raises(TreadexError, match=message):
        TreadDesign(pattern="summer-4rib", **changes)


def test_a_bad_stroke_in_a_project_file_names_it():
    data = Design().to_dict()
    data["tread"] = {"strokes": [{"mode": "paint", "width": 0, "points": [[0, 0]]}]}
    with pytest.raises(TreadexError, match=r"p.json: tread.strokes\[0\].width: must be > 0"):
        Design.from_dict(data, "p.json")
