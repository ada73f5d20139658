"""G from measured pressure maps (core.contact.measured): resampling and imports."""

import imageio.v3 as iio
import numpy as np
import pytest

from core.contact.footprint import parametric_footprint
from core.contact.measured import footprint_from_map, load_measured_footprint
from core.errors import TreadexError


def test_identity_resampling_normalises_to_mean_one():
    values = np.array([[0, 1, 0], [1, 2, 1], [0, 1, 0]], dtype=float)
    fp = footprint_from_map(values, 0.03, 0.03, 0.01)
    np.testing.assert_allclose(fp.G, values / 1.2)
    assert fp.g_mean == pytest.approx(1.0) and fp.contact_area == pytest.approx(5e-4)


def test_downsampling_is_area_average_and_keeps_load_shape():
    rng = np.random.default_rng(0)
    values = rng.random((40, 30)) + 0.1
    fp = footprint_from_map(values, 0.2, 0.15, 0.01)  # 5 x 5 mm cells → 10 mm elements
    block = values.reshape(20, 2, 15, 2).mean(axis=(1, 3))
    np.testing.assert_allclose(fp.G, block / block.mean())


def test_round_trip_through_csv_reproduces_parametric_g(tmp_path):
    # A parametric G written as a fine map and read back at the same grid gives the same G.
    source = parametric_footprint(0.15, 0.16, 1e-3, shoulder_ratio=0.8, cop_shift=0.02)
    path = tmp_path / "map.csv"
    np.savetxt(path, source.G * 250.0, delimiter=",", fmt="%.17g")  # kPa, say
    fp = load_measured_footprint(path, 0.15, 0.16, 1e-3)
    np.testing.assert_allclose(fp.G, source.G, rtol=1e-12, atol=1e-12)
    assert fp.cop_x == pytest.approx(source.cop_x, rel=1e-9)


def test_grey_image_and_inverted_film(tmp_path):
    values = np.zeros((20, 10), dtype=np.uint8)
    values[5:15, 2:8] = 200
    values[8:12, 4:6] = 100
    path = tmp_path / "map.png"
    iio.imwrite(path, values)
    fp = load_measured_footprint(path, 0.02, 0.01, 1e-3)
    assert fp.mask.sum() == 60
    assert fp.G[6, 3] / fp.G[9, 4] == pytest.approx(2.0)
    rgb = np.stack([255 - values] * 3, axis=-1)  # film: dark = pressure
    iio.imwrite(tmp_path / "film.png", rgb)
    film = load_measured_footprint(tmp_path / "film.png", 0.02, 0.01, 1e-3, invert=True, threshold=0.01)
    np.testing.assert_allclose(film.G, fp.G, rtol=1e-2)


@pytest.mark.parametrize(
    "text, match",
    [("1,2\n3,nan\n", "must be finite"), ("1,2\n3\n", "not a numeric grid"), ("1,a\n3,4\n", "not a numeric grid")],
)
def test_bad_csv(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(TreadexError, match=match):
        load_measured_footprint(path, 0.1, 0.1, 0.01)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(length=-0.1), "length: must be > 0"),
        (dict(length=0.005), "smaller than one element"),
        (dict(values=-np.ones((2, 2))), "map: must be >= 0"),
        (dict(values=np.zeros((2, 2))), "no contact element"),
    ],
)
def test_bad_map(kwargs, match):
    args = dict(values=np.ones((4, 4)), length=0.1, width=0.1, element_size=0.01) | kwargs
    with pytest.raises(TreadexError, match=match):
        footprint_from_map(**args)
