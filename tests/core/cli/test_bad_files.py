"""Files a user can give wrong, through the commands that read them: one line naming the file and what is wrong."""

import imageio.v3 as iio
import numpy as np
import pytest

from patterns import data_path

from .test_bad_numbers import run


def _image(folder):
    image = np.full((60, 200), 255, np.uint8)
    image[:, 50:60] = 0
    iio.imwrite(folder / "t.png", image)
    return folder / "t.png"


def _write(folder, name, content):
    path = folder / name
    if isinstance(content, np.ndarray):
        iio.imwrite(path, content)
    else:
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return path


NAN_IMAGE = np.full((40, 100), np.nan, np.float32)
ONE_NAN = np.ones((40, 100), np.float32)
ONE_NAN[3, 4] = np.nan

CASES = {
    "annotations nested deeper than any annotation file": (
        "a.json", "[" * 100_000 + "]" * 100_000, ["tread", "{image}", "--width-mm", "160", "--annotations", "{file}"],
        "annotations: {file}: nested more than 6 levels deep: not an annotation file"),
    "annotations that are not text": (
        "a.json", bytes(range(256)), ["tread", "{image}", "--width-mm", "160", "--annotations", "{file}"],
        "annotations: {file}: not UTF-8 text"),
    "annotations given as a directory": (
        None, None, ["tread", "{image}", "--width-mm", "160", "--annotations", "{folder}"],
        "annotations: {folder} is a directory, not a file"),
    "a binary road CSV": (
        "r.csv", bytes(range(256)) * 8, ["road", "--kind", "file", "--file", "{file}"],
        "r.csv: not a CSV file (not UTF-8 text)"),
    "a road CSV with a missing cell": (
        "r.csv", "x,z\n0,1\n1\n2,3\n", ["road", "--kind", "file", "--file", "{file}"],
        "r.csv: line 3 has no value in column 'z' (an empty or missing cell)"),
    "a ragged road grid": (
        "r.csv", "1,2,3\n4,5\n6,7,8\n", ["road", "--kind", "file", "--file", "{file}"],
        "r.csv: CSV is not a numeric grid: the number of columns changed from 3 to 2 at row 2"),
    "a pressures table with a column twice": (
        "p.csv", "element,R,G,T,IT,G\n1,0,1.2,1,1,5\n", ["pressures", "{file}", "--load", "100", "--area", "0.01"],
        "TABLE: {file}: column 'G' appears twice"),
    "a pressures table with an empty cell": (
        "p.csv", "R,G,T,IT\n0,1.2,1,1\n20,1.3\n", ["pressures", "{file}", "--load", "100", "--area", "0.01"],
        "TABLE: {file}: line 3 has no value in column 'T' (an empty or missing cell)"),
    "a pressures table given as a directory": (
        None, None, ["pressures", "{folder}", "--load", "100", "--area", "0.01"],
        "TABLE: {folder} is a directory, not a file"),
    "a float image of NaN": (
        "n.tif", NAN_IMAGE, ["tread", "{file}", "--width-mm", "160"],
        "image: n.tif holds 4,000 of 4,000 pixels that are not numbers (NaN or infinite); a float image's grey "
        "levels must lie in [0, 1]"),
    "a float image with one NaN": (
        "n.tif", ONE_NAN, ["tread", "{file}", "--width-mm", "160"],
        "image: n.tif holds 1 of 4,000 pixels that are not numbers"),
    "an image a femtometre wide": (  # the declared range refuses it before the pixel size is worked out
        None, None, ["tread", "{image}", "--width-mm", "1e-300"],
        "--width-mm: must lie in [10, 1000] mm, got 1e-300 mm"),
}


@pytest.mark.parametrize("name", CASES)
def test_a_bad_file_is_refused_in_one_line_naming_it(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    file_name, content, argv, message = CASES[name]
    names = {"image": str(_image(tmp_path)), "folder": str(tmp_path), "table": str(data_path("paper_table1.csv"))}
    if file_name is not None:
        names["file"] = str(_write(tmp_path, file_name, content))
    status, lines = run([word.format(**names) for word in argv])
    assert status == 2 and len(lines) == 1, lines
    assert message.format(**names) in lines[0]
