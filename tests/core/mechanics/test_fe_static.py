"""Static plane-strain FE of tread sections (issue 7 points 1-2, 7-8).

Expected values come from closed forms (homogeneous plane-strain compression,
Timoshenko cantilever) and from the paper's trends (Fig. 8-11).
"""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from skfem import Basis, ElementQuad1, ElementVector, FacetBasis, LinearForm, MeshQuad, asm, condense, solve

from core.errors import TreadexError
from core.mechanics import plane_strain as fe
from core.mechanics.fe_static import rib_analysis, single_block
from core.mechanics.section import TreadSection, mesh_rib_cell
from core.units import INCH

E = 3.585e6


def _block(width, height, nx, ny):
    mesh = MeshQuad.init_tensor(np.linspace(0, width, nx + 1), np.linspace(0, height, ny + 1))
    return mesh.with_boundaries(
        {
            "carcass": lambda x: np.isclose(x[1], 0),
            "top": lambda x: np.isclose(x[1], height),
            "left": lambda x: np.isclose(x[0], 0),
            "right": lambda x: np.isclose(x[0], width),
        }
    )


@pytest.mark.parametrize("nu", [0.3, 0.49, 0.499])
@pytest.mark.parametrize("confined", [False, True])
def test_uniform_compression_matches_closed_form(nu, confined):
    # lateral faces free: σ_yy = E/(1-ν²)·ε (plane strain, σ_xx = 0);
    # confined (u_x = 0 on both sides): σ_yy = (λ+2μ)·ε. Base slides (u_y = 0 only).
    height, strain = 0.01, 0.01
    mesh = _block(0.02, height, 4, 3)
    basis = fe.vector_basis(mesh)
    K = fe.stiffness(basis, E, nu)
    top = fe.dofs(basis, "top", "y")
    fixed = [fe.dofs(basis, "carcass", "y"), fe.dofs(basis, "left", "x"), top]
    if confined:
        fixed.append(fe.dofs(basis, "right", "x"))
    u = basis.zeros()
    u[top] = -strain * height
    u = solve(*condense(K, x=u, D=np.unique(np.concatenate(fixed))))
    _, pressure = fe.bonded_line_pressure(basis, K, u, "carcass")
    lam, mu = TreadSection(modulus=E, poisson_ratio=nu).lame_parameters
    expected = (lam + 2 * mu) * strain if confined else E / (1 - nu**2) * strain
    np.testing.assert_allclose(pressure, expected, rtol=1e-8)


def _cantilever_tip_deflection(element, nu):
    length, depth, load = 0.1, 0.01, 1.0  # N per unit thickness
    mesh = _block(length, depth, 40, 4)
    basis = Basis(mesh, element)
    K = fe.stiffness(basis, E, nu)

    @LinearForm
    def shear(v, w):
        return -load / depth * v[1]

    f = asm(shear, FacetBasis(mesh, element, facets="right"))
    u = solve(*condense(K, f, D=basis.get_dofs("left").all()))
    return -u[fe.dofs(basis, "right", "y")].mean()


@pytest.mark.parametrize("nu", [0.49, 0.4999])
def test_quadratic_elements_do_not_lock_at_rubber_poisson_ratio(nu):
    # Timoshenko beam in plane strain: δ = P L³/(3 E' I) + P L/(κ G A), E' = E/(1-ν²), κ = 5/6.
    # Q2 stays within 3 % (the fully clamped wall stiffens it ~2 %); bilinear Q1 locks.
    length, depth = 0.1, 0.01
    e_plane = E / (1 - nu**2)
    shear_modulus = E / (2 * (1 + nu))
    exact = length**3 / (3 * e_plane * depth**3 / 12) + length / (5 / 6 * shear_modulus * depth)
    quadratic = _cantilever_tip_deflection(fe.vector_basis(_block(1, 1, 1, 1)).elem, nu)
    bilinear = _cantilever_tip_deflection(ElementVector(ElementQuad1()), nu)
    assert quadratic == pytest.approx(exact, rel=0.03)
    assert bilinear < 0.6 * exact


def test_edge_ratio_with_undertread_is_below_one():
    # a 2 mm undertread spreads the block load: the carcass-line edge stress is lower than the centre
    result = single_block()
    assert 0.7 < result.edge_to_centre_ratio < 0.95
    assert result.edge_band == pytest.approx(0.06 * INCH)


def test_edge_ratio_of_block_bonded_at_its_root_is_near_the_paper():
    # paper Fig. 8: ~1.25 at the edge; with no undertread the square root corner concentrates stress
    root = TreadSection(undertread_depth=0.0)
    grip = single_block(root).edge_to_centre_ratio
    slip = single_block(root, grip=False).edge_to_centre_ratio
    assert 1.0 < grip < 1.25 < slip < 1.7


def test_edge_band_measure_is_mesh_converged():
    root = TreadSection(undertread_depth=0.0)
    coarse = single_block(root, element_size=0.03 * INCH).edge_to_centre_ratio
    fine = single_block(root, element_size=0.015 * INCH).edge_to_centre_ratio
    assert fine == pytest.approx(coarse, rel=0.02)


def _factor(ratio, spacing_in, **section):
    section = TreadSection(rib_ratio=ratio, groove_spacing=spacing_in * INCH, **section)
    return rib_analysis(section).rib_factor


def test_rib_factor_trends_of_the_paper():
    close = [_factor(r, 0.2) for r in (0.25, 0.5, 0.75)]
    wide = [_factor(r, 0.4) for r in (0.25, 0.5, 0.75)]
    assert np.all(np.diff(close) > 0) and np.all(np.diff(wide) > 0)  # higher rib, more stress
    assert np.all(np.array(wide) < np.array(close))  # wider spacing: lower at every ratio
    # honest linear model: below the paper's 0.95-1.0 for r >= 0.5 (paper: nonlinear, large strain)
    assert 0.55 < close[1] < close[2] < 0.9


def test_rib_factor_above_half_at_quarter_height_with_thicker_undertread():
    # paper: r = 0.25 at 0.2 in "exceeds half the average stress under contacting tread";
    # the linear model reaches it with a 0.1 in undertread (0.54), not with 0.08 in (0.48)
    assert _factor(0.25, 0.2, undertread_depth=0.1 * INCH) > 0.5
    assert 0.4 < _factor(0.25, 0.2) < 0.5


def test_stress_under_rib_falls_from_block_edge_to_rib_centre():
    result = rib_analysis(TreadSection(rib_ratio=0.5))
    # paper: "the rib stress also decreases ... from the edge of the tread to the centerline of the rib"
    x = np.linspace(0, result.node_x[1], 5)
    assert np.all(np.diff(result.carcass.at(x)) > 0)
    assert result.normalised_stress[1:].min() == pytest.approx(1.0)
    assert result.normalised_stress[0] < 1.0


def test_rib_factor_mesh_convergence_within_two_percent():
    section = TreadSection(rib_ratio=0.25)
    coarse = rib_analysis(section, element_size=0.01 * INCH).rib_factor  # the default
    fine = rib_analysis(section, element_size=0.005 * INCH).rib_factor
    assert fine == pytest.approx(coarse, rel=0.02)


def test_results_are_linear_in_the_compression():
    section = TreadSection(rib_ratio=0.5)
    small = rib_analysis(section, compression=1e-5)
    large = rib_analysis(section, compression=3e-5)
    np.testing.assert_allclose(large.node_pressure, 3 * small.node_pressure, rtol=1e-9)
    assert large.rib_factor == pytest.approx(small.rib_factor, rel=1e-9)


def test_plain_groove_on_bonded_root_carries_no_stress():
    result = rib_analysis(TreadSection(undertread_depth=0.0))
    assert result.rib_factor == 0.0


def test_rib_cell_mesh_has_nodes_on_every_line():
    section = TreadSection(rib_ratio=0.3)
    mesh = mesh_rib_cell(section, 0.03 * INCH).mesh
    ys = np.unique(mesh.p[1].round(12))
    for y in (section.undertread_depth, section.rib_top, section.contact_height):
        assert np.min(np.abs(ys - y)) < 1e-12


@pytest.mark.parametrize(
    "field", ["tread_height", "block_width", "groove_spacing", "modulus", "density"]
)
@pytest.mark.parametrize("value", [0.0, -1.0, float("nan")])
def test_non_positive_dimension_raises(field, value):
    with pytest.raises(TreadexError, match=field):
        TreadSection(**{field: value})


@pytest.mark.parametrize("value", [-0.01, 1.0, 1.5])
def test_rib_ratio_outside_half_open_unit_interval_raises(value):
    with pytest.raises(TreadexError, match=r"rib_ratio: must lie in \[0, 1\)"):
        TreadSection(rib_ratio=value)


@pytest.mark.parametrize("value", [0.0, 0.5, 0.6, -0.2])
def test_poisson_ratio_outside_open_interval_raises(value):
    with pytest.raises(TreadexError, match=r"poisson_ratio: must lie in \(0, 0.5\)"):
        TreadSection(poisson_ratio=value)


def test_negative_undertread_and_bad_mesh_size_raise():
    with pytest.raises(TreadexError, match="undertread_depth"):
        TreadSection(undertread_depth=-1e-3)
    with pytest.raises(TreadexError, match="element_size"):
        rib_analysis(TreadSection(), element_size=0.0)
    with pytest.raises(TreadexError, match="section"):
        rib_analysis("tread")
    with pytest.raises(TreadexError, match="edge_band"):
        single_block(edge_band=1.0)


def test_section_is_frozen():
    section = TreadSection()
    with pytest.raises(dataclasses.FrozenInstanceError):
        section.tread_height = 1.0


@given(
    a=st.floats(-10, 10), b=st.floats(-10, 10), c=st.floats(-10, 10),
    facets=st.integers(1, 6), start=st.floats(-1, 1),
)
def test_carcass_trace_helpers_are_exact_for_quadratics(a, b, c, facets, start):
    nodes = start + np.sort(np.concatenate([np.arange(facets + 1.0), np.arange(facets) + 0.5]))
    quadratic = lambda x: a * x**2 + b * x + c  # noqa: E731
    x = np.linspace(nodes[0], nodes[-1], 11)
    np.testing.assert_allclose(fe.piecewise_quadratic(nodes, quadratic(nodes), x), quadratic(x), atol=1e-9)
    stop = nodes[-1]
    exact = a * (stop**3 - start**3) / 3 + b * (stop**2 - start**2) / 2 + c * (stop - start)
    integral = fe.integrate_piecewise_quadratic(nodes, quadratic(nodes), start, stop)
    assert integral == pytest.approx(exact, abs=1e-9)


@settings(max_examples=5)
@given(
    ratio=st.floats(0.05, 0.9),
    spacing_in=st.floats(0.15, 0.5),  # narrower grooves hold < 6 elements of the default mesh
    undertread_in=st.floats(0.0, 0.2),
)
def test_rib_factor_is_a_fraction_that_rises_with_the_rib(ratio, spacing_in, undertread_in):
    section = TreadSection(
        rib_ratio=ratio, groove_spacing=spacing_in * INCH, undertread_depth=undertread_in * INCH
    )
    higher = dataclasses.replace(section, rib_ratio=min(ratio + 0.09, 0.99))
    low = rib_analysis(section).rib_factor
    high = rib_analysis(higher).rib_factor
    assert 0.0 < low < high < 1.0


def test_stress_field_agrees_with_the_carcass_line():
    result = rib_analysis(TreadSection(rib_ratio=0.5), element_size=0.02 * INCH, field=True)
    field = result.field
    assert field.vertices.shape[1] == field.pressure.size == field.displacement.shape[1]
    on_carcass = np.isclose(field.vertices[1], 0.0)
    x = field.vertices[0, on_carcass]
    # L2 projection and consistent traction differ by the discretisation only
    scale = result.mean_contact_pressure
    np.testing.assert_allclose(field.pressure[on_carcass], result.carcass.at(x), atol=0.05 * scale)
    top = np.isclose(field.vertices[1], TreadSection().contact_height) & (field.vertices[0] > result.node_x[1])
    np.testing.assert_allclose(field.displacement[1, top], -result.carcass.compression)
    assert rib_analysis(TreadSection(rib_ratio=0.5), element_size=0.02 * INCH).field is None
