"""Texture pressure R by Winkler bedding (core.road.pressure) and Eq. 7-8 with it."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core.contact.footprint import parametric_footprint
from core.errors import TextureOverloadError, TreadexError
from core.road import patch_heights, random_road, sinusoidal_road
from core.road.pressure import (
    DEFAULT_PERCENTILE,
    bedding_stiffness,
    patch_road_pressure,
    reference_height,
    road_pressure,
    texture_excitation,
    texture_pressure,
)
from core.units import INCH, PSI


def test_default_stiffness_is_paper_compound_over_tread_height():
    # 520 psi over 0.3 in (the paper's compound and rod height)
    assert bedding_stiffness() == pytest.approx(520 * PSI / (0.3 * INCH))
    assert bedding_stiffness(4e6, 8e-3) == pytest.approx(5e8)


def test_winkler_pressure_closed_form():
    h = np.array([[0.0, 1e-3], [2e-3, 3e-3]])
    R = texture_pressure(h, 4e8, 1e-3)
    np.testing.assert_allclose(R, [[0, 0], [4e5, 8e5]])
    masked = texture_pressure(h, 4e8, 1e-3, mask=[[True, True], [True, False]])
    np.testing.assert_allclose(masked, [[0, 0], [4e5, 0]])


def test_reference_is_percentile_over_contact_elements():
    h = np.arange(10.0)
    mask = h < 5
    assert reference_height(h, 50, mask) == pytest.approx(2.0)
    assert reference_height(h, 100) == 9.0 and reference_height(h, 0) == 0.0
    assert DEFAULT_PERCENTILE == 75.0


@given(st.floats(0, 100), st.integers(0, 1000))
def test_share_of_elements_with_pressure_follows_percentile(percentile, seed):
    h = np.random.default_rng(seed).normal(size=400)  # distinct values
    rp = road_pressure(h, stiffness=1.0, percentile=percentile)
    share = np.mean(rp.R > 0)
    assert share == pytest.approx(1 - percentile / 100, abs=1 / 400 + 1e-12)
    # R = k·max(h − h_ref, 0) with h_ref the percentile of the heights (numpy's, computed here)
    assert rp.R == pytest.approx(np.maximum(h - np.percentile(h, percentile), 0.0), abs=1e-12)


def test_r_enters_eq_7_through_it_and_equilibrium_holds():
    fp = parametric_footprint(0.1, 0.08, 2e-3, shoulder_ratio=0.9)
    road = sinusoidal_road(0.3, 0.1, 2e-3, wavelength=0.02, amplitude=0.5e-3, direction=30)
    h = patch_heights(road, *fp.shape, start_row=10)
    rp = road_pressure(h, fp.mask)
    IT = np.ones(fp.shape)
    IT[:, ::4] = 0  # grooves: no texture pressure there
    T = np.where(IT == 1, 1.0, 0.6)
    result = texture_excitation(3000.0, fp, T, IT, rp)
    assert result.equilibrium_error < 1e-12
    expected_p_avg = (3000.0 / fp.element_area - np.sum(rp.R * IT)) / np.sum(fp.G * T)
    assert result.p_avg == pytest.approx(expected_p_avg, rel=1e-12)
    np.testing.assert_allclose(result.pressure, fp.G * T * expected_p_avg + rp.R * IT, rtol=1e-12)
    assert rp.texture_load(fp.element_area, IT) < rp.texture_load(fp.element_area)


def test_patch_road_pressure_matches_window_and_checks_grid():
    fp = parametric_footprint(0.05, 0.04, 1e-3, shoulder_ratio=0.8)
    road = random_road(0.2, 0.06, 1e-3, seed=9)
    direct = road_pressure(patch_heights(road, *fp.shape, start_row=30), fp.mask, percentile=60)
    placed = patch_road_pressure(fp, road, start_row=30, percentile=60)
    np.testing.assert_array_equal(placed.R, direct.R)
    assert np.all(placed.R[~fp.mask] == 0)
    with pytest.raises(TreadexError, match="differs from the footprint"):
        patch_road_pressure(parametric_footprint(0.05, 0.04, 2e-3), road)
    with pytest.raises(TreadexError, match="shorter than the"):
        patch_road_pressure(fp, road, start_row=160)


def test_texture_load_share_on_random_road_is_moderate():
    fp = parametric_footprint(0.15, 0.16, 1e-3)
    road = random_road(0.3, 0.2, 1e-3, mpd=0.8e-3, seed=1)
    rp = road_pressure(patch_heights(road, *fp.shape), fp.mask)
    share = rp.texture_load(fp.element_area) / 4000.0
    assert 0.05 < share < 0.35  # docs/contact-and-road.md quotes ≈ 18 % at 0.5 mm elements


def test_overload_by_texture_gives_advice_on_one_line():
    fp = parametric_footprint(0.1, 0.1, 2e-3)
    road = random_road(0.2, 0.12, 2e-3, mpd=2e-3, seed=4)
    rp = road_pressure(patch_heights(road, *fp.shape), fp.mask, stiffness=5e9, percentile=10)
    with pytest.raises(TextureOverloadError) as info:  # a TreadexError, told apart by its type
        texture_excitation(500.0, fp, np.ones(fp.shape), np.ones(fp.shape), rp)
    assert isinstance(info.value, TreadexError)
    message = str(info.value)
    assert message.startswith("P_avg:") and "more than the load" in message
    assert "lower the bedding stiffness" in message and "reference percentile (now 10)" in message
    assert "\n" not in message


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: texture_pressure([0.0], -1.0, 0.0), "stiffness: must be >= 0"),
        (lambda: road_pressure([0.0, 1.0], stiffness=-5.0), "stiffness: must be >= 0"),
        (lambda: road_pressure([0.0, 1.0], percentile=101), r"percentile: must lie in \[0, 100\]"),
        (lambda: road_pressure([0.0, 1.0], percentile=-1), r"percentile: must lie in \[0, 100\]"),
        (lambda: road_pressure([0.0, np.nan]), "heights: must be finite"),
        (lambda: bedding_stiffness(-1.0, 0.01), "tread_modulus: must be > 0"),
        (lambda: bedding_stiffness(1e6, 0.0), "tread_depth: must be > 0"),
        (lambda: reference_height([1.0, 2.0], 50, [False, False]), "no contact element"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(TreadexError, match=match):
        call()
