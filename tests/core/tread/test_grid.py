"""Area-average resampling to the element grid and the IT threshold."""

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from core.errors import TreadexError
from core.grid import overlap_matrix
from core.tread.grid import (
    IT_THRESHOLD,
    ROUND_OFF,
    area_average,
    axis_weights,
    contact_to_it,
    element_count,
    resample_to_elements,
)


def reference_box_average(values, n_rows, n_cols):
    """Brute-force area average: supersample each pixel 12 x 12 and average blocks."""
    fine = np.kron(values, np.ones((12, 12)))
    rows, cols = fine.shape
    r_edges = np.linspace(0, rows, n_rows + 1)
    c_edges = np.linspace(0, cols, n_cols + 1)
    out = np.empty((n_rows, n_cols))
    for i in range(n_rows):
        for j in range(n_cols):
            rows_ij = slice(int(round(r_edges[i])), int(round(r_edges[i + 1])))
            cols_ij = slice(int(round(c_edges[j])), int(round(c_edges[j + 1])))
            block = fine[rows_ij, cols_ij]
            out[i, j] = block.mean()
    return out


class TestWeights:
    def test_rows_sum_to_one(self):
        W = axis_weights(17, 5).toarray()
        assert np.allclose(W.sum(axis=1), 1)
        assert np.allclose(W.sum(axis=0) * 17 / 5, 1)  # each pixel spreads its whole area

    def test_fractional_overlap(self):
        W = axis_weights(3, 2).toarray()
        assert np.allclose(W, [[2 / 3, 1 / 3, 0], [0, 1 / 3, 2 / 3]])

    def test_placed_cells_may_repeat_a_source(self):
        W = overlap_matrix([0, 1, 2], [0, 1], [1, 2], [0, 0], 1).toarray()
        assert W.tolist() == [[1.0], [1.0]]

    def test_matches_supersampled_reference(self):
        rng = np.random.default_rng(7)
        values = rng.random((10, 14))
        got = area_average(values, axis_weights(10, 4), axis_weights(14, 6))
        assert np.allclose(got, reference_box_average(values, 4, 6), atol=1e-6)


class TestResample:
    @given(
        values=arrays(np.float64, st.tuples(st.integers(2, 6), st.integers(2, 6)), elements=st.floats(0, 1)),
        k_rows=st.integers(1, 4),
        k_cols=st.integers(1, 4),
    )
    @example(values=np.full((2, 2), 1e-6), k_rows=1, k_cols=4)  # hypothesis found it: snapped to 0 in float32
    def test_mean_conserved_when_elements_divide_the_image(self, values, k_rows, k_cols):
        pixels = np.kron(values, np.ones((k_rows * 2, k_cols * 3)))  # several pixels per element
        rows, cols = pixels.shape
        T, _, size = resample_to_elements(pixels, pixels > 0.5, (1e-3 / (2 * k_rows), 1e-3 / (3 * k_cols)),
                                          element_size=1e-3)
        assert T.shape == values.shape
        assert size == pytest.approx((1e-3, 1e-3))
        # within 1 % is required; the float32 product with its ROUND_OFF snap gives ~1e-6
        assert T.mean() == pytest.approx(pixels.mean(), rel=1e-6, abs=ROUND_OFF)
        assert np.allclose(T, values, atol=ROUND_OFF)

    @given(
        rows=st.integers(3, 40),
        cols=st.integers(3, 40),
        element=st.floats(1.0, 3.0),
        seed=st.integers(0, 1000),
    )
    def test_mean_conserved_for_any_tiling(self, rows, cols, element, seed):
        pixels = np.random.default_rng(seed).random((rows, cols))
        element = min(element, rows, cols)
        T, _, (dx, dy) = resample_to_elements(pixels, pixels > 0.5, (1e-3, 1e-3), element_size=element * 1e-3)
        assert T.shape[0] * dx == pytest.approx(rows * 1e-3) and T.shape[1] * dy == pytest.approx(cols * 1e-3)
        assert T.mean() == pytest.approx(pixels.mean(), rel=1e-5)

    def test_anti_aliased_not_nearest(self):
        pixels = np.zeros((4, 4))
        pixels[:, 1] = 1.0  # a 1-px line: nearest-pixel sampling at 2 px would give 0 or 1
        T, IT, _ = resample_to_elements(pixels, pixels > 0, (1e-3, 1e-3), element_size=2e-3)
        assert T.tolist() == [[0.5, 0.0], [0.5, 0.0]]
        assert IT.tolist() == [[1, 0], [1, 0]]  # contacting fraction 0.5 ≥ 0.5

    def test_it_threshold_configurable(self):
        fraction = np.array([0.2, 0.49, 0.5, 0.75, 1.0])
        assert IT_THRESHOLD == 0.5
        assert contact_to_it(fraction).tolist() == [0, 0, 1, 1, 1]
        assert contact_to_it(fraction, 0.75).tolist() == [0, 0, 0, 1, 1]
        with pytest.raises(TreadexError, match="it_threshold"):
            contact_to_it(fraction, 0.0)

    def test_it_uses_contact_not_t(self):
        # a rib at T = 0.95 carries stress but does not contact: IT stays 0
        t = np.full((2, 2), 0.95)
        T, IT, _ = resample_to_elements(t, np.zeros((2, 2), dtype=bool), (1e-3, 1e-3))
        assert np.allclose(T, 0.95) and not IT.any()

    def test_element_adjusted_to_tile(self):
        assert element_count(10.5e-3, 1e-3) == 10
        _, _, (dx, dy) = resample_to_elements(np.ones((21, 21)), np.ones((21, 21), bool), (0.5e-3, 0.5e-3))
        assert dx == pytest.approx(10.5e-3 / 10) and dy == pytest.approx(10.5e-3 / 10)

    def test_element_larger_than_image(self):
        with pytest.raises(TreadexError, match="larger than the image"):
            resample_to_elements(np.ones((10, 10)), np.ones((10, 10), bool), (1e-3, 1e-3), element_size=0.011)

    def test_separate_sizes_along_and_across(self):
        T, _, size = resample_to_elements(np.ones((8, 8)), np.ones((8, 8), bool), (1e-3, 1e-3),
                                          element_size=(2e-3, 4e-3))
        assert T.shape == (4, 2) and size == pytest.approx((2e-3, 4e-3))
