"""Plane-strain tread sections: geometry, compound and structured meshes.

A tread section is a 2-D cut through the tread across its grooves (plane strain),
as in the paper's finite-element models (Fig. 1, 2, 8-11). Everything is SI.

Coordinates: x runs along the section (across the groove), y upwards. The
**carcass line** is y = 0: the bonded base of the tread, where the stress that
enters a treadless tire model is read. Above it lie the undertread (depth d,
full width), the blocks of height H whose tops (y = d + H) touch the road, and
between blocks a groove of width s whose bottom may carry a connecting rib of
height r·H.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Fig. 1-2, 8-11.
"""

import math
import warnings
from dataclasses import dataclass

import numpy as np

from .. import paper
from .._checks import positive_scalar
from .._settings import Section, setting
from ..budget import FE_BYTES_PER_VERTEX, check_memory
from ..errors import TreadexError, TreadexWarning, describe
from .dynamics import ELEMENTS_PER_WAVELENGTH, wave_speed_from_density, wavelength


class TreadMeshWarning(TreadexWarning):
    """The mesh is coarser than the 16-elements-per-wavelength rule (Eq. 2-3)."""


#: Plausible ranges of a section's sizes [m] (a micrometre to a metre: below, the mesh cannot resolve the
#: geometry; above, it is no tread), its modulus [Pa] (a soft gel to steel) and density [kg/m³].
PLAUSIBLE = {"tread_height": (1e-6, 1.0), "block_width": (1e-6, 1.0), "groove_spacing": (1e-6, 1.0),
             "depth": (1e-6, 1.0), "modulus": (1e3, 1e12), "density": (1.0, 1e5)}


def plausible(name, value, unit):
    """``value`` as a float within :data:`PLAUSIBLE` ``[name]``, else TreadexError naming it, the range and the
    value."""
    value = positive_scalar(name, value, unit)
    low, high = PLAUSIBLE[name]
    if not low <= value <= high:
        raise TreadexError(f"{name}: must lie in [{low:g}, {high:g}] {unit}, got {value!r} {unit}")
    return value


@dataclass(frozen=True)
class TreadSection(Section):
    """Geometry and compound of a plane-strain tread section (all SI).

    The default is a plausible passenger-car tread: the paper's 0.3 in (7.62 mm)
    non-skid depth (new passenger treads have 8-9 mm), 0.6 in (15.24 mm) blocks,
    0.2 in (5.08 mm) grooves, a 0.08 in (2.03 mm) undertread between groove
    bottom and carcass, no connecting rib, and the paper's compound: E = 520 psi
    (3.585 MPa), 0.0415 lbf/in³ (1149 kg/m³), with ν = 0.49 for a nearly
    incompressible rubber.

    Parameters
    ----------
    tread_height : float
        Non-skid depth H, groove bottom (undertread top) to contact surface [m].
    block_width : float
        Width w of one contacting block (tread element) [m].
    groove_spacing : float
        Gap s between neighbouring blocks [m].
    rib_ratio : float
        Connecting-rib height over tread height, r in [0, 1) [-].
    undertread_depth : float
        Depth d of rubber between groove bottom and carcass line, >= 0 [m].
    modulus : float
        Young's modulus E of the compound [Pa].
    poisson_ratio : float
        Poisson ratio ν in (0, 0.5) [-].
    density : float
        Mass density ρ [kg/m³].

    Examples
    --------
    >>> section = TreadSection()
    >>> round(section.tread_height / 0.0254, 3), section.rib_ratio
    (0.3, 0.0)
    >>> TreadSection(rib_ratio=1.0)
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: rib_ratio: must lie in [0, 1), got 1.0
    """

    _name = ""  # a nested section: its errors name the field, the design adds "mechanics.section."

    tread_height: float = setting(paper.TREAD_DEPTH, "m", low=PLAUSIBLE["tread_height"][0],
                                  high=PLAUSIBLE["tread_height"][1], soft=(2e-3, 20e-3), step=0.1e-3,
                                  app="basic", form="mechanics", doc="Tread (non-skid) height H.")
    block_width: float = setting(paper.BLOCK_WIDTH, "m", low=PLAUSIBLE["block_width"][0],
                                 high=PLAUSIBLE["block_width"][1], soft=(4e-3, 40e-3), step=0.1e-3,
                                 app="basic", form="mechanics", doc="Width w of one contacting block.")
    groove_spacing: float = setting(paper.GROOVE_SPACING, "m", low=PLAUSIBLE["groove_spacing"][0],
                                    high=PLAUSIBLE["groove_spacing"][1], soft=(1e-3, 20e-3), step=0.1e-3,
                                    app="basic", form="mechanics", doc="Gap s between neighbouring blocks.")
    rib_ratio: float = setting(0.0, low=0.0, high=1.0, high_open=True, step=0.05, app="basic", form="mechanics",
                               doc="Connecting-rib height over tread height r, in [0, 1).")
    undertread_depth: float = setting(paper.UNDERTREAD_DEPTH, "m", low=0.0, high=PLAUSIBLE["depth"][1],
                                      soft=(0.0, 6e-3), step=0.1e-3, app="basic", form="mechanics",
                                      doc="Rubber depth d between groove bottom and carcass line.")
    modulus: float = setting(paper.MODULUS, "Pa", low=PLAUSIBLE["modulus"][0], high=PLAUSIBLE["modulus"][1],
                             soft=(0.5e6, 20e6), step=0.1e6, app="basic", form="mechanics",
                             doc="Young's modulus E of the compound.")
    poisson_ratio: float = setting(0.49, low=0.0, high=0.5, low_open=True, high_open=True, step=0.005,
                                   app="basic", form="mechanics", doc="Poisson ratio ν in (0, 0.5).")
    density: float = setting(paper.DENSITY, "kg/m^3", low=PLAUSIBLE["density"][0], high=PLAUSIBLE["density"][1],
                             soft=(800.0, 2000.0), app="basic", form="mechanics", doc="Mass density ρ.")

    @property
    def contact_height(self):
        """Height of the contact surface above the carcass line, d + H [m]."""
        return self.undertread_depth + self.tread_height

    @property
    def rib_top(self):
        """Height of the rib top (groove bottom if r = 0) above the carcass line [m]."""
        return self.undertread_depth + self.rib_ratio * self.tread_height

    @property
    def bar_wave_speed(self):
        """Compressive (bar) wave speed C = sqrt(E/ρ), Eq. 1 [m/s]."""
        return wave_speed_from_density(self.modulus, self.density)

    @property
    def lame_parameters(self):
        """Lamé constants (λ, μ) [Pa] of E and ν."""
        E, nu = self.modulus, self.poisson_ratio
        return E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))

    @property
    def dilatational_wave_speed(self):
        """Plane-strain dilatational (P) wave speed sqrt((λ+2μ)/ρ) [m/s]."""
        lam, mu = self.lame_parameters
        return math.sqrt((lam + 2 * mu) / self.density)

    @property
    def shear_wave_speed(self):
        """Shear (S) wave speed sqrt(μ/ρ) [m/s]."""
        return math.sqrt(self.lame_parameters[1] / self.density)


@dataclass(frozen=True)
class SectionMesh:
    """A meshed tread section: the scikit-fem mesh and where its lines are (SI).

    Named boundaries of ``mesh``: ``"carcass"`` (y = 0, only when bonded there),
    ``"symmetry"`` (u_x = 0), ``"contact"`` (block tops), ``"fixed"`` (far base
    boundaries of a dynamic model, clamped).
    """

    mesh: object  #: skfem.MeshQuad
    element_size: float  #: nominal element size h in the tread [m]
    block_edge_x: float  #: x of the block edge [m]
    block_centre_x: float  #: x of the block centre [m]
    contact_y: float  #: y of the contact surface [m]
    base_depth: float  #: depth of rubber base below the carcass line [m]
    base_width: float  #: x extent of the model [m]


def _number(name, value):
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise TreadexError(f"{name}: expected a number, got {describe(value)}") from None
    if not math.isfinite(number):
        raise TreadexError(f"{name}: must be finite, got {number!r}")
    return number


def required_element_size(section, upper_frequency=paper.UPPER_FREQUENCY):
    """Largest element size for 16 elements per wavelength, ``C/(16 f)`` (Eq. 1-2).

    Parameters
    ----------
    section : TreadSection
        Compound (E, ρ) giving the bar wave speed C [m/s].
    upper_frequency : float, default 2500
        Upper frequency of interest f [Hz].

    Returns
    -------
    float
        Element size [m].

    Examples
    --------
    The paper's compound at 2,500 Hz: 0.055 in (the paper rounded to 0.060 in).

    >>> round(required_element_size(TreadSection()) / 0.0254, 3)
    0.055
    """
    length = wavelength(section.bar_wave_speed, upper_frequency)
    return length / ELEMENTS_PER_WAVELENGTH


def check_element_size(section, element_size, upper_frequency=paper.UPPER_FREQUENCY):
    """Warn (:class:`TreadMeshWarning`) if ``element_size`` breaks the 16-per-wavelength rule.

    Parameters
    ----------
    section : TreadSection
        Compound giving the wave speed.
    element_size : float
        Element size h of the mesh [m].
    upper_frequency : float, default 2500
        Upper frequency of interest [Hz].

    Returns
    -------
    bool
        True if the mesh is fine enough.
    """
    h = positive_scalar("element_size", element_size, "m")
    needed = required_element_size(section, upper_frequency)
    if h > needed * (1 + 1e-9):
        warnings.warn(
            f"element_size: {h:.4g} m is coarser than 16 elements per wavelength at "
            f"{upper_frequency:g} Hz; use <= {needed:.4g} m",
            TreadMeshWarning,
            stacklevel=2,
        )
        return False
    return True


def _uniform(start, stop, size):
    count = max(1, math.ceil((stop - start) / size - 1e-9))
    return np.linspace(start, stop, count + 1)


def _line(breaks, size):
    """Node coordinates through every break, spacing <= size."""
    breaks = sorted(set(float(b) for b in breaks))
    parts = [_uniform(a, b, size) for a, b in zip(breaks[:-1], breaks[1:]) if b > a]
    return np.unique(np.round(np.concatenate(parts), 15))


def _graded(length, fine_size, fine_length, coarse_size, growth=1.15):
    """Distances 0..length: spacing fine_size up to fine_length, then growing to coarse_size."""
    nodes = list(_uniform(0.0, min(fine_length, length), fine_size))
    size = fine_size
    while nodes[-1] < length - 1e-12:
        size = min(size * growth, max(coarse_size, fine_size))
        nodes.append(min(nodes[-1] + size, length))
    if len(nodes) > 2 and nodes[-1] - nodes[-2] < 0.3 * size:
        nodes.pop(-2)  # no sliver element at the far end
    return np.asarray(nodes)


def _element_size(element_size):
    return positive_scalar("element_size", element_size, "m")


def _graded_count(length, fine_size, fine_length, coarse_size, growth=1.15):
    """About how many nodes :func:`_graded` makes (counted, not built)."""
    fine_part = min(fine_length, length)
    coarse = max(coarse_size, fine_size)
    widening = math.log(coarse / fine_size) / math.log(growth) if coarse > fine_size else 0.0
    return fine_part / fine_size + max(length - fine_part, 0.0) / coarse + widening + 1


def _check_mesh(h, columns, rows):
    """Refuse a mesh of about ``columns`` × ``rows`` vertices that exceeds the memory budget."""
    check_memory(f"mechanics mesh (element size {h:g} m)", float(columns) * float(rows), "mesh vertices",
                 FE_BYTES_PER_VERTEX)


def mesh_rib_cell(section, element_size):
    """Mesh of the periodic two-block cell with connecting rib (paper Fig. 9-11).

    The cell runs from the rib (groove) centre x = 0 to the block centre
    x = s/2 + w/2; both ends are symmetry lines of a periodic tread. The carcass
    line y = 0 is bonded. With r = 0 and a wide groove this is also the
    square-edged block of Fig. 8.

    Parameters
    ----------
    section : TreadSection
        Geometry and compound.
    element_size : float
        Largest element side h [m] (biquadratic quadrilaterals).

    Returns
    -------
    SectionMesh
    """
    from skfem import MeshQuad

    h = _element_size(element_size)
    edge = section.groove_spacing / 2
    centre = edge + section.block_width / 2
    _check_mesh(h, centre / h + 2, section.contact_height / h + 3)
    xs = _line([0.0, edge, centre], h)
    ys = _line([0.0, section.undertread_depth, section.rib_top, section.contact_height], h)
    mesh = MeshQuad.init_tensor(xs, ys)
    mid = mesh.p[:, mesh.t].mean(axis=1)
    mesh = mesh.remove_elements(np.flatnonzero((mid[0] < edge) & (mid[1] > section.rib_top)))
    tol = 1e-9 * section.contact_height
    mesh = mesh.with_boundaries(
        {
            "carcass": lambda x: np.abs(x[1]) < tol,
            "symmetry": lambda x: (np.abs(x[0]) < tol) | (np.abs(x[0] - centre) < tol),
            "contact": lambda x: (np.abs(x[1] - section.contact_height) < tol) & (x[0] > edge),
        }
    )
    return SectionMesh(mesh, h, edge, centre, section.contact_height, 0.0, centre)


def mesh_block_on_base(section, element_size, base_depth=0.0, base_width=None, coarse_size=None,
                       fine_extent=None):
    """Mesh of one block (half, symmetric about its centre x = 0) on a rubber base.

    The block's centre line x = 0 is a symmetry line (paper Fig. 1-2). The
    undertread and, below the carcass line y = 0, a base of depth ``base_depth``
    extend to ``x = base_width``. With ``base_depth = 0`` the carcass line is
    bonded (boundary ``"carcass"``); otherwise the base's bottom and far side
    are clamped (boundary ``"fixed"``) and the carcass line is an interior line.
    The spacing is ``element_size`` within ``fine_extent`` of the block and
    grows by at most 15 % per element to ``coarse_size`` beyond it.

    Parameters
    ----------
    section : TreadSection
        Geometry and compound (groove spacing and rib are not used).
    element_size : float
        Element size h in and near the tread [m].
    base_depth : float, default 0
        Depth of the base below the carcass line [m].
    base_width : float, optional
        Half-width of the model [m]; default: the block plus half a groove.
    coarse_size : float, optional
        Largest element size far from the tread [m]; default ``element_size``.
    fine_extent : float, optional
        Distance from the tread kept at ``element_size`` [m]; default everything.

    Returns
    -------
    SectionMesh
    """
    from skfem import MeshQuad

    h = _element_size(element_size)
    edge = section.block_width / 2
    width = edge + section.groove_spacing / 2 if base_width is None else base_width
    width = positive_scalar("base_width", width, "m")
    if width < edge:
        raise TreadexError(f"base_width: must be >= half the block width {edge:g} m, got {width!r} m")
    depth = _number("base_depth", base_depth)
    if depth < 0:
        raise TreadexError(f"base_depth: must be >= 0, got {depth!r} m")
    coarse = h if coarse_size is None else positive_scalar("coarse_size", coarse_size, "m")
    fine = math.inf if fine_extent is None else positive_scalar("fine_extent", fine_extent, "m")
    _check_mesh(h, edge / h + _graded_count(width - edge, h, fine, coarse) + 1,
                section.contact_height / h + 2 + (_graded_count(depth, h, fine, coarse) if depth > 0 else 0))
    xs = np.concatenate(
        [_line([0.0, edge], h)[:-1], edge + _graded(width - edge, h, fine, coarse)]
    )
    ys = _line([0.0, section.undertread_depth, section.contact_height], h)
    if depth > 0:
        ys = np.concatenate([-_graded(depth, h, fine, coarse)[:0:-1], ys])
    mesh = MeshQuad.init_tensor(xs, ys)
    mid = mesh.p[:, mesh.t].mean(axis=1)
    mesh = mesh.remove_elements(
        np.flatnonzero((mid[0] > edge) & (mid[1] > section.undertread_depth))
    )
    tol = 1e-9 * section.contact_height
    boundaries = {
        "symmetry": lambda x: np.abs(x[0]) < tol,
        "contact": lambda x: (np.abs(x[1] - section.contact_height) < tol) & (x[0] < edge + tol),
    }
    if depth > 0:
        boundaries["fixed"] = lambda x: (np.abs(x[1] + depth) < tol) | (np.abs(x[0] - width) < tol)
    else:
        boundaries["carcass"] = lambda x: np.abs(x[1]) < tol
        boundaries["symmetry"] = lambda x: (np.abs(x[0]) < tol) | (np.abs(x[0] - width) < tol)
    mesh = mesh.with_boundaries(boundaries)
    return SectionMesh(mesh, h, edge, 0.0, section.contact_height, depth, width)
