"""Global pressure distribution G (core.contact.footprint): closed forms and properties."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core.contact.footprint import (
    LATERAL_PROFILES,
    LONGITUDINAL_PROFILES,
    Footprint,
    contact_half_length,
    lateral_profile,
    leading_edge,
    longitudinal_profile,
    normalise,
    parametric_footprint,
    trailing_edge,
)
from core.errors import TreadexError

L, W, DX = 0.15, 0.16, 0.001


def test_ellipse_area_is_pi_over_4_L_W():
    # Lamé outline with s = 0, m = 2 is the ellipse (x/a0)^2 + (2y/W)^2 = 1.
    fp = parametric_footprint(L, W, DX, shoulder_ratio=0.0, shape_exponent=2.0)
    exact = math.pi / 4 * L * W
    # x is cut exactly; the 16-point midpoint rule across each column errs only near the
    # tips where dx/dy is infinite: far below one element row of area (L·dx).
    assert abs(fp.contact_area - exact) < 1e-3 * DX * L
    assert fp.contact_area == pytest.approx(exact, rel=1e-5)


def test_rectangle_area_and_fractions_exact():
    fp = parametric_footprint(0.1505, 0.16, DX)  # length ends mid-element
    assert fp.contact_area == pytest.approx(0.1505 * 0.16, rel=1e-12)
    assert fp.shape == (151, 160)
    # first and last rows are cut in half, the rest is full contact
    np.testing.assert_allclose(fp.fraction[0], 0.75)  # 151 rows span 151 mm, 0.25 mm empty each end
    np.testing.assert_allclose(fp.fraction[1:-1], 1.0)


def test_leading_edge_contour_matches_closed_form():
    y = np.linspace(-W / 2, W / 2, 41)
    a0 = L / 2
    np.testing.assert_allclose(
        leading_edge(y, L, W, 0.0, 2.0), a0 * np.sqrt(np.clip(1 - (2 * y / W) ** 2, 0, None)), atol=1e-15
    )
    np.testing.assert_allclose(trailing_edge(y, L, W, 0.0, 2.0), -leading_edge(y, L, W, 0.0, 2.0))
    # shoulder ratio: a(W/2) = s·a0 for any exponent
    for s in (0.5, 0.9, 1.0, 1.3):
        for m in (1.0, 2.0, 6.0):
            assert contact_half_length(W / 2, L, W, s, m) == pytest.approx(s * a0)
            assert contact_half_length(0.0, L, W, s, m) == pytest.approx(a0)
    assert contact_half_length(W / 2 + 1e-6, L, W, 1.0, 2.0) == 0.0


def test_fraction_follows_exact_leading_edge_per_column():
    # Contact length in each column = ∫ 2a(y) dy / dy: compare with a fine quadrature of the contour.
    fp = parametric_footprint(L, W, DX, shoulder_ratio=0.7, shape_exponent=3.0)
    y_fine = np.linspace(-W / 2, W / 2, 160 * 400 + 1)
    a = contact_half_length(y_fine, L, W, 0.7, 3.0)
    per_column = np.array([np.mean(2 * a[j * 400 : (j + 1) * 400]) for j in range(160)])
    np.testing.assert_allclose(fp.fraction.sum(axis=0) * DX, per_column, rtol=1e-4)


def test_butterfly_is_longer_at_shoulders():
    fp = parametric_footprint(L, W, DX, shoulder_ratio=1.2)
    column_length = fp.fraction.sum(axis=0) * DX
    assert column_length[0] > column_length[80]
    assert fp.shape[0] == 180  # grid covers the longest (shoulder) length 1.2·L


@pytest.mark.parametrize("profile", LONGITUDINAL_PROFILES)
@pytest.mark.parametrize("lateral", LATERAL_PROFILES)
def test_symmetric_profiles_have_cop_at_centre_and_mean_one(profile, lateral):
    fp = parametric_footprint(L, W, DX, shoulder_ratio=0.85, profile=profile, exponent=3.0,
                              lateral=lateral, lateral_strength=0.3)
    assert abs(fp.cop_x) < 1e-12 and abs(fp.cop_y) < 1e-12
    assert fp.G[fp.mask].mean() == pytest.approx(1.0, abs=1e-12)
    assert np.all(fp.G[~fp.mask] == 0)


@pytest.mark.parametrize("profile", LONGITUDINAL_PROFILES)
@pytest.mark.parametrize("shift", [-0.02, 0.01, 0.03, 0.05])
def test_asked_cop_shift_is_reached_within_one_percent(profile, shift):
    fp = parametric_footprint(L, W, DX, shoulder_ratio=0.9, profile=profile, cop_shift=shift)
    # CoP recomputed here from G and the row coordinates of the contract
    x = (fp.shape[0] / 2 - np.arange(fp.shape[0]) - 0.5) * DX
    cop = (fp.G.sum(axis=1) @ x) / fp.G.sum()
    assert cop == pytest.approx(shift * L, rel=0.01)
    # positive shift = towards the leading edge = row 0: the front half carries more load
    half = fp.shape[0] // 2
    assert (fp.G[:half].sum() > fp.G[half:].sum()) == (shift > 0)


def test_cop_tilt_matches_closed_form_for_rectangle():
    # p = f(ξ)(1 + βξ): CoP = β·a·<ξ²f>/<f>; uniform <ξ²> = 1/3, parabolic 1/5 → β = 6δ, 10δ.
    uniform = parametric_footprint(L, W, DX, profile="uniform", cop_shift=0.03)
    parabolic = parametric_footprint(L, W, DX, profile="parabolic", cop_shift=0.03)
    assert uniform.parameters["asymmetry"] == pytest.approx(0.18, rel=1e-4)
    assert parabolic.parameters["asymmetry"] == pytest.approx(0.30, rel=1e-4)


def test_parabolic_profile_values_on_rectangle():
    # Rectangle, parabolic, no tilt: G ∝ area average of 1 − ξ² over each row.
    fp = parametric_footprint(0.1, 0.02, 0.01, element_width=0.01)
    x_edges = np.linspace(0.05, -0.05, 11) / 0.05
    row_avg = (x_edges[:-1] - x_edges[1:] - (x_edges[:-1] ** 3 - x_edges[1:] ** 3) / 3) / 0.2
    expected = row_avg / row_avg.mean()
    np.testing.assert_allclose(fp.G[:, 0], expected, rtol=1e-12)


def test_profile_families_closed_forms():
    xi = np.array([-1.5, -1.0, -0.5, 0.0, 0.5, 1.0])
    np.testing.assert_allclose(longitudinal_profile(xi, "uniform"), [0, 1, 1, 1, 1, 1])
    np.testing.assert_allclose(longitudinal_profile(xi, "power", exponent=4), [0, 0, 1 - 0.5**4, 1, 1 - 0.5**4, 0])
    np.testing.assert_allclose(longitudinal_profile(xi, "half-sine"),
                               [0, 0, np.cos(np.pi / 4), 1, np.cos(np.pi / 4), 0], atol=1e-15)
    np.testing.assert_allclose(longitudinal_profile(xi, "trapezoid", ramp=0.25), [0, 0, 1, 1, 1, 0])
    np.testing.assert_allclose(longitudinal_profile([0.9], "trapezoid", ramp=0.2), [0.5])
    np.testing.assert_allclose(lateral_profile([0.0, 0.5, 1.0], "saddle", 0.4), [0.6, 0.7, 1.0])
    np.testing.assert_allclose(lateral_profile([0.0, 0.5, 1.0], "crowned", 0.4), [1.0, 0.9, 0.6])


def test_crowned_is_centre_high_and_saddle_shoulder_high():
    crowned = parametric_footprint(L, W, DX, profile="uniform", lateral="crowned", lateral_strength=0.3)
    saddle = parametric_footprint(L, W, DX, profile="uniform", lateral="saddle", lateral_strength=0.3)
    assert crowned.G[75, 80] > crowned.G[75, 1]
    assert saddle.G[75, 80] < saddle.G[75, 1]
    assert crowned.G[75, 1] / crowned.G[75, 80] == pytest.approx(1 - 0.3 * (1 - 1.5 / 80) ** 2, rel=1e-3)


def test_footprint_is_frozen_and_read_only():
    fp = parametric_footprint(0.05, 0.04, 0.005)
    with pytest.raises(AttributeError):
        fp.dx = 1.0
    with pytest.raises(ValueError):
        fp.G[0, 0] = 3.0
    assert isinstance(fp, Footprint)
    np.testing.assert_allclose(fp.x, (fp.shape[0] / 2 - np.arange(fp.shape[0]) - 0.5) * 0.005)
    assert fp.x[0] > 0  # row 0 is the leading edge, forward of the centre


def test_normalise_closed_form():
    assert normalise([2.0, 4.0, 9.0], [True, True, False]).tolist() == pytest.approx([2 / 3, 4 / 3, 0.0])
    with pytest.raises(TreadexError, match="no contact element"):
        normalise([0.0, 0.0], [True, False])


@given(
    length=st.floats(0.02, 0.3),
    width=st.floats(0.02, 0.3),
    ratio=st.floats(0.0, 1.5),
    m=st.floats(1.0, 8.0),
    shift=st.floats(-0.03, 0.03),
    profile=st.sampled_from(LONGITUDINAL_PROFILES),
)
def test_properties_mean_one_area_bounds_and_cop(length, width, ratio, m, shift, profile):
    fp = parametric_footprint(length, width, 0.004, shoulder_ratio=ratio, shape_exponent=m,
                              profile=profile, cop_shift=shift)
    assert fp.g_mean == pytest.approx(1.0, abs=1e-12)
    assert np.all(fp.G >= 0) and np.all(fp.G[~fp.mask] == 0)
    # area between the inscribed ellipse-like outline and the bounding box
    assert fp.contact_area <= length * max(1, ratio) * width * (1 + 1e-9)
    assert fp.contact_area >= min(1.0, ratio) * length * width * (1 - 1e-9)
    assert fp.cop_x == pytest.approx(shift * length, rel=0.01, abs=1e-12)
    assert abs(fp.cop_y) < 1e-12


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(length=-0.1), "length: must be > 0"),
        (dict(width=0.0), "width: must be > 0"),
        (dict(element_size=-1e-3), "element_size: must be > 0"),
        (dict(shoulder_ratio=2.5), "shoulder_ratio: must lie in"),
        (dict(shoulder_ratio=-0.1), "shoulder_ratio: must lie in"),
        (dict(shape_exponent=0.5), "shape_exponent: must lie in"),
        (dict(exponent=0.0), "exponent: must lie in"),
        (dict(lateral_strength=1.5), "lateral_strength: must lie in"),
        (dict(ramp=0.0), "ramp: must be > 0"),
        (dict(profile="cubic"), "profile: expected one of"),
        (dict(lateral="wavy"), "lateral: expected one of"),
        (dict(length=0.0005), "shorter than one element"),
        (dict(width=0.0004), "narrower than one element"),
        (dict(profile="parabolic", cop_shift=0.2), "more than the parabolic profile can carry"),
        (dict(cop_shift=0.7), "cop_shift: must lie in"),
        (dict(length=float("nan")), "length: must be > 0"),
    ],
)
def test_bad_input_raises_one_line(kwargs, match):
    args = dict(length=L, width=W, element_size=DX) | kwargs
    with pytest.raises(TreadexError, match=match) as info:
        parametric_footprint(**args)
    assert "\n" not in str(info.value)
