"""Transient plane-strain FE of a tread block: carcass-line FRF and natural frequency.

An impulsive, band-limited contact pressure is applied at the top of a block on
its symmetry line (paper Fig. 2-3); the block stands on its undertread and on a
rubber base standing for the infinite medium of the rod model (Fig. 7). Time
integration is Newmark's average-acceleration rule (β = 1/4, γ = 1/2,
unconditionally stable, no numerical damping) with the consistent mass matrix;
there is no material damping. The vertical stress at the carcass-line nodes
A-D (symmetry line to block edge, Fig. 2) over the driving-point stress gives
the frequency response function (Fig. 5-6).

The driving-point stress is the applied contact pressure: the pulse acts as a
uniform pressure over one element on each side of the symmetry line, so by
traction equilibrium it *is* σ_yy at the driving point, free of the mesh-
dependent singularity of a nodal point force.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Eq. 1-3, Fig. 1-7.
.. [2] N. M. Newmark, "A method of computation for structural dynamics",
   J. Eng. Mech. Div. ASCE 85 (1959) 67-94.
"""

import math
from dataclasses import dataclass

import numpy as np

from .._checks import positive_scalar
from ..budget import FE_BYTES_PER_STEP, check_memory
from ..errors import TreadexError
from ..paper import UPPER_FREQUENCY
from . import plane_strain as fe
from .dynamics import (
    frequency_resolution,
    rod_natural_frequencies,
    spectral_lines,
    time_increment,
    wavelength,
)
from .section import (
    TreadSection,
    check_element_size,
    mesh_block_on_base,
    required_element_size,
)

#: Growth of the base mesh beyond the fine zone, per element [-].
BASE_GROWTH = 1.15


@dataclass(frozen=True)
class TreadFRF:
    """Transient response of a tread block to a band-limited contact pulse (SI)."""

    time: np.ndarray  #: sample times n·t, n = 1..N [s]
    drive_stress: np.ndarray  #: driving-point pressure (compression positive) [Pa]
    carcass_stress: np.ndarray  #: (N, 4) −σ_yy at carcass nodes A-D [Pa]
    node_x: np.ndarray  #: x of nodes A-D from the symmetry line [m]
    frequencies: np.ndarray  #: spectral lines 0..upper_frequency [Hz]
    magnitude: np.ndarray  #: (lines, 4) |FRF| carcass node / driving point [-]
    phase_deg: np.ndarray  #: (lines, 4) unwrapped FRF phase [deg]
    peak_frequency: float  #: line of largest |FRF| at node A, above 0 Hz [Hz]
    rod_frequency: float  #: quarter-wave rod C/(4H), Eq. 1 and Fig. 7 [Hz]
    frequency_resolution: float  #: 1/(N·t) [Hz]
    time_step: float  #: t [s]
    element_size: float  #: h in and near the tread [m]
    base_depth: float  #: base depth below the carcass line [m]
    base_width: float  #: half-width of the model [m]
    reflection_time: float  #: earliest arrival of a P-wave reflection at nodes A-D [s]
    degrees_of_freedom: int  #: unknowns of the FE model [-]


@dataclass(frozen=True)
class TreadModes:
    """Natural frequencies of a plane-strain model (modal estimate, eigsh on K, M)."""

    frequencies: np.ndarray  #: lowest natural frequencies, ascending [Hz]
    vertical_mass_fraction: np.ndarray  #: effective vertical mass / total mass, per mode [-]
    vertical_frequency: float  #: frequency of the mode with the largest vertical mass [Hz]


def band_limited_pulse(time_step, steps, upper_frequency=UPPER_FREQUENCY, taps=None):
    """Impulsive force history: a Hann-windowed low-pass FIR impulse response (Fig. 3).

    The paper made its load increments by inverse-transforming a digitally
    filtered spectrum; a linear-phase FIR low-pass (``scipy.signal.firwin``) is
    exactly such a pulse, flat in the pass band and −6 dB at the cutoff.

    Parameters
    ----------
    time_step : float
        Sampling increment t [s].
    steps : int
        Number of samples N [-].
    upper_frequency : float, default 2500
        Cutoff frequency [Hz]; must lie below the Nyquist frequency 1/(2t).
    taps : int, optional
        Odd FIR length; default about N/2 (65 for N = 128).

    Returns
    -------
    numpy.ndarray
        N samples at t, 2t, ..., N·t, peak 1 [-].

    Examples
    --------
    >>> pulse = band_limited_pulse(1.25e-5, 128)
    >>> pulse.shape, float(pulse.max())
    ((128,), 1.0)
    """
    from scipy.signal import firwin

    dt = positive_scalar("time_step", time_step, "s")
    count = spectral_lines(steps) * 2 + steps % 2  # validates the count
    cutoff = positive_scalar("upper_frequency", upper_frequency, "Hz")
    if cutoff >= 0.5 / dt:
        raise TreadexError(
            f"upper_frequency: must be below the Nyquist frequency {0.5 / dt:g} Hz, got {cutoff!r}"
        )
    if taps is None:
        taps = count // 2 + 1 - (count // 2) % 2
    if isinstance(taps, bool) or int(taps) != taps or taps < 3 or taps % 2 == 0 or taps > count:
        raise TreadexError(f"taps: must be an odd integer in [3, {count}], got {taps!r}")
    pulse = np.zeros(count)
    pulse[: int(taps)] = firwin(int(taps), cutoff, window="hann", fs=1.0 / dt)
    return pulse / pulse.max()


def reflection_arrival_time(section, base_depth, base_width):
    """Earliest arrival of a base-boundary reflection at the carcass nodes [s].

    Method of images with the plane-strain dilatational speed, the fastest wave:
    the bottom reflection travels ``d + H + 2D`` to node A, the side reflection
    ``sqrt((2X − w/2)² + (d + H)²)`` to node D.

    Parameters
    ----------
    section : TreadSection
        Geometry and compound.
    base_depth : float
        Base depth D below the carcass line [m].
    base_width : float
        Model half-width X from the symmetry line [m].

    Returns
    -------
    float
        Arrival time [s].
    """
    depth = positive_scalar("base_depth", base_depth, "m")
    width = positive_scalar("base_width", base_width, "m")
    top = section.contact_height
    bottom = top + 2 * depth
    side = math.hypot(2 * width - section.block_width / 2, top)
    return min(bottom, side) / section.dilatational_wave_speed


def reflection_free_base(section, duration, margin=1.05):
    """Base depth and half-width whose reflections arrive after ``duration`` [m].

    Inverts :func:`reflection_arrival_time` with a safety ``margin`` on the path.

    Parameters
    ----------
    section : TreadSection
        Geometry and compound.
    duration : float
        Time window N·t [s].
    margin : float, default 1.05
        Path-length safety factor [-].

    Returns
    -------
    tuple of float
        (base_depth, base_width) [m].
    """
    path = margin * section.dilatational_wave_speed * positive_scalar("duration", duration, "s")
    top = section.contact_height
    depth = max((path - top) / 2, section.block_width)
    width = (math.sqrt(max(path**2 - top**2, 0.0)) + section.block_width / 2) / 2
    return depth, max(width, section.block_width)


def newmark_average_acceleration(stiffness, mass, load, amplitudes, time_step, output):
    """Integrate ``M ü + K u = load·a(t)`` from rest with Newmark's average acceleration.

    β = 1/4, γ = 1/2 [2]_: ``K_eff = K + 4 M / t²`` is factorised once.

    Parameters
    ----------
    stiffness, mass : scipy.sparse matrix
        K [N/m] and M [kg] of the free DOFs.
    load : numpy.ndarray
        Spatial load vector [N per unit amplitude].
    amplitudes : numpy.ndarray
        Load amplitude at t, 2t, ..., N·t (zero at t = 0) [-].
    time_step : float
        t [s].
    output : numpy.ndarray
        (k, n_dof) matrix applied to the displacement at each step.

    Returns
    -------
    numpy.ndarray
        (N, k) outputs at t, 2t, ..., N·t.
    """
    from scipy.sparse.linalg import splu

    dt = positive_scalar("time_step", time_step, "s")
    a0, a1 = 4.0 / dt**2, 4.0 / dt
    # minimum-degree ordering on A+Aᵀ suits the symmetric K_eff: ~3x less fill than COLAMD
    solver = splu((stiffness + a0 * mass).tocsc(), permc_spec="MMD_AT_PLUS_A")
    u = np.zeros(stiffness.shape[0])
    v = np.zeros_like(u)
    a = np.zeros_like(u)  # at rest and unloaded at t = 0
    history = np.empty((len(amplitudes), output.shape[0]))
    for n, amplitude in enumerate(amplitudes):
        u_new = solver.solve(amplitude * load + mass @ (a0 * u + a1 * v + a))
        a_new = a0 * (u_new - u) - a1 * v - a
        v = v + 0.5 * dt * (a + a_new)
        u, a = u_new, a_new
        history[n] = output @ u
    return history


def _step_count(steps):
    """``steps`` as an int >= 8 (any count: numpy's FFT needs no power of two)."""
    valid = isinstance(steps, (int, np.integer, float)) and not isinstance(steps, bool)
    if not valid or not math.isfinite(steps) or int(steps) != steps or steps < 8:
        raise TreadexError(f"steps: must be an integer >= 8, got {steps!r}")
    return int(steps)


def carcass_nodes(section):
    """x of the carcass-line nodes A-D: symmetry line to block edge in equal steps [m]."""
    return np.linspace(0.0, section.block_width / 2, 4)


def tread_frf(section=None, element_size=None, time_step=None, steps=128, upper_frequency=UPPER_FREQUENCY,
              amplitude=1.0e4, base_depth=None, base_width=None):
    """FRF from driving-point to carcass-line vertical stress of a tread block (Fig. 4-6).

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound (groove and rib are not modelled: one block).
    element_size : float, optional
        Element size in the tread [m]; default C/(16 f), the 16-per-wavelength
        rule. A coarser size warns (:class:`~core.mechanics.section.TreadMeshWarning`).
    time_step : float, optional
        t [s]; default Eq. 3, (C/f)/C/32 = 0.0125 ms at 2,500 Hz.
    steps : int, default 128
        Number of steps N; any count >= 8 (numpy's FFT needs no power of two).
    upper_frequency : float, default 2500
        Upper frequency of interest f [Hz]: pulse cutoff and last FRF line.
    amplitude : float, default 1e4
        Peak driving-point pressure [Pa] (the response is linear in it).
    base_depth, base_width : float, optional
        Base size [m]; default :func:`reflection_free_base` of the window N·t.
        Given sizes whose reflections arrive inside the window raise.

    Returns
    -------
    TreadFRF
    """
    from skfem import condense

    section = TreadSection() if section is None else section
    if not isinstance(section, TreadSection):
        raise TreadexError(f"section: expected a TreadSection, got {type(section).__name__}")
    fmax = positive_scalar("upper_frequency", upper_frequency, "Hz")
    steps = _step_count(steps)
    check_memory("steps", steps, "time steps", FE_BYTES_PER_STEP)
    speed = section.bar_wave_speed
    if time_step is None:
        time_step = time_increment(wavelength(speed, fmax), speed)
    dt = positive_scalar("time_step", time_step, "s")
    if element_size is None:
        element_size = required_element_size(section, fmax)
    h = positive_scalar("element_size", element_size, "m")
    check_element_size(section, h, fmax)
    pressure = positive_scalar("amplitude", amplitude, "Pa")
    window = steps * dt
    drive = band_limited_pulse(dt, steps, fmax)  # validates fmax against Nyquist before meshing
    if 1.0 / window > fmax * (1 + 1e-9):
        raise TreadexError(
            f"steps: {steps} steps of {dt:g} s resolve {1 / window:g} Hz, no spectral line up to "
            f"{fmax:g} Hz; use >= {math.ceil(1 / (fmax * dt) - 1e-9)} steps"
        )
    auto_depth, auto_width = reflection_free_base(section, window)
    depth = auto_depth if base_depth is None else positive_scalar("base_depth", base_depth, "m")
    width = auto_width if base_width is None else positive_scalar("base_width", base_width, "m")
    arrival = reflection_arrival_time(section, depth, width)
    if arrival < window:
        raise TreadexError(
            f"base_depth: reflections reach the carcass line at {arrival * 1e3:.3g} ms, inside the "
            f"{window * 1e3:.3g} ms window; use base_depth >= {auto_depth:.3g} m and "
            f"base_width >= {auto_width:.3g} m"
        )
    # shear waves need the fine mesh only as far as they can go and come back
    fine = section.shear_wave_speed * window / 2 + section.contact_height
    coarse = section.dilatational_wave_speed / fmax / 16
    mesh = mesh_block_on_base(section, h, depth, width, coarse_size=max(coarse, h), fine_extent=fine)
    basis = fe.vector_basis(mesh.mesh)
    K = fe.stiffness(basis, section.modulus, section.poisson_ratio)
    M = fe.mass(basis, section.density)
    fixed = np.unique(np.concatenate([basis.get_dofs("fixed").all(), fe.dofs(basis, "symmetry", "x")]))
    free = np.setdiff1d(np.arange(basis.N), fixed)
    patch = mesh.mesh.facets_satisfying(
        lambda x: (np.abs(x[1] - mesh.contact_y) < 1e-9 * mesh.contact_y) & (x[0] < h * (1 + 1e-9)),
        boundaries_only=True,
    )
    load = fe.boundary_load(basis, patch) * pressure
    nodes = carcass_nodes(section)
    stress = fe.vertical_stress_operator(
        basis, section.modulus, section.poisson_ratio, np.vstack([nodes, np.zeros_like(nodes)])
    )
    Kf, Mf = condense(K, D=fixed, expand=False), condense(M, D=fixed, expand=False)
    carcass = newmark_average_acceleration(Kf, Mf, load[free], drive, dt, stress[:, free])
    drive_stress = pressure * drive
    # ratio of spectra; lines up to the upper frequency of interest
    lines = np.fft.rfftfreq(steps, dt)
    keep = lines <= fmax * (1 + 1e-9)
    transfer = np.fft.rfft(carcass, axis=0)[keep] / np.fft.rfft(drive_stress)[keep, None]
    magnitude = np.abs(transfer)
    phase = np.degrees(np.unwrap(np.angle(transfer), axis=0))
    above_zero = np.flatnonzero(lines[keep] > 0)
    peak = float(lines[keep][above_zero[np.argmax(magnitude[above_zero, 0])]])
    return TreadFRF(
        time=dt * np.arange(1, steps + 1),
        drive_stress=drive_stress,
        carcass_stress=carcass,
        node_x=nodes,
        frequencies=lines[keep],
        magnitude=magnitude,
        phase_deg=phase,
        peak_frequency=peak,
        rod_frequency=float(rod_natural_frequencies(speed, section.tread_height, 1)[0]),
        frequency_resolution=frequency_resolution(dt, steps),
        time_step=dt,
        element_size=h,
        base_depth=depth,
        base_width=width,
        reflection_time=arrival,
        degrees_of_freedom=int(free.size),
    )


def plane_strain_modes(mesh, section, count=6, clamped=("carcass",), rollers=("symmetry",)):
    """Lowest natural frequencies of a plane-strain mesh, ``eigsh`` on (K, M).

    Parameters
    ----------
    mesh : skfem.MeshQuad
        Mesh with named boundaries.
    section : TreadSection
        Compound (E, ν, ρ).
    count : int, default 6
        Number of modes [-].
    clamped : tuple of str
        Boundaries with u = 0.
    rollers : tuple of str
        Boundaries with u_x = 0 (symmetry lines).

    Returns
    -------
    TreadModes
    """
    from scipy.sparse.linalg import eigsh
    from skfem import condense

    if isinstance(count, bool) or int(count) != count or count < 1:
        raise TreadexError(f"count: must be an integer >= 1, got {count!r}")
    basis = fe.vector_basis(mesh)
    K = fe.stiffness(basis, section.modulus, section.poisson_ratio)
    M = fe.mass(basis, section.density)
    fixed = [basis.get_dofs(name).all() for name in clamped]
    fixed += [fe.dofs(basis, name, "x") for name in rollers]
    fixed = np.unique(np.concatenate(fixed))
    Kf, Mf = condense(K, D=fixed, expand=False), condense(M, D=fixed, expand=False)
    values, vectors = eigsh(Kf.tocsc(), k=int(count), M=Mf.tocsc(), sigma=0.0, which="LM")
    order = np.argsort(values)
    values, vectors = values[order], vectors[:, order]
    vertical = np.zeros(basis.N)
    vertical[basis.nodal_dofs[1]] = 1.0
    vertical[np.concatenate([basis.facet_dofs[1], basis.interior_dofs[1]])] = 1.0
    rigid = np.delete(vertical, fixed)
    participation = vectors.T @ (Mf @ rigid)  # eigsh vectors are M-orthonormal
    total = rigid @ (Mf @ rigid)
    fraction = participation**2 / total
    frequencies = np.sqrt(np.maximum(values, 0.0)) / (2 * np.pi)
    return TreadModes(frequencies, fraction, float(frequencies[np.argmax(fraction)]))


def tread_modes(section=None, element_size=None, count=6, upper_frequency=UPPER_FREQUENCY):
    """Modal estimate of the tread natural frequency: the block clamped at the carcass line.

    The block and its undertread (periodic with the groove spacing) on a rigid
    carcass: the FE counterpart of the quarter-wave rod fixed at its base.

    Parameters
    ----------
    section : TreadSection, optional
        Geometry and compound.
    element_size : float, optional
        Element size [m]; default C/(16 f).
    count : int, default 6
        Modes to compute [-].
    upper_frequency : float, default 2500
        f of the default element size [Hz].

    Returns
    -------
    TreadModes
    """
    section = TreadSection() if section is None else section
    if element_size is None:
        element_size = required_element_size(section, upper_frequency)
    mesh = mesh_block_on_base(section, element_size, base_depth=0.0)
    return plane_strain_modes(mesh.mesh, section, count)
