"""The rolling tire: Eq. 7-8 at every step, for all steps at once.

At step k the patch (fixed) holds material rows ``m = k − i + n − 1`` of the tread
band and the road (see :mod:`core.rolling.kinematics`). Eq. 8 gives

    P_avg(k) = (F_t/A − Σ R·IT) / Σ G·T

and every output is a weighted sum over the patch of the two moving fields
``T`` and ``Q = R·IT`` (R acts on the share C of each element inside the outline):

    S_W[U](k) = Σ_i Σ_j W[i, j] · U[k − i + n − 1, j]

a cross-correlation along the rolling direction, summed over the columns.
All of them are computed with FFTs for all steps at once (cost ~ (K+n)·m·log per
weight instead of K·n·m); weights that act per column (totals, lateral moments,
lateral bands, ribs) share one spectrum. Frames are built only when asked. The total force
is constant by construction (Eq. 5 holds at each step): the excitation lives in
how the force is distributed — its centre, its moments, and the zone forces.
"""

from dataclasses import dataclass, field

import numpy as np
import scipy.fft

from .. import _checks
from ..budget import ROLL_BYTES_PER_ELEMENT
from ..errors import TextureOverloadError, TreadexError
from ..grid import material_rows, patch_coordinates
from .kinematics import material_tread_rows
from .result import RollingResult


@dataclass(frozen=True)
class RollingInput:
    """The arrays of one run, already on one grid (SI)."""

    G: np.ndarray  #: patch global distribution, (n, m) [-]
    T_band: np.ndarray  #: tread band T, (N_c, m) [-]
    IT_band: np.ndarray  #: tread band IT, (N_c, m) [-]
    R_road: np.ndarray  #: road texture pressure, (≥ K+n−1, m) [Pa]
    load: float  #: F_t [N]
    dx: float  #: element length along rolling [m]
    dy: float  #: element width [m]
    zones: dict = field(default_factory=dict)  #: name → (n, m) bool mask
    probes: tuple = ()  #: (row, column) elements of the patch
    start_row: int = 0  #: tread row at the leading edge at step 0
    contact: np.ndarray = None  #: share of each element inside the outline, (n, m) in [0, 1]; weights R; default G > 0

    def __post_init__(self):
        G = _checks.as_finite_array("G", self.G)
        if G.ndim != 2:
            raise TreadexError(f"G: must be a 2-D patch, got shape {G.shape}")
        _checks.non_negative("G", G)
        n, m = G.shape
        arrays = {"G": G}
        for name in ("T_band", "IT_band", "R_road"):
            array = _checks.as_finite_array(name, getattr(self, name))
            if array.ndim != 2 or array.shape[1] != m:
                raise TreadexError(f"{name}: must have {m} columns like the patch, got shape {array.shape}")
            arrays[name] = array
        _checks.same_shape(T_band=arrays["T_band"], IT_band=arrays["IT_band"])
        _checks.in_range("T_band", arrays["T_band"], 0.0, 1.0)
        _checks.binary("IT_band", arrays["IT_band"])
        _checks.non_negative("R_road", arrays["R_road"])
        contact = (G > 0).astype(float) if self.contact is None else _checks.as_finite_array("contact", self.contact)
        if contact.shape != (n, m):
            raise TreadexError(f"contact: shape {contact.shape} differs from the patch {(n, m)}")
        _checks.in_range("contact", contact, 0.0, 1.0)
        arrays["contact"] = contact
        zones = {}
        for name, mask in dict(self.zones).items():
            if np.shape(mask) != (n, m):
                raise TreadexError(f"zone {name!r}: mask shape {np.shape(mask)} differs from the patch {(n, m)}")
            zones[str(name)] = np.asarray(mask, bool)
        probes = []
        for probe in self.probes:
            try:
                i, j = (int(v) for v in probe)
            except (TypeError, ValueError):
                raise TreadexError(f"probe: expected (row, column), got {probe!r}") from None
            if not (0 <= i < n and 0 <= j < m):
                raise TreadexError(f"probe {(i, j)}: outside the patch of {n} × {m} elements")
            probes.append((i, j))
        if isinstance(self.start_row, bool) or int(self.start_row) != self.start_row:
            raise TreadexError(f"start_row: must be an integer, got {self.start_row!r}")
        for name, value in arrays.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "zones", zones)
        object.__setattr__(self, "probes", tuple(probes))
        object.__setattr__(self, "start_row", int(self.start_row))
        object.__setattr__(self, "load", _checks.positive_scalar("load", self.load, "N"))
        object.__setattr__(self, "dx", _checks.positive_scalar("dx", self.dx, "m"))
        object.__setattr__(self, "dy", _checks.positive_scalar("dy", self.dy, "m"))

    @property
    def area(self):
        """Element area dx·dy [m²]."""
        return self.dx * self.dy


def material_fields(setup, kinematics):
    """The moving fields T[m, j] and Q[m, j] = R·IT along the material rows m."""
    n = setup.G.shape[0]
    rows = material_tread_rows(kinematics.steps, n, setup.T_band.shape[0], setup.start_row)
    T = setup.T_band[rows]
    Q = setup.R_road[: rows.size] * setup.IT_band[rows]
    return T, Q


def _per_column_factors(weight, support):
    """v with ``weight == v[None, :]`` wherever ``support`` holds (a weight that acts per column), else None."""
    n, m = weight.shape
    first = np.argmax(support, axis=0)  # first supported row of each column (0 if none)
    v = np.where(support.any(axis=0), weight[first, np.arange(m)], 0.0)
    if np.array_equal(np.where(support, weight, 0.0), np.where(support, v[None, :], 0.0)):
        return v
    return None


def _correlate(weights, kernel, field_spectrum, length, steps):
    """S_W(k) for every weight ``w·kernel`` against one moving field (given as its rfft).

    Weights that are constant down each supported column of the kernel (ones, the
    lateral coordinate, lateral bands, ribs) share one kernel spectrum and reduce to a
    matrix product; the others (row-dependent: x, edge bands) get a spectrum each.
    """
    out = np.empty((len(weights), steps))
    support = kernel != 0
    factors = [_per_column_factors(np.broadcast_to(w, kernel.shape), support) for w in weights]
    columnwise = [z for z, v in enumerate(factors) if v is not None]
    general = [z for z, v in enumerate(factors) if v is None]
    if columnwise:
        kernel_spectrum = scipy.fft.rfft(kernel[::-1], n=length, axis=0, workers=-1)  # rows flipped: r = n−1−i
        per_column = kernel_spectrum.conj() * field_spectrum  # (frequencies, columns)
        V = np.array([factors[z] for z in columnwise]).T  # (columns, weights)
        out[columnwise] = scipy.fft.irfft(per_column @ V, n=length, axis=0, workers=-1)[:steps].T
    for z in general:
        spectrum = scipy.fft.rfft((weights[z] * kernel)[::-1], n=length, axis=0, workers=-1)
        out[z] = scipy.fft.irfft((spectrum.conj() * field_spectrum).sum(axis=1), n=length)[:steps]
    return out


def validate_rolling_input(setup, kinematics):
    """Check that the run fits the inputs (road length, patch rows, grid); raise TreadexError."""
    n = setup.G.shape[0]
    if setup.R_road.shape[0] < kinematics.road_rows_needed:
        raise TreadexError(
            f"road: {setup.R_road.shape[0]} rows ({setup.R_road.shape[0] * setup.dx:.6g} m) is shorter than "
            f"the {kinematics.road_rows_needed} rows ({kinematics.road_rows_needed * setup.dx:.6g} m) the run needs"
        )
    if kinematics.patch_rows != n:
        raise TreadexError(f"kinematics: patch_rows {kinematics.patch_rows} differs from G rows {n}")
    # the tread and road strips swept through the patch, with their spectra
    _checks.grid_size(f"run of {kinematics.steps} steps", kinematics.steps + n, setup.G.shape[1],
                      ROLL_BYTES_PER_ELEMENT)
    if abs(kinematics.element_length - setup.dx) > 1e-12 * setup.dx:
        raise TreadexError(f"kinematics: element_length {kinematics.element_length} m differs from dx {setup.dx} m")


def _same_tread_side(setup, kinematics, previous):
    """True when ``previous`` (a RollingResult) rolled the same tread through the same patch and zones."""
    if previous is None or previous.tread_sums is None or previous.kinematics.steps != kinematics.steps:
        return False
    old = previous.setup
    if old.start_row != setup.start_row or list(old.zones) != list(setup.zones):
        return False
    same = [(old.G, setup.G), (old.T_band, setup.T_band), (old.dx, setup.dx), (old.dy, setup.dy)]
    same += [(old.zones[name], setup.zones[name]) for name in setup.zones]
    return all(a is b or np.array_equal(a, b) for a, b in same)


def roll(setup, kinematics, previous=None):
    """Solve Eq. 7-8 at every step of a run and reduce to histories (fast path).

    Parameters
    ----------
    setup : RollingInput
        Patch G, tread band T/IT, road R, load, grid and requested zones/probes.
    kinematics : RollingKinematics
        Steps and time step of the run.
    previous : RollingResult, optional
        An earlier run; when it rolled the same tread through the same patch and zones
        (checked value by value), its tread-side sums Σ w·G·T are reused and only the
        road side is computed: a new road costs half a run.

    Returns
    -------
    RollingResult
        Histories of P_avg, total force, CoP, moments, zone and probe forces, with
        frames on demand.
    """
    validate_rolling_input(setup, kinematics)
    G = np.asarray(setup.G, float)
    n, m = G.shape
    K = kinematics.steps
    A = setup.area
    x, y = patch_coordinates(G.shape, setup.dx, setup.dy)
    T, Q = material_fields(setup, kinematics)
    length = scipy.fft.next_fast_len(T.shape[0], real=True)
    Q_spectrum = scipy.fft.rfft(Q, n=length, axis=0, workers=-1)

    ones = np.ones((n, m))
    X = np.broadcast_to(x[:, None], (n, m))
    Y = np.broadcast_to(y[None, :], (n, m))
    masks = [np.asarray(mask, float) for mask in setup.zones.values()]
    base = [ones, X, Y, *masks]
    if _same_tread_side(setup, kinematics, previous):
        on_T = previous.tread_sums
    else:
        on_T = _correlate(base, G, scipy.fft.rfft(T, n=length, axis=0, workers=-1), length, K)
        on_T.setflags(write=False)  # shared with later runs on other roads
    inside = setup.contact
    on_Q = _correlate(base, inside, Q_spectrum, length, K)

    bearing, texture = on_T[0], on_Q[0]
    bad = np.flatnonzero(bearing <= 1e-12 * max(1.0, np.abs(bearing).max()))
    if bad.size:
        k = int(bad[0])
        raise TreadexError(f"step {k} (t = {k * kinematics.time_step:.6g} s): sum(G*T) is 0, "
                           "no load-bearing tread in the patch")
    p_avg = (setup.load / A - texture) / bearing
    negative = np.flatnonzero(p_avg < 0)
    if negative.size:
        k = int(negative[0])
        raise TextureOverloadError(
            f"P_avg: is {p_avg[k]:.6g} Pa < 0 at step {k} (t = {k * kinematics.time_step:.6g} s): the texture "
            f"pressure carries {texture[k] * A:.6g} N, more than the load {setup.load:.6g} N; lower the bedding "
            "stiffness or raise the reference percentile"
        )
    forces = A * (p_avg * on_T + on_Q)  # [total, pitching moment, rolling moment, zones...]
    probe_rows = np.array([p[0] for p in setup.probes], int)
    probe_cols = np.array([p[1] for p in setup.probes], int)
    material = material_rows(np.arange(K), n)[:, probe_rows]
    probe_force = A * (G[probe_rows, probe_cols] * T[material, probe_cols] * p_avg[:, None]
                       + inside[probe_rows, probe_cols] * Q[material, probe_cols])
    return RollingResult(
        setup=setup,
        kinematics=kinematics,
        p_avg=p_avg,
        total_force=forces[0],
        pitching_moment=forces[1],
        rolling_moment=forces[2],
        zone_force={name: forces[3 + z] for z, name in enumerate(setup.zones)},
        probe_force=probe_force.T.copy(),
        tread_sums=on_T,
    )
