"""Finite-strain plane-strain FE of tread sections pressed by a rigid road with Coulomb friction.

The paper's NIKE2D model of Fig. 8-11 had finite deformation and a sliding interface; this module
computes the same: a total-Lagrangian, mixed u-p formulation of near-incompressible rubber
(:mod:`core.mechanics.hyperelastic`: compressible neo-Hookean or Mooney-Rivlin) in contact with a rigid
flat road by penalty with a Coulomb return mapping (:mod:`core.mechanics.contact_friction`).

Discrete problem (SI, per unit thickness): find the displacement u [m] (vector Q2, 9-node
quadrilaterals, the meshes of :mod:`core.mechanics.section`) and the pressure field p [Pa]
(continuous Q1: the Taylor-Hood pair Q2/Q1, inf-sup stable, so free of volumetric locking as
ν → 0.5) such that for all test functions (v, q)

.. math::

    \\int_\\Omega P(F, p) : \\nabla v \\, dX
    + \\int_{\\Gamma_c} (t_N v_y + t_T v_x) \\, dS = 0, \\qquad
    \\int_\\Omega \\left(J - 1 - \\frac{p}{\\lambda}\\right) q \\, dX = 0,

over the reference domain Ω with its contact boundary Γ_c (block tops), with the carcass line
bonded (u = 0) and u_x = 0 on symmetry lines. The road y_road = y_c − δ descends in load steps to
δ = compression × H (default 10 % of the tread height H); each step is solved by Newton-Raphson
with the consistent tangent (quadratic convergence in stick and in slip) and a backtracking line search
on the residual norm (a full step across a change of the contact set can invert elements at the bulging
edge), committing the friction history after convergence. The carcass-line stress is the vertical
reaction turned into a traction with the boundary mass matrix, as in the linear model
(:mod:`core.mechanics.plane_strain`); the bonded line does not stretch, so that nominal traction is
the Cauchy traction there.

At small compression the model is the linear one: the tests hold its edge ratio and carcass
stresses to :mod:`core.mechanics.fe_static` within 0.5 % for μ = ∞ (grip) and μ = 0 (slip).

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation Mechanism",
   Transportation Research Record (:mod:`core.paper`), Fig. 8-11 (NIKE2D, sliding interface).
.. [2] J. Bonet, R. D. Wood, *Nonlinear Continuum Mechanics for Finite Element Analysis*, 2nd ed.,
   Cambridge 2008, ch. 8-9 (total Lagrangian Newton-Raphson, mixed u-p).
.. [3] P. Wriggers, *Computational Contact Mechanics*, 2nd ed., Springer 2006.
"""

import math
from dataclasses import dataclass

import numpy as np

from .._checks import positive_scalar
from ..errors import TreadexError
from ._mixed_assembly import MixedTangent
from .contact_friction import friction_coefficient, road_contact
from .fe_static import (
    EDGE_BAND,
    STATIC_ELEMENT_SIZE,
    CarcassLineStress,
    RibResult,
    SingleBlockResult,
    StressField,
    rib_nodes,
)
from .hyperelastic import rubber, stress_and_tangent
from .section import TreadSection, mesh_block_on_base, mesh_rib_cell

#: Default compression: the road's displacement over the tread height [-].
DEFAULT_COMPRESSION = 0.10
#: Normal penalty ε_N = PENALTY_FACTOR · 3μ / h [Pa/m] (3μ ≈ E): the penetration is about
#: h/(PENALTY_FACTOR · H) of the compression away from corners, at most 0.12 % at the block edge
#: of the coarse 0.04 in mesh.
PENALTY_FACTOR = 1e3
#: Newton tolerance on the free-DOF residual, relative to the largest nodal force [-]; round-off holds
#: it near 1e-9 (the penalty and λ/μ = 50 condition the tangent).
NEWTON_TOLERANCE = 1e-7
#: Newton iterations before a load step is halved.
NEWTON_ITERATIONS = 25
#: Largest residual of the fast linear solve, relative to the right-hand side, before the default one is used [-].
SOLVE_TOLERANCE = 1e-10
#: Step lengths tried by the backtracking line search of each Newton update, longest first [-].
LINE_SEARCH = (1.0, 0.5, 0.25, 0.125, 0.0625)
#: Iterations after which a cycling stick/slip status is frozen, and the share of the largest friction traction
#: by which a frozen stick point may then exceed Coulomb's cone μ t_N [-].
FREEZE_AFTER = 10
CONE_TOLERANCE = 0.02
#: Tangential penalty over the normal one: a full share (1) makes Newton cycle between stick and slip
#: at the slip front; 0.03 converges over μ = 0.3-1 and keeps the small-strain grip result within
#: 0.5 % of the linear no-slip model (tests).
TANGENTIAL_SHARE = 0.03
#: Quadrature order: 3 × 3 Gauss points, full integration of Q2 on rectangles.
QUADRATURE_ORDER = 4


@dataclass(frozen=True)
class LoadStep:
    """One converged load step (per unit thickness, SI)."""

    indentation: float  #: road displacement δ [m]
    road_force: float  #: vertical force of the road on the body, downward positive [N/m]
    road_shear: float  #: horizontal force of the road on the body [N/m]
    base_reaction: float  #: vertical reaction of the Dirichlet boundaries, upward positive [N/m]
    iterations: int  #: Newton iterations
    residual: float  #: final free-DOF residual over the largest nodal force [-]
    max_penetration: float  #: largest penetration into the road [m]
    slip_fraction: float  #: share of the contact length that slides [-]
    cone_violation: float = 0.0  #: stick traction beyond μ t_N over the largest μ t_N, if the status was frozen [-]


@dataclass(frozen=True)
class ContactSolution:
    """A converged finite-strain solution: fields, bases and the load-step log."""

    basis: object  #: vector Q2 basis
    pressure_basis: object  #: scalar Q1 basis of p
    displacement: np.ndarray  #: u DOFs [m]
    pressure_field: np.ndarray  #: p DOFs [Pa]
    internal_force: np.ndarray  #: f_int = ∫ P : ∇φ [N/m] (the reactions at Dirichlet DOFs)
    steps: tuple  #: :class:`LoadStep` per converged step
    contact_x: np.ndarray  #: reference x of the contact quadrature points [m]
    contact_current_x: np.ndarray  #: their current x [m]
    contact_weights: np.ndarray  #: reference length weights of those points [m]
    contact_normal: np.ndarray  #: t_N at them [Pa]
    contact_tangential: np.ndarray  #: t_T at them [Pa]


def _elements(mesh):
    from skfem import ElementQuad1, ElementQuad2, ElementTriP1, ElementTriP2, ElementVector, MeshTri

    if isinstance(mesh, MeshTri):
        return ElementVector(ElementTriP2()), ElementTriP1()
    return ElementVector(ElementQuad2()), ElementQuad1()


def _dirichlet(basis, constraints):
    parts = []
    for boundary, component in constraints:
        dofs = basis.get_dofs(boundary)
        parts.append(dofs.all() if component == "all" else dofs.all("u^1" if component == "x" else "u^2"))
    return np.unique(np.concatenate(parts)) if parts else np.zeros(0, dtype=int)


def _linear_solve(K, b):
    """K⁻¹ b: SuperLU in symmetric mode (the tangent's pattern is symmetric, its diagonal non-zero), some 3 times
    faster than the default column ordering; its residual is checked and the default solve taken if it is poor."""
    from scipy.sparse.linalg import splu, spsolve

    try:
        x = splu(K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}).solve(b)
        if np.all(np.isfinite(x)) and np.abs(K @ x - b).max() <= SOLVE_TOLERANCE * np.abs(b).max():
            return x
    except RuntimeError:  # a zero pivot
        pass
    return spsolve(K, b)


def _merit(R, f_vol, free, nu_, scale, cell_volume):
    """Newton's merit: the 2-norm of the free force residual over ``scale`` and of the volume errors [-]."""
    forces = R[free[free < nu_]] / scale
    return math.sqrt(float(forces @ forces) + float(np.sum((f_vol / cell_volume) ** 2)))


def solve_contact(mesh, material, *, constraints, contact="contact", road_y0=None, indentation=0.0,
                  friction=math.inf, steps=5, penalty=None, prescribed=None):
    """Finite-strain mixed u-p equilibrium with a rigid road descending by load steps.

    Parameters
    ----------
    mesh : skfem.Mesh
        Reference mesh (quadrilaterals: Q2/Q1; triangles: P2/P1).
    material : core.mechanics.hyperelastic.Rubber
        Energy constants [Pa].
    constraints : sequence of (str, str)
        Boundaries held at their prescribed value and the component: ``"x"``, ``"y"`` or ``"all"``.
    contact : str or None
        Boundary that may touch the road; None: no road.
    road_y0 : float, optional
        Road height at the start [m]; default the highest point of the contact boundary.
    indentation : float
        Final road displacement δ, downward [m].
    friction : float
        Coulomb coefficient μ in [0, ∞] [-].
    steps : int
        Load steps (halved adaptively if Newton fails).
    penalty : float, optional
        ε_N = ε_T [Pa/m]; default ``PENALTY_FACTOR`` · 2μ(1+ν)-equivalent modulus / smallest facet.
    prescribed : (numpy.ndarray, numpy.ndarray), optional
        DOFs and their final values [m] (within the constrained DOFs), applied in proportion.

    Returns
    -------
    ContactSolution
    """
    from scipy.sparse import bmat
    from skfem import Basis, BilinearForm, FacetBasis, LinearForm, asm

    friction = friction_coefficient(friction)
    u_elem, p_elem = _elements(mesh)
    ub = Basis(mesh, u_elem, intorder=QUADRATURE_ORDER)
    pb = Basis(mesh, p_elem, quadrature=ub.quadrature)
    nu_, np_ = ub.N, pb.N
    fixed = _dirichlet(ub, constraints)
    free = np.setdiff1d(np.arange(nu_ + np_), fixed)
    target = np.zeros(nu_)
    if prescribed is not None:
        target[prescribed[0]] = prescribed[1]

    @LinearForm
    def internal(v, w):
        return np.einsum("ij...,ij...", np.asarray(w.P), v.grad)

    @LinearForm
    def volumetric(q, w):
        return np.asarray(w.g) * q

    @BilinearForm
    def tangent_pp(dp, q, w):
        return -dp * q / material.bulk_lame

    fb = None
    if contact is not None:
        fb = FacetBasis(mesh, u_elem, facets=mesh.boundaries[contact])
        X = np.asarray(fb.global_coordinates())
        weights = fb.dx
        if road_y0 is None:
            road_y0 = float(mesh.p[1, np.unique(mesh.facets[:, mesh.boundaries[contact]])].max())
        if penalty is None:
            lengths = np.linalg.norm(np.diff(mesh.p[:, mesh.facets[:, mesh.boundaries[contact]]], axis=1), axis=0)
            penalty = PENALTY_FACTOR * 2 * material.shear_modulus * 1.5 / lengths.min()
        history_x = X[0].copy()
        history_t = np.zeros_like(history_x)

        @LinearForm
        def contact_force(v, w):
            return np.asarray(w.tn) * v[1] + np.asarray(w.tt) * v[0]

        @BilinearForm
        def contact_tangent(du, v, w):
            return (np.asarray(w.kny) * du[1] * v[1] + np.asarray(w.ktx) * du[0] * v[0]
                    + np.asarray(w.kty) * du[1] * v[0])

    # volumetric residual over ∫ q: a relative error of J
    cell_volume = asm(LinearForm(lambda q, w: q), pb)
    is_y = np.zeros(nu_, dtype=bool)
    is_y[[d for dofs in (ub.nodal_dofs, ub.facet_dofs, ub.interior_dofs) if dofs.size for d in dofs[1]]] = True
    u = np.zeros(nu_)
    p = np.zeros(np_)
    log = []
    state = None

    def residual_and_state(u, p, road_y, frozen=None):
        uq, pq = ub.interpolate(u), pb.interpolate(p)
        F = uq.grad + np.eye(2)[:, :, None, None]
        P, A, G, J = stress_and_tangent(material, F, np.asarray(pq))
        f_int = asm(internal, ub, P=P)
        f_vol = asm(volumetric, pb, g=J - 1 - np.asarray(pq) / material.bulk_lame)
        contact_state, f_c = None, np.zeros(nu_)
        if fb is not None:
            cu = np.asarray(fb.interpolate(u))
            contact_state = road_contact(X[0] + cu[0], X[1] + cu[1], road_y, history_x, history_t, friction,
                                         penalty, TANGENTIAL_SHARE * penalty, frozen)
            f_c = asm(contact_force, fb, tn=contact_state.normal, tt=contact_state.tangential)
        return (P, A, G, J), f_int, f_vol, contact_state, f_c

    assembly = MixedTangent(ub, pb)
    Kpp = asm(tangent_pp, pb)

    def tangent(A, G, contact_state):
        Kuu = assembly.displacement_block(np.asarray(A))
        if contact_state is not None:
            Kuu = Kuu + asm(contact_tangent, fb, kny=contact_state.d_normal_dy, ktx=contact_state.d_tangential_dx,
                            kty=contact_state.d_tangential_dy)
        Kup = assembly.coupling_block(np.asarray(G))
        return bmat([[Kuu, Kup], [Kup.T, Kpp]], format="csc")

    done, step = 0.0, 1.0 / int(steps)
    previous_u, previous_p, previous_done = u, p, 0.0
    while done < 1.0 - 1e-12:
        level = min(1.0, done + step)
        road_y = None if fb is None else road_y0 - level * indentation
        # predictor: the last step's increment, scaled (it starts Newton near the new contact set)
        ahead = (level - done) / (done - previous_done) if done > 0 else 0.0
        trial_u, trial_p = u + ahead * (u - previous_u), p + ahead * (p - previous_p)
        trial_u[fixed[fixed < nu_]] = level * target[fixed[fixed < nu_]]
        converged, frozen, violation, last_slipping = False, None, 0.0, None
        evaluated = residual_and_state(trial_u, trial_p, road_y)
        for iteration in range(1, NEWTON_ITERATIONS + 1):
            (P, A, G, J), f_int, f_vol, contact_state, f_c = evaluated
            if frozen is None and fb is not None and iteration == FREEZE_AFTER:
                # cycling at the slip front: points that slid in either of the last two iterations keep sliding
                # (a sliding point's traction lies on Coulomb's cone); the others' is checked against it below
                frozen = (contact_state.slipping | last_slipping, contact_state.direction.copy())
            last_slipping = None if contact_state is None else contact_state.slipping.copy()
            if np.any(J <= 0):
                break
            R = np.concatenate([f_int + f_c, f_vol])
            scale = max(np.abs(f_int).max(), np.abs(f_c).max(), 1e-300)
            error = np.abs(R[free[free < nu_]]).max() / scale
            volume_error = np.abs(f_vol / cell_volume).max()
            if iteration > 1 and error < NEWTON_TOLERANCE and volume_error < NEWTON_TOLERANCE:
                converged = True
                if frozen is not None and not math.isinf(friction):
                    cone = friction * contact_state.normal
                    excess = np.where(~contact_state.slipping, np.abs(contact_state.tangential) - cone, 0.0)
                    violation = float(max(excess.max(), 0.0) / max(cone.max(), 1e-300))
                    converged = violation <= CONE_TOLERANCE
                break
            K = tangent(A, G, contact_state)
            delta = _linear_solve(K[free][:, free], -R[free])
            if not np.all(np.isfinite(delta)):
                break
            update = np.zeros(nu_ + np_)
            update[free] = delta
            # backtracking on the residual norm: a full Newton step across a change of the contact set can
            # invert elements or overshoot the slip front; the first step that lowers the norm (or the last) is taken
            merit = _merit(R, f_vol, free, nu_, scale, cell_volume)
            for length in LINE_SEARCH:
                candidate_u, candidate_p = trial_u + length * update[:nu_], trial_p + length * update[nu_:]
                candidate = residual_and_state(candidate_u, candidate_p, road_y, frozen)
                J_new, f_new, v_new, c_new = candidate[0][3], candidate[1], candidate[2], candidate[4]
                if np.all(J_new > 0) and _merit(np.concatenate([f_new + c_new, v_new]), v_new, free, nu_, scale,
                                                cell_volume) < (1 - 1e-4 * length) * merit:
                    break
            trial_u, trial_p, evaluated = candidate_u, candidate_p, candidate
        if not converged:
            step /= 2
            if step < 1e-3:
                raise TreadexError(f"finite-strain: Newton did not converge at {level:.4g} of the load "
                                   f"(indentation {level * indentation:.4g} m)")
            continue
        previous_u, previous_p, previous_done = u, p, done
        u, p, done, state = trial_u, trial_p, level, contact_state
        fixed_u = fixed[fixed < nu_]
        base_reaction = float(f_int[fixed_u[is_y[fixed_u]]].sum())
        road_force = road_shear = penetration = slip = 0.0
        if fb is not None:
            road_force = float(np.sum(state.normal * weights))
            road_shear = float(-np.sum(state.tangential * weights))
            touching = state.normal > 0
            penetration = float(state.normal.max() / penalty)
            contact_length = float(np.sum(weights * touching))
            slip = float(np.sum(weights * state.slipping) / contact_length) if contact_length > 0 else 0.0
            cu = np.asarray(fb.interpolate(u))
            history_x[...] = X[0] + cu[0]
            history_t[...] = state.tangential
        log.append(LoadStep(level * indentation, road_force, road_shear, base_reaction, iteration,
                            float(error), penetration, slip, violation))
        step = min(step * 2, 1.0 / int(steps))
    if fb is None:
        cx = cc = cw = cn = ct = np.zeros(0)
    else:
        cx, cc, cw, cn, ct = X[0], X[0] + np.asarray(fb.interpolate(u))[0], weights, state.normal, state.tangential
    f_int = residual_and_state(u, p, None if fb is None else road_y0 - indentation)[1]
    return ContactSolution(ub, pb, u, p, f_int, tuple(log), cx, cc, cw, cn, ct)


def bonded_line_pressure(solution, boundary="carcass"):
    """Compressive normal traction along a bonded horizontal boundary from the reactions [Pa].

    Solves ``M_b p = R_y`` with the boundary mass matrix of the vector basis, as
    :func:`core.mechanics.plane_strain.bonded_line_pressure` does for the linear model.

    Returns
    -------
    x, pressure : numpy.ndarray
        Sorted x of the boundary DOF points [m] and the pressure there, compression positive [Pa].
    """
    from scipy.sparse.linalg import spsolve
    from skfem import BilinearForm, FacetBasis, asm
    from skfem.helpers import dot

    @BilinearForm
    def boundary_mass(u, v, w):
        return dot(u, v)

    basis = solution.basis
    matrix = asm(boundary_mass, FacetBasis(basis.mesh, basis.elem, facets=boundary)).tocsr()
    iy = basis.get_dofs(boundary).all("u^2")
    pressure = spsolve(matrix[iy][:, iy].tocsc(), solution.internal_force[iy])
    x = basis.doflocs[0, iy]
    order = np.argsort(x)
    return x[order], pressure[order]


def stress_field(solution, material):
    """Compressive Cauchy stress −σ_yy [Pa] at the reference vertices, L2-projected, for plots.

    σ = P Fᵀ / J at the quadrature points, projected onto the scalar Q2 space.
    """
    from skfem import Basis, ElementQuad2

    basis = solution.basis
    F = basis.interpolate(solution.displacement).grad + np.eye(2)[:, :, None, None]
    p = np.asarray(solution.pressure_basis.interpolate(solution.pressure_field))
    P, _, _, J = stress_and_tangent(material, F, p)
    sigma_yy = np.einsum("j...,j...->...", P[1], F[1]) / J
    scalar = Basis(basis.mesh, ElementQuad2(), quadrature=basis.quadrature)
    pressure = scalar.project(-sigma_yy)[scalar.nodal_dofs[0]]
    mesh = basis.mesh
    return StressField(mesh.p.copy(), mesh.t.copy(), pressure, solution.displacement[basis.nodal_dofs])


@dataclass(frozen=True)
class FiniteStrainResult:
    """A finite-strain analysis of a tread section: the paper's figure and how it was reached."""

    result: object  #: :class:`~core.mechanics.fe_static.SingleBlockResult` or :class:`RibResult`
    friction: float  #: Coulomb μ [-] (inf: no slip)
    compression: float  #: road displacement over the tread height [-]
    model: str  #: "neo-hookean" or "mooney-rivlin"
    steps: tuple  #: :class:`LoadStep` log
    solution: ContactSolution  #: fields and bases


def _checked(section, element_size, compression, friction, steps):
    if not isinstance(section, TreadSection):
        raise TreadexError(f"section: expected a TreadSection, got {type(section).__name__}")
    size = positive_scalar("element_size", element_size, "m")
    ratio = positive_scalar("compression", compression, "")
    if ratio >= 0.5:
        raise TreadexError(f"compression: must be < 0.5 of the tread height, got {compression!r}")
    count = int(steps) if steps is not None else max(2, math.ceil(ratio / 0.025))
    if count < 1:
        raise TreadexError(f"steps: must be >= 1, got {steps!r}")
    return size, ratio, friction_coefficient(friction), count


def _solve_section(section_mesh, section, ratio, friction, model, share, count, field=False):
    material = rubber(section.modulus, section.poisson_ratio, model, share)
    solution = solve_contact(section_mesh.mesh, material, constraints=[("carcass", "all"), ("symmetry", "x")],
                             contact="contact", road_y0=section.contact_height,
                             indentation=ratio * section.tread_height, friction=friction, steps=count)
    x, pressure = bonded_line_pressure(solution)
    return (solution, CarcassLineStress(x, pressure, ratio * section.tread_height),
            stress_field(solution, material) if field else None)


def single_block(section=None, element_size=STATIC_ELEMENT_SIZE, compression=DEFAULT_COMPRESSION,
                 friction=math.inf, model="neo-hookean", mooney_rivlin_share=0.0, steps=None,
                 edge_band=EDGE_BAND, field=False):
    """Square-edged block pressed by a rigid road with Coulomb friction (paper Fig. 8), finite strain.

    The geometry, mesh and edge band are those of :func:`core.mechanics.fe_static.single_block`.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound (E, ν at small strain).
    element_size : float, default 0.01 in
        Element size [m].
    compression : float, default 0.1
        Road displacement over the tread height H [-].
    friction : float, default inf
        Coulomb coefficient μ [-]; 0 frictionless, inf no slip.
    model : {"neo-hookean", "mooney-rivlin"}
        Rubber energy.
    mooney_rivlin_share : float, default 0
        C₀₁/(C₁₀ + C₀₁) of the Mooney-Rivlin energy [-].
    steps : int, optional
        Load steps; default one per 2.5 % of compression, at least 2.
    edge_band : float, default 0.06 in
        Width of the edge band whose mean is the edge stress [m].
    field : bool, default False
        Also compute the stress field (``result.result.field``, Cauchy −σ_yy over the reference mesh).

    Returns
    -------
    FiniteStrainResult
        ``.result`` is a :class:`~core.mechanics.fe_static.SingleBlockResult`.
    """
    section = TreadSection() if section is None else section
    size, ratio, friction, count = _checked(section, element_size, compression, friction, steps)
    band = positive_scalar("edge_band", edge_band, "m")
    edge = section.block_width / 2
    if band >= edge:
        raise TreadexError(f"edge_band: must be < half the block width {edge:g} m, got {band!r} m")
    mesh = mesh_block_on_base(section, min(size, band), base_depth=0.0)
    solution, carcass, stress = _solve_section(mesh, section, ratio, friction, model, mooney_rivlin_share, count,
                                               field)
    vertices = carcass.x[::2]
    inner = vertices[np.argmin(np.abs(vertices - (edge - band)))]
    edge_pressure = carcass.mean(inner, edge)
    centre_pressure = float(carcass.at(0.0)[0])
    result = SingleBlockResult(carcass=carcass, block_edge_x=edge, edge_band=float(edge - inner),
                               edge_pressure=edge_pressure, centre_pressure=centre_pressure,
                               edge_to_centre_ratio=edge_pressure / centre_pressure, field=stress)
    return FiniteStrainResult(result, friction, ratio, model, solution.steps, solution)


def rib_analysis(section=None, element_size=STATIC_ELEMENT_SIZE, compression=DEFAULT_COMPRESSION,
                 friction=math.inf, model="neo-hookean", mooney_rivlin_share=0.0, steps=None, field=False):
    """Two blocks joined by a non-contacting rib (paper Fig. 9-11), finite strain with friction.

    The cell, nodes and rib factor are those of :func:`core.mechanics.fe_static.rib_analysis`.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry (s, r, ...) and compound.
    element_size : float, default 0.01 in
        Element size [m].
    compression : float, default 0.1
        Road displacement over the tread height H [-].
    friction : float, default inf
        Coulomb coefficient μ [-].
    model : {"neo-hookean", "mooney-rivlin"}
        Rubber energy.
    mooney_rivlin_share : float, default 0
        C₀₁/(C₁₀ + C₀₁) [-].
    steps : int, optional
        Load steps.
    field : bool, default False
        Also compute the stress field (``result.result.field``).

    Returns
    -------
    FiniteStrainResult
        ``.result`` is a :class:`~core.mechanics.fe_static.RibResult`.
    """
    section = TreadSection() if section is None else section
    size, ratio, friction, count = _checked(section, element_size, compression, friction, steps)
    mesh = mesh_rib_cell(section, size)
    solution, carcass, stress = _solve_section(mesh, section, ratio, friction, model, mooney_rivlin_share, count,
                                               field)
    nodes = rib_nodes(section)
    node_pressure = carcass.at(nodes)
    mean = carcass.mean(mesh.block_edge_x, mesh.block_centre_x)
    result = RibResult(carcass=carcass, node_x=nodes, node_pressure=node_pressure,
                       normalised_stress=node_pressure / node_pressure[1:].min(), mean_contact_pressure=mean,
                       rib_factor=float(node_pressure[0] / mean), field=stress)
    return FiniteStrainResult(result, friction, ratio, model, solution.steps, solution)
