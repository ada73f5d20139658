"""Texture-induced pressure R from an elastic half-space pressed on the road (Tamaas's Polonsky-Keer solver).

Beside the Winkler bedding of :mod:`core.road.pressure`, the tread rubber can be an
elastic half-space of plane-strain modulus

    E* = E / (1 − ν²)          [Pa]

(E the compound's modulus, ν its Poisson's ratio, 0.49 by default for a filled
rubber) pressed without friction on the rigid road heights. The normal contact
problem (gap ≥ 0, pressure ≥ 0, one of them zero at every point, the mean pressure
prescribed) is solved on a periodic FFT grid by Tamaas's ``PolonskyKeerRey`` solver
(the constrained conjugate gradient of Polonsky & Keer, in Rey, Anciaux & Molinari's
FFT formulation) [1]_ [2]_ [3]_.

The model, as treadex uses it:

* **Nominal pressure.** Each solve is pressure-controlled at the mean contact
  pressure of the patch, p0 = F_t / A_c (the load over the contact area of the
  footprint, :func:`nominal_pressure`): the texture problem is solved once for the
  tire's mean pressure, not for the local G·T·P_avg.
* **R on the element grid.** The solved pressure p is averaged onto the elements
  (the contact grid divides each element into sx × sy cells), and R is the
  element's excess over the nominal pressure,

      R = max(p̄_element − p0, 0)          [Pa]

  the half-space analogue of the Winkler R = k·max(h − h_ref, 0). The smooth-road
  part G·T·P_avg of Eq. 7 carries the nominal pressure, R what the texture adds,
  and Eq. 8 shares the load between them as for the Winkler R, so the rolling
  engine and the equilibrium of every step are unchanged. Since the excess of a
  non-negative field with mean p0 is less than p0 on average, R carries less than
  the load wherever the patch mean of p is near p0 (the engine still checks Eq. 8).
* **Once over the strip.** Under a uniform nominal pressure the texture problem
  is translation invariant: the pressure at a road point depends on the road
  around it, not on where the patch is. So a run solves the road strip it passes
  over once and windows R per step, as it does the Winkler R. The strip is cut
  into segments of about :data:`SEGMENT` (0.3 m) with :data:`MARGIN` (50 mm) of road
  on every side (the road itself where there is one, its mirror image beyond its
  ends and sides), each solved alone; only the segment's core is kept. Waves
  longer than a segment are not texture (the carcass and G take them) and would
  only slow the solver.

What the half-space leaves out: the finite tread depth on a stiff belt (a layer of
depth h is stiffer than the half-space for waves longer than about h), friction
and the tangential tractions of rolling, rubber's viscoelasticity (the modulus is
the static one at every speed), adhesion, the tread pattern's grooves and blocks
(the rubber is continuous in the solve; IT masks R afterwards) and the patch's own
pressure variation (G).

References
----------
.. [1] I. A. Polonsky and L. M. Keer, "A numerical method for solving rough
   contact problems based on the multi-level multi-summation and conjugate
   gradient techniques", Wear 231 (1999) 206-219, doi:10.1016/S0043-1648(99)00113-1.
.. [2] V. Rey, G. Anciaux and J.-F. Molinari, "Normal adhesive contact on rough
   surfaces: efficient algorithm for FFT-based BEM resolution", Comput. Mech. 60
   (2017) 69-81, doi:10.1007/s00466-017-1392-5.
.. [3] L. Frérot, G. Anciaux, V. Rey, S. Pham-Ba and J.-F. Molinari, "Tamaas: a
   library for elastic-plastic contact of periodic rough surfaces", Journal of Open
   Source Software 5 (2020) 2121, doi:10.21105/joss.02121 (``tamaas`` on PyPI).
.. [4] H. M. Westergaard, "Bearing pressures and cracks", J. Appl. Mech. 6 (1939)
   A49-A53; K. L. Johnson, *Contact Mechanics*, Cambridge University Press, 1985,
   ch. 13 (the wavy surface) and ch. 4 (Hertz).
"""

import math
import threading
import time
from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..errors import TreadexError
from ..grid import GridCoordinates

#: Default Poisson's ratio of the tread rubber (nearly incompressible, filled) [-].
DEFAULT_POISSON = 0.49
#: Relative residual of the Polonsky-Keer iteration at which a solve is converged (Tamaas's error measure) [-].
TOLERANCE = 1e-8
#: Iterations allowed per solve before it is refused as not converged [-].
MAX_ITERATIONS = 3000
#: Road kept on every side of a solved window [m]: the periodic seam stays this far from what is kept.
MARGIN = 0.05
#: Length of the segments a road strip is solved in [m] (their cores; the margins come on top).
SEGMENT = 0.3
#: Iterations between two progress reports [-].
PROGRESS_EVERY = 50

_TAMAAS = threading.Lock()  # one solve at a time: Tamaas's log level is process-wide


def check_poisson(poisson):
    """``poisson`` as a float in the open interval (0, 0.5) [-], else TreadexError.

    Examples
    --------
    >>> check_poisson(0.49)
    0.49
    """
    try:
        value = float(poisson)
    except (TypeError, ValueError):
        raise TreadexError(f"poisson: expected a number, got {poisson!r}") from None
    if not 0 < value < 0.5:
        raise TreadexError(f"poisson: must lie in (0, 0.5), got {value!r}")
    return value


def check_pressure(pressure):
    """``pressure`` as a finite float > 0 [Pa], else TreadexError."""
    value = float(_checks.as_finite_array("pressure", pressure))
    if value <= 0:
        raise TreadexError(f"pressure: the nominal pressure must be > 0, got {value!r} Pa")
    return value


def effective_modulus(modulus, poisson=DEFAULT_POISSON):
    """Plane-strain modulus of the rubber half-space, ``E* = E / (1 − ν²)`` [Pa].

    Parameters
    ----------
    modulus : float
        Young's modulus E of the tread compound [Pa].
    poisson : float, default 0.49
        Poisson's ratio ν [-], in (0, 0.5).

    Returns
    -------
    float
        E* [Pa].

    Examples
    --------
    >>> round(effective_modulus(3.585e6, 0.49) / 1e6, 3)  # the paper's 520 psi compound, MPa
    4.718
    """
    E = _checks.positive_scalar("modulus", modulus, "Pa")
    nu = check_poisson(poisson)
    return E / (1 - nu**2)


def nominal_pressure(load, footprint):
    """The nominal pressure of the half-space solve: the patch's mean pressure ``F_t / A_c`` [Pa].

    Parameters
    ----------
    load : float
        Wheel load F_t [N].
    footprint : core.contact.footprint.Footprint
        The patch; A_c is its contact area [m²].

    Returns
    -------
    float
        p0 [Pa].
    """
    load = _checks.positive_scalar("load", load, "N")
    return check_pressure(load / footprint.contact_area)


def contact_subdivision(element_size, element_width=None, contact_element_size=None):
    """How many contact cells the half-space grid puts along and across each element.

    Each element of dx × dy is divided into sx × sy equal cells, sx = ⌈dx / c⌉ and
    sy = ⌈dy / c⌉, so no cell is larger than the contact element size c.

    Parameters
    ----------
    element_size : float
        Element length dx [m].
    element_width : float, optional
        Element width dy [m], default dx.
    contact_element_size : float, optional
        Largest contact cell c [m], at most min(dx, dy); default the element size.

    Returns
    -------
    tuple of int
        (sx, sy).

    Raises
    ------
    TreadexError
        If c is larger than the element.

    Examples
    --------
    >>> contact_subdivision(1e-3, 1e-3, 0.25e-3), contact_subdivision(1e-3, 1e-3, 0.3e-3)
    ((4, 4), (4, 4))
    """
    dx = _checks.positive_scalar("element_size", element_size, "m")
    dy = dx if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    if contact_element_size is None:
        return 1, 1
    c = _checks.positive_scalar("contact_element_size", contact_element_size, "m")
    if c > min(dx, dy) * (1 + 1e-9):
        raise TreadexError(
            f"contact_element_size: {c * 1e3:g} mm is larger than the road element ({dx * 1e3:g} x {dy * 1e3:g} mm); "
            "give at most the element size"
        )
    return int(math.ceil(dx / c - 1e-9)), int(math.ceil(dy / c - 1e-9))


def element_average(field, sx, sy):
    """Block means of a contact-grid field over elements of sx × sy cells.

    Examples
    --------
    >>> element_average(np.arange(8.0).reshape(2, 4), 2, 2).tolist()
    [[2.5, 4.5]]
    """
    field = np.asarray(field, dtype=float)
    n, m = field.shape
    if n % sx or m % sy:
        raise TreadexError(f"contact grid: {n} x {m} cells is not a whole number of {sx} x {sy} elements")
    return field.reshape(n // sx, sx, m // sy, sy).mean(axis=(1, 3))


# --------------------------------------------------------------------------- one periodic solve
@dataclass(frozen=True, eq=False)  # holds arrays
class HalfspaceContact(GridCoordinates):
    """One periodic half-space solve on a contact grid (SI).

    Its coordinates (``shape``, ``x`` from the window's row 0, ``y`` from its centre
    line, ``length``, ``width``) are those of :class:`~core.grid.GridCoordinates`.
    """

    grid_array = "pressure"
    rows_from = "band"

    pressure: np.ndarray  #: contact pressure p ≥ 0 on the contact grid [Pa]
    gap: np.ndarray  #: gap between the rubber and the road, 0 in contact [m]
    dx: float  #: cell length [m]
    dy: float  #: cell width [m]
    nominal_pressure: float  #: mean pressure prescribed, p0 [Pa]
    effective_modulus: float  #: E* [Pa]
    iterations: int  #: Polonsky-Keer iterations the solve took [-]
    residual: float  #: Tamaas's error measure at the end [-]
    solve_s: float  #: wall time of the solve [s]

    def __post_init__(self):
        for name in ("pressure", "gap"):
            object.__setattr__(self, name, _checks.readonly(np.array(getattr(self, name), dtype=float)))

    @property
    def contact(self):
        """Cells in contact (p > 0) [bool]."""
        return self.pressure > 0

    @property
    def contact_fraction(self):
        """Share of the area in contact [-]."""
        return float(np.mean(self.contact))

    @property
    def pressure_max(self):
        """Largest contact pressure [Pa]."""
        return float(self.pressure.max())

    @property
    def mean_gap(self):
        """Mean gap over the area [m]."""
        return float(self.gap.mean())


class _IterationCounter:
    """A zero term of the solver's functional: Tamaas evaluates it once per iteration (and once more at the start).

    That is how the iterations are counted and progress reported, without touching the solution.
    """

    def __init__(self, tm, progress):
        counter = self

        class Term(tm.Functional):
            def computeF(self, variable, dual):  # noqa: N802 - Tamaas's name
                counter.calls += 1
                if counter.progress is not None and (counter.calls - 1) % PROGRESS_EVERY == 0 and counter.calls > 1:
                    try:
                        counter.progress(counter.calls - 1)
                    except Exception as exc:  # never raise through Tamaas's C++ loop; re-raised after the solve
                        counter.error = counter.error or exc
                return 0.0

            def computeGradF(self, variable, gradient):  # noqa: N802 - Tamaas's name
                pass

        self.calls = 0
        self.progress = progress
        self.error = None
        self.term = Term()

    @property
    def iterations(self):
        return max(self.calls - 1, 0)


def solve_halfspace(heights, dx, dy, pressure, modulus, poisson=DEFAULT_POISSON, tolerance=TOLERANCE,
                    max_iterations=MAX_ITERATIONS, progress=None):
    """Press an elastic half-space on rigid heights at a mean pressure: one periodic Polonsky-Keer solve.

    The heights are those of the rigid road (the highest points touch first); the
    grid is periodic in both directions. Tamaas's ``PolonskyKeerRey`` solver with
    the pressure as primal variable and the mean pressure as constraint [1]_ [3]_.

    Parameters
    ----------
    heights : array_like
        Road heights on the contact grid [m], shape (n, m), rows along x.
    dx, dy : float
        Cell length and width [m].
    pressure : float
        Nominal (mean) pressure p0 [Pa], > 0.
    modulus : float
        Young's modulus E of the rubber [Pa].
    poisson : float, default 0.49
        Poisson's ratio ν [-], in (0, 0.5); E* = E/(1 − ν²).
    tolerance : float, default 1e-8
        Tamaas's convergence error at which the solve stops [-].
    max_iterations : int, default 3000
        Iterations allowed before the solve is refused [-].
    progress : callable, optional
        ``progress(iterations)``, called every 50 iterations.

    Returns
    -------
    HalfspaceContact

    Raises
    ------
    TreadexError
        For bad input, or when the solver has not converged within
        ``max_iterations`` (the message gives its residual).

    Examples
    --------
    >>> x = (np.arange(64) + 0.5) / 64 * 0.01                    # one 10 mm wavelength
    >>> h = np.tile(1e-5 * np.cos(2 * np.pi * x / 0.01)[:, None], (1, 4))
    >>> s = solve_halfspace(h, 0.01 / 64, 0.001, pressure=2e5, modulus=3.585e6)
    >>> s.contact_fraction, round(s.pressure_max / 2e5 - 1, 3)   # full contact: p = p0 + π·E*·Δ/λ·cos
    (1.0, 0.074)
    """
    h = _checks.as_finite_array("heights", heights)
    if h.ndim != 2:
        raise TreadexError(f"heights: must be a 2-D grid, got shape {h.shape}")
    dx = _checks.positive_scalar("dx", dx, "m")
    dy = _checks.positive_scalar("dy", dy, "m")
    p0 = check_pressure(pressure)
    e_star = effective_modulus(modulus, poisson)
    tolerance = _checks.positive_scalar("tolerance", tolerance)
    if isinstance(max_iterations, bool) or int(max_iterations) != max_iterations or max_iterations < 1:
        raise TreadexError(f"max_iterations: must be an integer >= 1, got {max_iterations!r}")
    start = time.perf_counter()
    if np.ptp(h) == 0:  # a flat road: full contact at the nominal pressure, no solve needed
        return HalfspaceContact(pressure=np.full(h.shape, p0), gap=np.zeros(h.shape), dx=dx, dy=dy,
                                nominal_pressure=p0, effective_modulus=e_star, iterations=0, residual=0.0,
                                solve_s=time.perf_counter() - start)
    import tamaas as tm
    from tamaas.utils import log_context

    n, m = h.shape
    with _TAMAAS, log_context(tm.LogLevel.error):
        model = tm.ModelFactory.createModel(tm.model_type.basic_2d, [n * dx, m * dy], [n, m])
        model.E = float(modulus)
        model.nu = float(poisson)
        solver = tm.PolonskyKeerRey(model, np.array(h - h.max(), dtype=float, order="C"), tolerance)
        solver.max_iter = int(max_iterations) - 1  # Tamaas stops after max_iter + 1 iterations
        counter = _IterationCounter(tm, progress)
        solver.addFunctionalTerm(counter.term)
        residual = float(solver.solve(p0))
        p = np.array(model.traction, dtype=float).reshape(n, m)
        gap = np.array(model["gap"], dtype=float).reshape(n, m)
    if counter.error is not None:
        raise counter.error
    if not residual <= tolerance:  # NaN too
        raise TreadexError(
            f"half-space contact: Tamaas PolonskyKeerRey did not converge in {counter.iterations} iterations "
            f"(residual {residual:.3g} > tolerance {tolerance:.3g}) on {n} x {m} cells of {dx * 1e3:g} x "
            f"{dy * 1e3:g} mm at {p0 / 1e3:.4g} kPa; use a coarser contact grid or a smoother road"
        )
    return HalfspaceContact(pressure=np.maximum(p, 0.0), gap=np.maximum(gap, 0.0), dx=dx, dy=dy,
                            nominal_pressure=p0, effective_modulus=e_star, iterations=counter.iterations,
                            residual=residual, solve_s=time.perf_counter() - start)


# --------------------------------------------------------------------------- R on the element grid
@dataclass(frozen=True, eq=False)  # holds arrays
class HalfspacePressure:
    """Texture pressure R from a half-space solve, on the element grid, with the solve's figures (SI).

    A road strip's R (:func:`halfspace_road_pressure`) has the road's orientation
    (row 0 = first road row); a patch's (:func:`patch_halfspace_pressure`) the
    footprint's (row 0 = leading edge), 0 outside the contact.
    """

    R: np.ndarray  #: texture pressure R = max(p̄ − p0, 0) on the elements [Pa]
    pressure: np.ndarray  #: element mean p̄ of the solved contact pressure [Pa]
    contact: np.ndarray  #: share of each element's cells in contact [-]
    nominal_pressure: float  #: p0 [Pa]
    modulus: float  #: Young's modulus E [Pa]
    poisson: float  #: ν [-]
    effective_modulus: float  #: E* = E/(1 − ν²) [Pa]
    contact_cell: tuple  #: (length, width) of a contact cell [m]
    subdivision: tuple  #: (sx, sy) contact cells per element [-]
    contact_fraction: float  #: share of the solved area in contact [-]
    pressure_max: float  #: largest contact pressure on the contact grid [Pa]
    mean_gap: float  #: mean gap over the solved area [m]
    iterations: int  #: iterations of all solves [-]
    segments: int  #: solves made [-]
    residual: float  #: largest final residual [-]
    solve_s: float  #: wall time of all solves [s]

    def __post_init__(self):
        for name in ("R", "pressure", "contact"):
            object.__setattr__(self, name, _checks.readonly(np.array(getattr(self, name), dtype=float)))

    def texture_load(self, element_area, IT=None):
        """Σ R·IT·A [N]: the load R carries (IT = 1 everywhere if omitted)."""
        IT = 1.0 if IT is None else np.asarray(IT, dtype=float)
        return float(np.sum(self.R * IT) * element_area)


def _reflected(index, n):
    """Indices reflected into [0, n) as numpy's "symmetric" padding does (…, 1, 0 | 0, 1, …, n−1 | n−1, …)."""
    k = np.mod(index, 2 * n)
    return np.where(k < n, k, 2 * n - 1 - k)


def _window(heights, rows, cols, margin_rows, margin_cols):
    """Heights of rows × cols with margins: the field's own values, or its mirror image beyond its edges."""
    r = _reflected(np.arange(rows.start - margin_rows, rows.stop + margin_rows), heights.shape[0])
    c = _reflected(np.arange(cols.start - margin_cols, cols.stop + margin_cols), heights.shape[1])
    return heights[np.ix_(r, c)]


def _margins(margin, dx, dy):
    margin = float(_checks.as_finite_array("margin", margin))
    if margin < 0:
        raise TreadexError(f"margin: must be >= 0, got {margin!r} m")
    return int(math.ceil(margin / dx - 1e-9)), int(math.ceil(margin / dy - 1e-9))


def _check_subdivision(subdivision):
    try:
        sx, sy = (int(v) for v in subdivision)
    except (TypeError, ValueError):
        raise TreadexError(f"subdivision: expected (sx, sy), got {subdivision!r}") from None
    if sx < 1 or sy < 1 or (sx, sy) != tuple(subdivision):
        raise TreadexError(f"subdivision: expected two integers >= 1, got {subdivision!r}")
    return sx, sy


def halfspace_road_pressure(heights, dx, dy, pressure, modulus, poisson=DEFAULT_POISSON, subdivision=(1, 1),
                            margin=MARGIN, segment=SEGMENT, tolerance=TOLERANCE, max_iterations=MAX_ITERATIONS,
                            progress=None):
    """R over a road strip, solved once on the contact grid in overlapping segments and averaged onto the elements.

    The strip's element rows are cut into ⌈length / segment⌉ near-equal segments.
    Each is solved (:func:`solve_halfspace`) with ``margin`` of road on every side,
    taken from the strip where it goes on and from its mirror image beyond its ends
    and sides; the core of each solve is kept. R = max(p̄ − p0, 0) per element.

    Parameters
    ----------
    heights : array_like
        Road heights on the contact grid [m], (N·sx, M·sy), rows along the road.
    dx, dy : float
        Contact cell length and width [m].
    pressure : float
        Nominal pressure p0 [Pa] (:func:`nominal_pressure`).
    modulus : float
        Young's modulus E of the rubber [Pa].
    poisson : float, default 0.49
        Poisson's ratio ν [-], in (0, 0.5).
    subdivision : tuple of int, default (1, 1)
        Contact cells (sx, sy) per element (:func:`contact_subdivision`).
    margin : float, default 0.05
        Road solved beyond each side of a segment's core [m]; 0 solves each segment
        as a periodic cell.
    segment : float or None, default 0.3
        Core length of a segment [m]; None solves the strip in one piece.
    tolerance, max_iterations
        As in :func:`solve_halfspace`.
    progress : callable, optional
        ``progress(segment, segments, iterations)``: segment 0 … segments − 1 under
        way, its iterations so far.

    Returns
    -------
    HalfspacePressure
        On the N × M elements, in the road's orientation.
    """
    h = _checks.as_finite_array("heights", heights)
    if h.ndim != 2:
        raise TreadexError(f"heights: must be a 2-D grid, got shape {h.shape}")
    dx = _checks.positive_scalar("dx", dx, "m")
    dy = _checks.positive_scalar("dy", dy, "m")
    sx, sy = _check_subdivision(subdivision)
    p0 = check_pressure(pressure)
    e_star = effective_modulus(modulus, poisson)
    if h.shape[0] % sx or h.shape[1] % sy:
        raise TreadexError(f"heights: {h.shape[0]} x {h.shape[1]} cells is not a whole number of elements of "
                           f"{sx} x {sy} cells")
    rows, cols = h.shape[0] // sx, h.shape[1] // sy
    margin_rows, margin_cols = _margins(margin, dx, dy)
    if segment is None:
        count = 1
    else:
        segment = _checks.positive_scalar("segment", segment, "m")
        count = max(1, int(round(h.shape[0] * dx / segment)))
    bounds = np.linspace(0, rows, min(count, rows) + 1).round().astype(int)
    p_elements = np.empty((rows, cols))
    share = np.empty((rows, cols))
    touching = gap_sum = iterations = 0
    pressure_max, residual, elapsed = 0.0, 0.0, 0.0
    for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        report = None if progress is None else (lambda i, k=k: progress(k, len(bounds) - 1, i))
        if report is not None:
            report(0)
        window = _window(h, slice(a * sx, b * sx), slice(0, h.shape[1]), margin_rows, margin_cols)
        solved = solve_halfspace(window, dx, dy, p0, modulus, poisson, tolerance, max_iterations, report)
        core = (slice(margin_rows, margin_rows + (b - a) * sx), slice(margin_cols, margin_cols + h.shape[1]))
        p, gap = solved.pressure[core], solved.gap[core]
        p_elements[a:b] = element_average(p, sx, sy)
        share[a:b] = element_average(p > 0, sx, sy)
        touching += int(np.count_nonzero(p > 0))
        gap_sum += float(gap.sum())
        pressure_max = max(pressure_max, float(p.max()))
        iterations += solved.iterations
        residual = max(residual, solved.residual)
        elapsed += solved.solve_s
    return HalfspacePressure(
        R=np.maximum(p_elements - p0, 0.0), pressure=p_elements, contact=share, nominal_pressure=p0,
        modulus=float(modulus), poisson=float(poisson), effective_modulus=e_star, contact_cell=(dx, dy),
        subdivision=(sx, sy), contact_fraction=touching / h.size, pressure_max=pressure_max, mean_gap=gap_sum / h.size,
        iterations=iterations, segments=len(bounds) - 1, residual=residual, solve_s=elapsed,
    )


def patch_halfspace_pressure(footprint, road, start_row=0, pressure=None, modulus=None, poisson=DEFAULT_POISSON,
                             margin=MARGIN, tolerance=TOLERANCE, max_iterations=MAX_ITERATIONS, progress=None):
    """R under a footprint placed on a road, from one half-space solve of the road under the patch.

    The patch covers the road rows ``start_row … start_row + n − 1`` (element rows,
    as :func:`core.road.patch_heights`), centred across the road. The solve covers
    that area with ``margin`` of road around it (the road's mirror image beyond its
    edges). R is 0 outside the footprint's contact elements, and the figures
    (contact fraction, largest pressure, mean gap) are taken over the contact
    grid cells of those elements.

    Parameters
    ----------
    footprint : core.contact.footprint.Footprint
        The patch (its mask and element size).
    road : core.road.RoadSurface
        The road on the contact grid: its dx and dy divide the footprint's a whole
        number of times (1 or more).
    start_row : int, default 0
        Road element row under the trailing edge.
    pressure : float
        Nominal pressure p0 [Pa] (:func:`nominal_pressure`).
    modulus : float
        Young's modulus E of the rubber [Pa].
    poisson, margin, tolerance, max_iterations
        As in :func:`halfspace_road_pressure`.
    progress : callable, optional
        ``progress(iterations)``.

    Returns
    -------
    HalfspacePressure
        On the patch, footprint orientation (row 0 = leading edge).
    """
    sx, sy = (_whole_ratio(name, a, b) for name, a, b in (("dx", footprint.dx, road.dx), ("dy", footprint.dy, road.dy)))
    if pressure is None or modulus is None:
        raise TreadexError("patch_halfspace_pressure: give the nominal pressure and the rubber's modulus")
    p0 = check_pressure(pressure)
    e_star = effective_modulus(modulus, poisson)
    n, m = footprint.shape
    start_row = int(start_row)
    if start_row < 0:
        raise TreadexError(f"start_row: must be >= 0, got {start_row}")
    rows, cols = road.shape[0] // sx, road.shape[1] // sy
    if start_row + n > rows:
        raise TreadexError(f"road: {road.length:.6g} m long, shorter than the {(start_row + n) * footprint.dx:.6g} m "
                           "needed (the patch rows from the start row)")
    if m > cols:
        raise TreadexError(f"road: {road.width * 1e3:g} mm wide, narrower than the {m * footprint.dy * 1e3:g} mm patch")
    first = (cols - m) // 2
    margin_rows, margin_cols = _margins(margin, road.dx, road.dy)
    row_cells = slice(start_row * sx, (start_row + n) * sx)
    col_cells = slice(first * sy, (first + m) * sy)
    window = _window(np.asarray(road.heights), row_cells, col_cells, margin_rows, margin_cols)
    solved = solve_halfspace(window, road.dx, road.dy, p0, modulus, poisson, tolerance, max_iterations, progress)
    core = (slice(margin_rows, margin_rows + n * sx), slice(margin_cols, margin_cols + m * sy))
    p, gap = solved.pressure[core][::-1], solved.gap[core][::-1]  # cell rows reversed: row 0 at the leading edge
    mask = np.asarray(footprint.mask, dtype=bool)
    cells = np.repeat(np.repeat(mask, sx, axis=0), sy, axis=1)
    p_elements = element_average(p, sx, sy)
    return HalfspacePressure(
        R=np.where(mask, np.maximum(p_elements - p0, 0.0), 0.0), pressure=p_elements,
        contact=element_average(p > 0, sx, sy), nominal_pressure=p0, modulus=float(modulus), poisson=float(poisson),
        effective_modulus=e_star, contact_cell=(road.dx, road.dy), subdivision=(sx, sy),
        contact_fraction=float(np.mean(p[cells] > 0)), pressure_max=float(p[cells].max()),
        mean_gap=float(gap[cells].mean()), iterations=solved.iterations, segments=1, residual=solved.residual,
        solve_s=solved.solve_s,
    )


def _whole_ratio(name, element, cell):
    """Contact cells per element along one axis: a whole number ≥ 1, else TreadexError."""
    ratio = element / cell
    whole = int(round(ratio))
    if whole < 1 or abs(ratio - whole) > 1e-6 * ratio:
        raise TreadexError(
            f"road: contact cell {name} {cell * 1e3:g} mm does not divide the footprint's element {element * 1e3:g} mm "
            "a whole number of times; build the road on the contact grid"
        )
    return whole
