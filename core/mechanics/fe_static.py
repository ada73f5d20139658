"""Static plane-strain FE of tread sections: carcass-line stress and rib factors.

The contact surface of the blocks is given a uniform vertical displacement
(paper Fig. 8-11, "smooth road contact"); the carcass line (y = 0) is bonded.
By default the contact also grips the road (the whole displacement vector is
uniform, u_x = 0); ``grip=False`` lets it slide freely. The analysis is linear
and small-strain, so every normalised result is independent of the imposed
compression; the paper's NIKE2D analysis was nonlinear and large-strain.

Formulation and locking choice: see :mod:`core.mechanics.plane_strain` (biquadratic
quadrilaterals, accurate at the default ν = 0.49).

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Fig. 8-11.
"""

from dataclasses import dataclass

import numpy as np

from .._checks import positive_scalar
from ..errors import TreadexError
from ..units import INCH
from . import plane_strain as fe
from .section import TreadSection, mesh_block_on_base, mesh_rib_cell

#: Default element size of static analyses: 0.01 in (0.254 mm) [m]; the rib
#: factor changes < 2 % on halving it (tests/core/mechanics/test_fe_static.py); the
#: re-entrant rib/block corners slow the convergence (0.02 in is 6 % off).
STATIC_ELEMENT_SIZE = 0.01 * INCH
#: Width of the edge band whose mean is the "edge" stress: the paper's 0.060 in element [m].
EDGE_BAND = 0.06 * INCH


@dataclass(frozen=True)
class CarcassLineStress:
    """Compressive vertical stress along the bonded carcass line (SI)."""

    x: np.ndarray  #: positions along the carcass line (Q2 DOF points) [m]
    pressure: np.ndarray  #: −σ_yy, compression positive [Pa]
    compression: float  #: imposed downward displacement of the contact surface [m]

    def at(self, x):
        """Pressure at positions ``x`` [m] (the FE trace; 0 off the bonded line) [Pa]."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        span = 1e-9 * (self.x[-1] - self.x[0])
        on_line = (x >= self.x[0] - span) & (x <= self.x[-1] + span)
        return np.where(on_line, fe.piecewise_quadratic(self.x, self.pressure, x), 0.0)

    def mean(self, start, stop):
        """Mean pressure between two mesh vertices ``start`` < ``stop`` [Pa]."""
        return float(fe.integrate_piecewise_quadratic(self.x, self.pressure, start, stop) / (stop - start))


@dataclass(frozen=True)
class StressField:
    """Vertical stress over a meshed section, for plots (SI)."""

    vertices: np.ndarray  #: (2, n) vertex coordinates x, y [m]
    quads: np.ndarray  #: (4, m) vertex indices of each quadrilateral [-]
    pressure: np.ndarray  #: (n,) L2-projected −σ_yy at the vertices, compression positive [Pa]
    displacement: np.ndarray  #: (2, n) displacement u_x, u_y at the vertices [m]


@dataclass(frozen=True)
class SingleBlockResult:
    """Square-edged block (paper Fig. 8): carcass-line stress and edge effect."""

    carcass: CarcassLineStress  #: stress along the carcass line, block centre at x = 0
    block_edge_x: float  #: x of the block edge [m]
    edge_band: float  #: width of the band whose mean is the edge stress [m]
    edge_pressure: float  #: mean pressure over the edge band [Pa]
    centre_pressure: float  #: pressure under the block centre [Pa]
    edge_to_centre_ratio: float  #: edge_pressure / centre_pressure [-] (paper: ~1.25)
    field: StressField = None  #: stress over the section, if asked for


@dataclass(frozen=True)
class RibResult:
    """Two blocks joined by a non-contacting rib (paper Fig. 9-11)."""

    carcass: CarcassLineStress  #: stress along the carcass line, rib centre at x = 0
    node_x: np.ndarray  #: x of the paper's 5 nodes: rib centre, then block edge → block centre [m]
    node_pressure: np.ndarray  #: pressure at the 5 nodes [Pa]
    normalised_stress: np.ndarray  #: node pressure / least pressure under contact (nodes 2-5) [-]
    mean_contact_pressure: float  #: mean pressure on the carcass line under the block [Pa]
    rib_factor: float  #: pressure at the rib centre / mean_contact_pressure [-]
    field: StressField = None  #: stress over the section, if asked for


def _checked(section, element_size, compression):
    if not isinstance(section, TreadSection):
        raise TreadexError(f"section: expected a TreadSection, got {type(section).__name__}")
    size = positive_scalar("element_size", element_size, "m")
    if compression is None:
        compression = 0.01 * section.tread_height
    return size, positive_scalar("compression", compression, "m")


def compress_contact(section_mesh, section, compression, grip=True, field=False):
    """Solve a uniform vertical displacement of the contact surface, carcass line bonded.

    Parameters
    ----------
    section_mesh : SectionMesh
        Mesh with boundaries ``"carcass"``, ``"symmetry"`` and ``"contact"``.
    section : TreadSection
        Compound (E, ν).
    compression : float
        Downward displacement of the contact surface [m].
    grip : bool, default True
        Contact also fixed horizontally (no slip); False: frictionless.
    field : bool, default False
        Also return the :class:`StressField`.

    Returns
    -------
    tuple
        (:class:`CarcassLineStress`, :class:`StressField` or None without ``field``).
    """
    from skfem import condense, solve, solver_direct_scipy

    basis = fe.vector_basis(section_mesh.mesh)
    K = fe.stiffness(basis, section.modulus, section.poisson_ratio)
    carcass = basis.get_dofs("carcass").all()
    contact_y = fe.dofs(basis, "contact", "y")
    fixed = [carcass, fe.dofs(basis, "symmetry", "x"), contact_y]
    if grip:
        fixed.append(fe.dofs(basis, "contact", "x"))
    u = basis.zeros()
    u[contact_y] = -compression
    # minimum-degree ordering on A+Aᵀ: the symmetric K factorises with far less fill than COLAMD
    solver = solver_direct_scipy(permc_spec="MMD_AT_PLUS_A")
    u = solve(*condense(K, x=u, D=np.unique(np.concatenate(fixed))), solver=solver)
    x, pressure = fe.bonded_line_pressure(basis, K, u, "carcass")
    carcass_line = CarcassLineStress(x, pressure, float(compression))
    if not field:
        return carcass_line, None
    mesh = section_mesh.mesh
    stress = fe.vertical_stress_at_vertices(basis, section.modulus, section.poisson_ratio, u)
    return carcass_line, StressField(mesh.p.copy(), mesh.t.copy(), stress, u[basis.nodal_dofs])


def single_block(section=None, element_size=STATIC_ELEMENT_SIZE, compression=None, grip=True,
                 edge_band=EDGE_BAND, field=False):
    """Square-edged block under uniform contact displacement (paper Fig. 8).

    One block of the section on its undertread, periodic with the section's
    groove spacing and without rib. The edge stress is the mean over a band of
    width ``edge_band`` inside the block edge, because with no undertread the
    bonded square root corner is a stress singularity whose nodal value grows
    without bound as the mesh is refined; the default band is the paper's
    0.060 in element.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound; default :class:`TreadSection` ``()``.
    element_size : float, default 0.01 in
        Element size [m].
    compression : float, optional
        Contact displacement [m]; default 1 % of H (results scale linearly).
    grip : bool, default True
        No-slip contact (else frictionless).
    edge_band : float, default 0.06 in
        Width of the edge band [m]; rounded to whole elements.
    field : bool, default False
        Also compute the :class:`StressField` (``result.field``).

    Returns
    -------
    SingleBlockResult

    Examples
    --------
    >>> result = single_block(element_size=0.04 * 0.0254)
    >>> 0.5 < result.edge_to_centre_ratio < 1.0  # 2 mm undertread: edge below centre
    True
    """
    section = TreadSection() if section is None else section
    size, compression = _checked(section, element_size, compression)
    band = positive_scalar("edge_band", edge_band, "m")
    edge = section.block_width / 2
    if band >= edge:
        raise TreadexError(f"edge_band: must be < half the block width {edge:g} m, got {band!r} m")
    # mesh nodes on the band's inner end: the block half-width is split at it
    mesh = mesh_block_on_base(section, min(size, band), base_depth=0.0)
    carcass, stress_field = compress_contact(mesh, section, compression, grip, field)
    vertices = carcass.x[::2]
    inner = vertices[np.argmin(np.abs(vertices - (edge - band)))]
    edge_pressure = carcass.mean(inner, edge)
    centre_pressure = float(carcass.at(0.0)[0])
    return SingleBlockResult(
        carcass=carcass,
        block_edge_x=edge,
        edge_band=float(edge - inner),
        edge_pressure=edge_pressure,
        centre_pressure=centre_pressure,
        edge_to_centre_ratio=edge_pressure / centre_pressure,
        field=stress_field,
    )


def rib_nodes(section):
    """x of the paper's 5 carcass-line nodes (Fig. 9-11) in the rib cell [m].

    Node 1 is the rib centre (x = 0); nodes 2-5 lie under the contact surface,
    from the block edge to the block centre in equal steps.
    """
    edge = section.groove_spacing / 2
    return np.concatenate([[0.0], edge + np.linspace(0.0, section.block_width / 2, 4)])


def rib_analysis(section=None, element_size=STATIC_ELEMENT_SIZE, compression=None, grip=True,
                 field=False):
    """Carcass-line stress of two blocks joined by a non-contacting rib (Fig. 9-11).

    The rib factor is the pressure at the rib centre over the mean pressure on
    the carcass line under the contacting block; the node stresses are
    normalised, as in the paper, to the least of nodes 2-5 (under contact).

    Parameters
    ----------
    section : TreadSection, optional
        Geometry (groove spacing s, rib ratio r, ...) and compound.
    element_size : float, default 0.01 in
        Element size [m].
    compression : float, optional
        Contact displacement [m]; default 1 % of H.
    grip : bool, default True
        No-slip contact (else frictionless).
    field : bool, default False
        Also compute the :class:`StressField` (``result.field``).

    Returns
    -------
    RibResult

    Examples
    --------
    >>> from core.mechanics.section import TreadSection
    >>> result = rib_analysis(TreadSection(rib_ratio=0.5), element_size=0.04 * 0.0254)
    >>> 0.4 < result.rib_factor < 1.0
    True
    """
    section = TreadSection() if section is None else section
    size, compression = _checked(section, element_size, compression)
    mesh = mesh_rib_cell(section, size)
    carcass, stress_field = compress_contact(mesh, section, compression, grip, field)
    nodes = rib_nodes(section)
    node_pressure = carcass.at(nodes)
    mean = carcass.mean(mesh.block_edge_x, mesh.block_centre_x)
    return RibResult(
        carcass=carcass,
        node_x=nodes,
        node_pressure=node_pressure,
        normalised_stress=node_pressure / node_pressure[1:].min(),
        mean_contact_pressure=mean,
        rib_factor=float(node_pressure[0] / mean),
        field=stress_field,
    )
