"""Finite-strain fast paths against their references: the tangent against scikit-fem, the solve against spsolve."""

import numpy as np
import pytest
from skfem import Basis, BilinearForm, ElementQuad1, ElementQuad2, ElementVector, MeshQuad, asm

from core.mechanics._mixed_assembly import MixedTangent
from core.mechanics.hyperelastic import rubber, stress_and_tangent


@BilinearForm
def reference_uu(du, v, w):
    return np.einsum("ijkl...,kl...,ij...", np.asarray(w.A), du.grad, v.grad)


@BilinearForm
def reference_up(dp, v, w):
    return np.einsum("ij...,ij...", np.asarray(w.G), v.grad) * dp


@pytest.mark.parametrize("model, share", [("neo-hookean", 0.0), ("mooney-rivlin", 0.3)])
def test_the_blocks_equal_scikit_fem_on_a_distorted_deformed_mesh(model, share):
    mesh = MeshQuad.init_tensor(np.linspace(0, 2e-3, 4), np.linspace(0, 1e-3, 3))
    rng = np.random.default_rng(3)
    mesh = MeshQuad(mesh.p + rng.uniform(-1e-4, 1e-4, mesh.p.shape) * (mesh.p > 0) * (mesh.p < 1e-3), mesh.t)
    ub = Basis(mesh, ElementVector(ElementQuad2()), intorder=4)
    pb = Basis(mesh, ElementQuad1(), quadrature=ub.quadrature)
    u = rng.uniform(-5e-5, 5e-5, ub.N)  # a general finite deformation (strains of some 10 %)
    p = rng.uniform(-1e5, 1e5, pb.N)
    F = ub.interpolate(u).grad + np.eye(2)[:, :, None, None]
    _, A, G, J = stress_and_tangent(rubber(3.6e6, 0.49, model, share), np.asarray(F), np.asarray(pb.interpolate(p)))
    assert np.all(J > 0)
    assembly = MixedTangent(ub, pb)
    expected_uu, expected_up = asm(reference_uu, ub, A=A).toarray(), asm(reference_up, pb, ub, G=G).toarray()
    np.testing.assert_allclose(assembly.displacement_block(A).toarray(), expected_uu,
                               atol=1e-12 * np.abs(expected_uu).max())
    np.testing.assert_allclose(assembly.coupling_block(G).toarray(), expected_up,
                               atol=1e-12 * np.abs(expected_up).max())
    assert np.abs(expected_uu - expected_uu.T).max() < 1e-9 * np.abs(expected_uu).max()  # A has major symmetry


def test_the_symmetric_mode_solve_equals_the_default_solve_and_falls_back_where_it_cannot_pivot():
    from scipy.sparse import bmat, csc_matrix
    from scipy.sparse import random as sparse_random
    from scipy.sparse.linalg import spsolve

    from core.mechanics.finite_strain import _linear_solve

    rng = np.random.default_rng(5)
    stiff = sparse_random(40, 40, density=0.1, random_state=rng)
    stiff = stiff @ stiff.T + 40 * np.eye(40)
    coupling = sparse_random(40, 10, density=0.2, random_state=rng)
    saddle = csc_matrix(bmat([[stiff, coupling], [coupling.T, -1e-3 * np.eye(10)]]))  # the mixed tangent's shape
    b = rng.standard_normal(50)
    np.testing.assert_allclose(_linear_solve(saddle, b), spsolve(saddle, b), rtol=1e-9, atol=1e-12)
    swap = csc_matrix(np.array([[0.0, 1.0], [1.0, 0.0]]))  # a zero pivot without row exchanges
    np.testing.assert_allclose(_linear_solve(swap, np.array([2.0, 3.0])), [3.0, 2.0])
