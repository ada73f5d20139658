"""Plane-strain linear elasticity on scikit-fem: assembly and stress recovery.

Locking choice: displacement-based biquadratic (9-node Lagrange, ``ElementQuad2``)
quadrilaterals with full 3x3 Gauss integration. Quadratic elements do not lock
volumetrically at ν = 0.49 (λ/μ = 50), the treadex default; they are verified
against closed forms (homogeneous plane-strain compression, a plane-strain
cantilever and a clamped-free bar) in the tests. For ν → 0.5 a mixed u-p
formulation would be needed; it is not offered.

Stresses on a bonded boundary are recovered from the reaction forces with the
boundary mass matrix (variationally consistent tractions), which is exact for
a uniform state and insensitive to pressure oscillations; stresses at interior
points use the L2 projection of σ_yy onto the scalar Q2 space.
"""

import numpy as np


def vector_basis(mesh):
    """Vector Q2 basis of a quadrilateral mesh."""
    from skfem import Basis, ElementQuad2, ElementVector

    return Basis(mesh, ElementVector(ElementQuad2()))


def stiffness(basis, modulus, poisson_ratio):
    """Plane-strain stiffness matrix K [N/m per unit thickness]."""
    from skfem import BilinearForm, asm
    from skfem.models.elasticity import lame_parameters

    lam, mu = lame_parameters(modulus, poisson_ratio)

    # σ(u):ε(v) written out; same form as skfem.models.elasticity.linear_elasticity, ~3x faster
    @BilinearForm
    def form(u, v, w):
        du, dv = u.grad, v.grad
        shear = (du[0, 1] + du[1, 0]) * (dv[0, 1] + dv[1, 0])
        normal = du[0, 0] * dv[0, 0] + du[1, 1] * dv[1, 1]
        return lam * (du[0, 0] + du[1, 1]) * (dv[0, 0] + dv[1, 1]) + mu * (2 * normal + shear)

    return asm(form, basis).tocsr()


def mass(basis, density):
    """Consistent mass matrix M [kg per unit thickness]."""
    from skfem import BilinearForm, asm
    from skfem.helpers import dot

    @BilinearForm
    def form(u, v, w):
        return density * dot(u, v)

    return asm(form, basis).tocsr()


def dofs(basis, boundary, component):
    """Global DOFs of one displacement component (``"x"`` or ``"y"``) on a boundary."""
    return basis.get_dofs(boundary).all("u^1" if component == "x" else "u^2")


def boundary_load(basis, facets):
    """Nodal forces of a unit downward pressure on ``facets`` [N per Pa per unit thickness]."""
    from skfem import FacetBasis, LinearForm, asm

    @LinearForm
    def form(v, w):
        return -v[1]

    return asm(form, FacetBasis(basis.mesh, basis.elem, facets=facets))


def bonded_line_pressure(basis, stiffness_matrix, displacement, boundary="carcass"):
    """Compressive normal traction −σ_yy along a bonded horizontal boundary [Pa].

    Solves ``M_b p = R_y`` with the boundary mass matrix ``M_b`` and the
    vertical reaction forces ``R = K u`` of the clamped DOFs.

    Returns
    -------
    x : numpy.ndarray
        Sorted x of the boundary DOFs (vertices and edge midpoints) [m].
    pressure : numpy.ndarray
        Pressure at those points, compression positive [Pa].
    """
    from scipy.sparse.linalg import spsolve
    from skfem import BilinearForm, FacetBasis, asm
    from skfem.helpers import dot

    @BilinearForm
    def boundary_mass(u, v, w):
        return dot(u, v)

    facet_basis = FacetBasis(basis.mesh, basis.elem, facets=boundary)
    matrix = asm(boundary_mass, facet_basis).tocsr()
    iy = dofs(basis, boundary, "y")
    reactions = stiffness_matrix @ displacement
    pressure = spsolve(matrix[iy][:, iy].tocsc(), reactions[iy])
    x = basis.doflocs[0, iy]
    order = np.argsort(x)
    return x[order], pressure[order]


def piecewise_quadratic(x_nodes, values, x):
    """Evaluate a continuous piecewise-quadratic trace (vertex, midpoint, vertex, ...) at x."""
    x = np.atleast_1d(np.asarray(x, dtype=float))
    facets = (len(x_nodes) - 1) // 2
    k = np.clip(np.searchsorted(x_nodes[2::2], x, side="left"), 0, facets - 1)
    x0, x1, x2 = x_nodes[2 * k], x_nodes[2 * k + 1], x_nodes[2 * k + 2]
    y0, y1, y2 = values[2 * k], values[2 * k + 1], values[2 * k + 2]
    l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2))
    l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2))
    l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1))
    return y0 * l0 + y1 * l1 + y2 * l2


def integrate_piecewise_quadratic(x_nodes, values, start, stop):
    """∫ of the trace from ``start`` to ``stop`` (both mesh vertices), by Simpson's rule."""
    x0, x2 = x_nodes[0:-1:2], x_nodes[2::2]
    inside = (x0 >= start - 1e-12) & (x2 <= stop + 1e-12)
    y0, y1, y2 = values[0:-1:2], values[1::2], values[2::2]
    return float(np.sum(((x2 - x0) * (y0 + 4 * y1 + y2) / 6)[inside]))


def _stress_projection(basis, modulus, poisson_ratio):
    """Scalar Q2 basis, coupling B (scalar × vector) with ``B u`` = ∫ −σ_yy φ, and the LU of its mass."""
    from scipy.sparse.linalg import splu
    from skfem import Basis, BilinearForm, ElementQuad2, asm
    from skfem.models.elasticity import lame_parameters

    lam, mu = lame_parameters(modulus, poisson_ratio)
    scalar = Basis(basis.mesh, ElementQuad2(), quadrature=basis.quadrature)

    @BilinearForm
    def stress_yy(u, v, w):
        grad = u.grad
        return -(lam * (grad[0, 0] + grad[1, 1]) + 2 * mu * grad[1, 1]) * v

    @BilinearForm
    def scalar_mass(u, v, w):
        return u * v

    coupling = asm(stress_yy, basis, scalar).tocsr()
    projection = splu(asm(scalar_mass, scalar).tocsc(), permc_spec="MMD_AT_PLUS_A")
    return scalar, coupling, projection


def vertical_stress_at_vertices(basis, modulus, poisson_ratio, displacement):
    """L2-projected compressive −σ_yy at the mesh vertices [Pa]."""
    scalar, coupling, projection = _stress_projection(basis, modulus, poisson_ratio)
    return projection.solve(coupling @ displacement)[scalar.nodal_dofs[0]]


def vertical_stress_operator(basis, modulus, poisson_ratio, points):
    """Dense matrix S with ``S @ u`` = compressive −σ_yy at ``points`` (2, n) [Pa per m].

    σ_yy is L2-projected onto the scalar Q2 space and then evaluated at the points.
    """
    scalar, coupling, projection = _stress_projection(basis, modulus, poisson_ratio)
    probes = scalar.probes(np.asarray(points, dtype=float)).toarray()
    weights = projection.solve(probes.T)  # M symmetric: (M^-1 P^T)
    return np.asarray(coupling.T @ weights).T
