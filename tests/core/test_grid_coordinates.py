"""The four grids (road surface, tread pattern, footprint, half-space solve) share one coordinates type.

Each grid's x, y, extents and cell area are checked against the closed forms of
:mod:`core.grid`'s conventions, written out here with ``np.arange``: a band counts rows
from its row 0 at ``s_i = (i + 1/2)·dx``, the patch from its centre at
``x_i = (n/2 − i − 1/2)·dx`` (row 0 leading), columns at ``y_j = (j + 1/2 − m/2)·dy``.
"""

import numpy as np
import pytest

from core.contact.footprint import Footprint, parametric_footprint
from core.grid import GridCoordinates
from core.road.halfspace import HalfspaceContact
from core.road.surface import RoadSurface
from core.tread.pattern import TreadPattern

N, M, DX, DY = 7, 4, 2e-3, 3e-3


def band_rows(n, dx):
    return np.array([(i + 0.5) * dx for i in range(n)])


def patch_rows(n, dx):
    return np.array([(n / 2 - i - 0.5) * dx for i in range(n)])


def columns(m, dy):
    return np.array([(j + 0.5 - m / 2) * dy for j in range(m)])


def grids():
    zeros = np.zeros((N, M))
    return {
        "road": (RoadSurface(zeros, DX, DY), band_rows),
        "tread": (TreadPattern(np.ones((N, M)), np.ones((N, M)), DX, DY), band_rows),
        "footprint": (Footprint(zeros, zeros, DX, DY), patch_rows),
        "half-space": (HalfspaceContact(zeros, zeros, DX, DY, 1e5, 1e6, 1, 0.0, 0.0), band_rows),
    }


@pytest.mark.parametrize("kind", ["road", "tread", "footprint", "half-space"])
def test_each_grid_has_the_coordinates_of_its_convention(kind):
    grid, rows = grids()[kind]
    assert isinstance(grid, GridCoordinates)
    assert grid.shape == (N, M)
    np.testing.assert_allclose(grid.x, rows(N, DX), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(grid.y, columns(M, DY), rtol=1e-12, atol=1e-15)
    assert grid.length == pytest.approx(N * DX, rel=1e-12)
    assert grid.width == pytest.approx(M * DY, rel=1e-12)
    assert grid.element_area == pytest.approx(DX * DY, rel=1e-12)


def test_the_centres_tile_the_extents():
    for kind, (grid, _) in grids().items():
        assert np.diff(grid.x) == pytest.approx(np.full(N - 1, DX if kind != "footprint" else -DX)), kind
        assert grid.y[0] - DY / 2 == pytest.approx(-grid.width / 2)
        assert grid.y[-1] + DY / 2 == pytest.approx(grid.width / 2)
        span = sorted((grid.x[0], grid.x[-1]))
        assert span[1] - span[0] + DX == pytest.approx(grid.length), kind


def test_a_footprint_is_centred_and_a_band_starts_at_its_row_0():
    footprint = parametric_footprint(0.15, 0.16, 1e-3)
    assert footprint.x[0] == pytest.approx(0.075 - 0.0005) and footprint.x.mean() == pytest.approx(0.0, abs=1e-15)
    assert footprint.length == pytest.approx(footprint.shape[0] * 1e-3)
    tread = TreadPattern(np.ones((3, 2)), np.ones((3, 2)), 1e-3, 1e-3)
    assert tread.x.tolist() == pytest.approx([0.5e-3, 1.5e-3, 2.5e-3])
    assert tread.circumferential_length == tread.length


def test_a_grid_without_its_array_named_is_refused_by_python():
    class Unnamed(GridCoordinates):
        dx = dy = 1.0

    with pytest.raises(TypeError):
        Unnamed().shape
