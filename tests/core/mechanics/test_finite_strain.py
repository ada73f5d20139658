"""Finite-strain tread block with friction (issue 25 point 3): the five verifications.

Expected values come from closed forms (homogeneous finite plane-strain compression of a neo-Hookean
block, Hertz's line contact a = sqrt(4PR/(πE*))), from the linear FE of
:mod:`core.mechanics.fe_static` (the small-strain limit) and from finite differences of the energy.
Coarse meshes and module-scoped fixtures keep the suite fast.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from skfem import Basis, ElementQuad2, ElementVector, MeshQuad

from core.errors import TreadexError
from core.mechanics import fe_static
from core.mechanics import finite_strain as fs
from core.mechanics.contact_friction import road_contact
from core.mechanics.hyperelastic import energy_density, rubber, stress_and_tangent
from core.mechanics.section import TreadSection
from core.units import INCH

E, NU = 3.585e6, 0.49
COARSE = 0.04 * INCH
FRICTIONS = (math.inf, 1.0, 0.6, 0.3, 0.0)


@pytest.mark.parametrize("model, share", [("neo-hookean", 0.0), ("mooney-rivlin", 0.3)])
def test_stress_and_tangent_are_derivatives_of_the_energy(model, share):
    material = rubber(E, 0.45, model, share)
    rng = np.random.default_rng(1)
    F = np.eye(2)[:, :, None] + 0.2 * rng.standard_normal((2, 2, 4))
    p = 1e5 * rng.standard_normal(4)
    P, A, G, _ = stress_and_tangent(material, F, p)
    h = 1e-6
    for k in range(2):
        for ell in range(2):
            dF = np.zeros_like(F)
            dF[k, ell] = h
            dpsi = (energy_density(material, F + dF, p) - energy_density(material, F - dF, p)) / (2 * h)
            np.testing.assert_allclose(dpsi, P[k, ell], atol=1e-6 * np.abs(P).max())
            dP = (stress_and_tangent(material, F + dF, p)[0] - stress_and_tangent(material, F - dF, p)[0]) / (2 * h)
            np.testing.assert_allclose(dP, A[:, :, k, ell], atol=1e-6 * np.abs(A).max())
    dP = (stress_and_tangent(material, F, p + 1.0)[0] - stress_and_tangent(material, F, p - 1.0)[0]) / 2
    np.testing.assert_allclose(dP, G, atol=1e-8)


def test_rubber_is_stress_free_at_rest_and_hookean_at_small_strain():
    material = rubber(E, NU, "mooney-rivlin", 0.4)
    P, A, _, _ = stress_and_tangent(material, np.eye(2)[:, :, None], np.zeros(1))
    assert np.abs(P).max() < 1e-9 * E
    lam, mu = TreadSection(modulus=E, poisson_ratio=NU).lame_parameters
    # with p eliminated (p = bulk_lame·(J-1)): A + bulk_lame·J F⁻ᵀ⊗F⁻ᵀ is Hooke's tensor at F = I, with the
    # compound's own λ and μ (bulk_lame = λ - 4C₀₁ makes up for the volumetric part of I₂)
    hooke = A[..., 0] + material.bulk_lame * np.einsum("ij,kl->ijkl", np.eye(2), np.eye(2))
    eye = np.eye(2)
    expected = (lam * np.einsum("ij,kl->ijkl", eye, eye)
                + mu * (np.einsum("ik,jl->ijkl", eye, eye) + np.einsum("il,jk->ijkl", eye, eye)))
    np.testing.assert_allclose(hooke, expected, atol=1e-9 * E)


def _distorted_block(width, height, nx, ny, seed=3):
    mesh = MeshQuad.init_tensor(np.linspace(0, width, nx + 1), np.linspace(0, height, ny + 1))
    p = mesh.p.copy()
    inside = (p[0] > 1e-12) & (p[0] < width - 1e-12) & (p[1] > 1e-12) & (p[1] < height - 1e-12)
    rng = np.random.default_rng(seed)
    p[:, inside] += 0.25 * rng.uniform(-1, 1, (2, inside.sum())) * np.array([[width / nx], [height / ny]])
    return MeshQuad(p, mesh.t).with_boundaries({
        "base": lambda x: np.isclose(x[1], 0), "top": lambda x: np.isclose(x[1], height),
        "left": lambda x: np.isclose(x[0], 0), "right": lambda x: np.isclose(x[0], width)})


def test_patch_test_reproduces_a_homogeneous_finite_deformation_on_a_distorted_mesh():
    mesh = _distorted_block(0.02, 0.01, 4, 3)
    material = rubber(E, NU, "mooney-rivlin", 0.3)
    F = np.array([[1.08, 0.05], [-0.03, 0.9]])
    basis = Basis(mesh, ElementVector(ElementQuad2()))  # the numbering solve_contact uses
    component = np.zeros(basis.N, dtype=int)
    for dofs in (basis.nodal_dofs, basis.facet_dofs, basis.interior_dofs):
        component[dofs[1]] = 1
    exact = ((F - np.eye(2)) @ basis.doflocs)[component, np.arange(basis.N)]
    boundary = basis.get_dofs().all()
    solution = fs.solve_contact(mesh, material, constraints=[("base", "all"), ("top", "all"), ("left", "all"),
                                                             ("right", "all")],
                                contact=None, steps=2, prescribed=(boundary, exact[boundary]))
    np.testing.assert_allclose(solution.displacement, exact, atol=1e-9 * np.abs(exact).max())
    J = np.linalg.det(F)
    np.testing.assert_allclose(solution.pressure_field, material.bulk_lame * (J - 1), rtol=1e-8)


def test_contact_patch_test_matches_finite_plane_strain_compression():
    # laterally free block on a frictionless base, frictionless road: homogeneous F = diag(a, b) with
    # P_xx = 0, so the road pressure is uniform and equal to −P_yy of the closed form at the measured b
    height, indentation = 0.01, 0.12 * 0.01
    mesh = _distorted_block(0.02, height, 4, 3)
    material = rubber(E, NU)
    solution = fs.solve_contact(mesh, material, constraints=[("base", "y"), ("left", "x")], contact="top",
                                indentation=indentation, friction=0.0, steps=3)
    top = solution.basis.get_dofs("top").all("u^2")
    b = 1 + solution.displacement[top].mean() / height
    mu, lam = material.shear_modulus, material.bulk_lame

    def lateral(a):
        J = a * b
        return mu * a + (lam * (J - 1) * J - mu) / a

    a = brentq(lateral, 0.9, 1.5)
    J = a * b
    expected = -(mu * b + (lam * (J - 1) * J - mu) / b)
    np.testing.assert_allclose(solution.contact_normal, expected, rtol=1e-7)
    np.testing.assert_allclose(solution.displacement[top], (b - 1) * height, rtol=1e-8)
    assert expected > 0.1 * E  # 12 % compression, far from the linear range


def _annulus(radius, fine, fine_length):
    """Quarter annulus R/2 <= r <= R, graded to the top (x = 0, y = R); sizes relative to R."""
    def graded(length, coarse, growth=1.3):
        nodes, size = [0.0], fine
        while nodes[-1] < fine_length:
            nodes.append(nodes[-1] + fine)
        while nodes[-1] < length:
            size = min(size * growth, coarse)
            nodes.append(nodes[-1] + size)
        nodes = np.array(nodes)
        return nodes * length / nodes[-1]

    r = np.sort(radius - radius * graded(0.5, 0.08))
    theta = np.sort(np.pi / 2 - graded(np.pi / 2, 0.15))
    mesh = MeshQuad.init_tensor(r, theta)
    mesh = MeshQuad(np.array([mesh.p[0] * np.cos(mesh.p[1]), mesh.p[0] * np.sin(mesh.p[1])]), mesh.t)
    gap = 1e-4 * radius  # chord midpoints lie inside the arc
    return mesh.with_boundaries({
        "contact": lambda x: (np.hypot(x[0], x[1]) > radius - gap) & (x[0] < 0.3 * radius),
        "symmetry": lambda x: np.abs(x[0]) < 1e-9 * radius,
        "inner": lambda x: np.hypot(x[0], x[1]) < radius / 2 + gap,
        "bottom": lambda x: np.abs(x[1]) < 1e-9 * radius})


def test_hertz_line_contact_half_width():
    # a rubber cylinder (half of it, about x = 0) pressed on the rigid plane: plane-strain Hertz
    # a = sqrt(4PR/(πE*)), E* = E/(1-ν²), with P the load per unit length of the whole cylinder;
    # the elliptic pressure p0·sqrt(1 - x²/a²) has ∫p x² / ∫p = a²/4
    radius = 0.05
    mesh = _annulus(radius, 0.008, 0.05)
    solution = fs.solve_contact(mesh, rubber(E, NU), constraints=[("inner", "all"), ("symmetry", "x"),
                                                                   ("bottom", "y")],
                                road_y0=radius, indentation=1e-3 * radius, friction=0.0, steps=2)
    load = 2 * solution.steps[-1].road_force
    hertz = math.sqrt(4 * load * radius / (math.pi * E / (1 - NU**2)))
    assert 0.01 < hertz / radius < 0.05  # a small load
    w = solution.contact_weights * solution.contact_normal
    measured = 2 * math.sqrt(np.sum(w * solution.contact_current_x**2) / np.sum(w))
    assert measured == pytest.approx(hertz, rel=0.03)


@pytest.fixture(scope="module")
def small_strain():
    """Finite-strain and linear FE at 1e-4 compression, default mesh, grip (μ = ∞) and slip (μ = 0)."""
    cases = {}
    for depth in (0.08, 0.0):
        section = TreadSection(undertread_depth=depth * INCH)
        for friction, grip in ((1e3, True), (0.0, False)):
            linear = fe_static.single_block(section, grip=grip, compression=1e-4 * section.tread_height)
            finite = fs.single_block(section, compression=1e-4, friction=friction, steps=1)
            cases[depth, grip] = linear, finite
    return cases


@pytest.mark.parametrize("depth", [0.08, 0.0])
@pytest.mark.parametrize("grip", [True, False])
def test_small_strain_limit_is_the_linear_model(small_strain, depth, grip):
    # μ = 0 gives the slip result, a large μ the grip result
    linear, finite = small_strain[depth, grip]
    assert finite.result.edge_to_centre_ratio == pytest.approx(linear.edge_to_centre_ratio, rel=5e-3)
    np.testing.assert_allclose(finite.result.carcass.x, linear.carcass.x, atol=1e-12)
    assert finite.result.centre_pressure == pytest.approx(linear.centre_pressure, rel=5e-3)
    # d = 0: the bonded square corner is singular, where the two discretisations differ 0.66 %
    assert finite.result.edge_pressure == pytest.approx(linear.edge_pressure, rel=5e-3 if depth else 1e-2)
    span = (0.0, linear.carcass.x[-1])
    assert finite.result.carcass.mean(*span) == pytest.approx(linear.carcass.mean(*span), rel=5e-3)
    # pointwise away from the block edge (with d = 0 its corner is singular, its nodal value unbounded)
    inner = linear.carcass.x < linear.block_edge_x - linear.edge_band
    difference = np.abs(finite.result.carcass.pressure - linear.carcass.pressure)[inner]
    assert difference.max() < 1e-2 * linear.centre_pressure  # 0.72 % at most, beside the edge band


@pytest.fixture(scope="module")
def friction_sweep():
    """Fig. 8 block, undertread 0.08 in, 10 % compression, coarse mesh, over the μ list."""
    section = TreadSection()
    return {mu: fs.single_block(section, element_size=COARSE, compression=0.1, friction=mu) for mu in FRICTIONS}


def test_edge_ratio_rises_from_grip_to_slip_as_friction_falls(friction_sweep):
    ratios = [friction_sweep[mu].result.edge_to_centre_ratio for mu in FRICTIONS]
    assert all(b >= a - 1e-6 for a, b in zip(ratios, ratios[1:]))
    assert ratios[-1] > ratios[0] + 0.2
    slip = [friction_sweep[mu].steps[-1].slip_fraction for mu in FRICTIONS]
    assert slip[0] == 0 and slip[-1] == 1 and all(b >= a for a, b in zip(slip, slip[1:]))


def test_large_friction_is_the_grip_result(friction_sweep):
    large = fs.single_block(TreadSection(), element_size=COARSE, compression=0.1, friction=1e3)
    assert large.steps[-1].slip_fraction == 0
    np.testing.assert_allclose(large.result.carcass.pressure, friction_sweep[math.inf].result.carcass.pressure,
                               rtol=1e-9)


@pytest.mark.parametrize("mu", FRICTIONS)
def test_reaction_balance_at_every_load_step(friction_sweep, mu):
    steps = friction_sweep[mu].steps
    assert len(steps) >= 4 and steps[-1].indentation == pytest.approx(0.1 * TreadSection().tread_height)
    for step in steps:
        assert abs(step.road_force - step.base_reaction) < 1e-6 * step.road_force
        assert step.max_penetration < 5e-3 * step.indentation  # the penalty error, largest at the edge
    forces = [step.road_force for step in steps]
    assert all(b > a for a, b in zip(forces, forces[1:]))


def test_coulomb_return_mapping():
    x = np.array([0.0, 1e-6, -1e-6, 0.0])
    state = road_contact(x, np.array([1e-6, 1e-6, 1e-6, -1e-6]), 0.0, np.zeros(4), np.zeros(4), 0.5, 1e9, 1e9)
    np.testing.assert_allclose(state.normal, [1e3, 1e3, 1e3, 0.0])
    np.testing.assert_allclose(state.tangential, [0.0, 500.0, -500.0, 0.0])  # trial ±1e3 > μ t_N: slip
    assert state.slipping.tolist() == [False, True, True, False]
    stick = road_contact(x, np.full(4, 1e-6), 0.0, np.zeros(4), np.zeros(4), math.inf, 1e9, 1e9)
    np.testing.assert_allclose(stick.tangential, [0.0, 1e3, -1e3, 0.0])


@pytest.mark.parametrize("kwargs, match", [({"friction": -0.1}, "friction"), ({"compression": 0.6}, "compression"),
                                           ({"compression": 0.0}, "compression"), ({"friction": "grip"}, "friction")])
def test_bad_input_is_refused(kwargs, match):
    with pytest.raises(TreadexError, match=match):
        fs.single_block(TreadSection(), element_size=COARSE, **kwargs)


def test_stress_field_of_a_small_compression_is_the_linear_field():
    section = TreadSection(rib_ratio=0.5)
    finite = fs.rib_analysis(section, COARSE, compression=1e-4, friction=1e3, steps=1, field=True).result.field
    linear = fe_static.rib_analysis(section, COARSE, compression=1e-4 * section.tread_height, field=True).field
    np.testing.assert_allclose(finite.vertices, linear.vertices)
    # the two differ at the re-entrant rib/block corners (singular, and the mixed pressure is smoother there)
    difference = np.abs(finite.pressure - linear.pressure)
    assert np.percentile(difference, 90) < 0.05 * np.abs(linear.pressure).max()
    np.testing.assert_allclose(finite.displacement, linear.displacement, atol=0.05 * np.abs(linear.displacement).max())


def test_a_frozen_status_is_kept_by_the_return_mapping():
    x, y = np.array([1e-7, 1e-6]), np.full(2, 1e-6)
    free = road_contact(x, y, 0.0, np.zeros(2), np.zeros(2), 0.5, 1e9, 1e9)
    assert free.slipping.tolist() == [False, True]
    frozen = road_contact(x, y, 0.0, np.zeros(2), np.zeros(2), 0.5, 1e9, 1e9,
                          frozen=(np.array([True, False]), np.array([-1.0, 1.0])))
    assert frozen.slipping.tolist() == [True, False]
    np.testing.assert_allclose(frozen.tangential, [-500.0, 1e3])  # slides against the kept direction; sticks


@pytest.mark.parametrize("mu, depth", [(0.6, 0.08), (0.3, 0.0)])
def test_newton_converges_through_the_slip_front_at_20_percent(mu, depth):
    # these two cycled between stick and slip, or inverted elements, with full Newton steps (nan in the tables)
    result = fs.single_block(TreadSection(undertread_depth=depth * INCH), element_size=COARSE, compression=0.2,
                             friction=mu)
    for step in result.steps:
        assert abs(step.road_force - step.base_reaction) < 1e-6 * step.road_force
        assert step.iterations < fs.NEWTON_ITERATIONS
    solution = result.solution
    cone = mu * solution.contact_normal
    assert np.all(np.abs(solution.contact_tangential) <= cone * (1 + fs.CONE_TOLERANCE) + 1e-9 * cone.max())
    assert 0 < result.steps[-1].slip_fraction < 1
