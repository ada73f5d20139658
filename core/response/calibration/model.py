"""What a fit varies: the belt's natural frequencies as a linear form in its stiffnesses, and the drive-point mobility.

Kropp's plate gives m''·ω² = Σ_j p_j·φ_j(k_x, k_y) with p = (B_x, B_xy, B_y, T_x, T_y, s)
and φ = (k_x⁴, 2·k_x²·k_y², k_y⁴, k_x², k_y², 1) (:func:`core.response.belt.plate_stiffness`):
the frequencies depend on the stiffnesses over the mass only. The ring (k_y = 0) sees
B_x, T_x and s alone.
"""

import math

import numpy as np

from ..belt import circumferential_wavenumber, lateral_wavenumber, plate_stiffness
from ..modes import BeltModes, belt_modes
from ..receptance import point_receptance

#: The stiffness parameters of each model, in the order of :func:`stiffness_basis`'s columns.
STIFFNESSES = {"plate": ("bending_x", "bending_xy", "bending_y", "tension_x", "tension_y", "foundation"),
               "ring": ("bending_x", "tension_x", "foundation")}
#: Every parameter a fit may vary (radius and width are the tire's geometry, never fitted).
FITTABLE = ("mass_per_area", "bending_x", "bending_xy", "bending_y", "tension_x", "tension_y", "foundation",
            "loss_factor", "loss_exponent")
#: The symbols the reports use.
SYMBOLS = {"mass_per_area": "m''", "bending_x": "B_x", "bending_xy": "B_xy", "bending_y": "B_y", "tension_x": "T_x",
           "tension_y": "T_y", "foundation": "s", "loss_factor": "η", "loss_exponent": "α"}
UNITS = {"mass_per_area": "kg/m²", "bending_x": "N·m", "bending_xy": "N·m", "bending_y": "N·m", "tension_x": "N/m",
         "tension_y": "N/m", "foundation": "N/m³", "loss_factor": "-", "loss_exponent": "-"}


def stiffness_basis(belt, n, m):
    """The terms φ_j of Kropp's plate stiffness at orders (n, m): ∂(stiffness per area)/∂p_j [unit of p_j⁻¹ N/m³].

    Columns in the order of ``STIFFNESSES["plate"]``: k_x⁴, 2·k_x²·k_y², k_y⁴, k_x², k_y², 1 [m⁻⁴, m⁻⁴, m⁻⁴, m⁻²,
    m⁻², 1], so that ``stiffness_basis(belt, n, m) @ p`` is :func:`~core.response.belt.plate_stiffness`.

    Parameters
    ----------
    belt : core.response.belt.Belt
        Its radius, width and model set k_x = n/R and k_y = m·π/b (0 for the ring).
    n, m : array_like
        Circumferential and lateral orders, (K,).

    Returns
    -------
    numpy.ndarray
        (K, 6).
    """
    kx2 = circumferential_wavenumber(belt, n) ** 2
    ky2 = lateral_wavenumber(belt, m) ** 2
    return np.stack([kx2**2, 2 * kx2 * ky2, ky2**2, kx2, ky2, np.ones_like(kx2)], axis=-1)


def candidate_orders(belt, below, max_n=400, max_m=40):
    """The orders (n, m) whose natural frequency lies below ``below`` [Hz] → (n, m, f) arrays, sorted by f."""
    from ..belt import natural_frequency

    lateral = np.array([0]) if belt.model == "ring" else np.arange(1, max_m + 1)
    n, m = np.meshgrid(np.arange(max_n + 1), lateral, indexing="xy")
    f = natural_frequency(belt, n, m)
    keep = f < below
    order = np.argsort(f[keep], kind="stable")
    return n[keep][order], m[keep][order], f[keep][order]


def default_mobility_cutoff(frequency):
    """The natural frequency up to which a mobility's modes are summed by default: 3 times the highest line, at
    least 2 kHz [Hz]."""
    return max(3 * float(np.max(frequency)), 2000.0)


def mobility_modes(belt, cutoff):
    """The orders a drive-point mobility at x = 0 sums: (n = 0 … N, the lateral orders l) → two arrays.

    N and the lateral orders are those of :func:`~core.response.modes.belt_modes` at ``cutoff`` [Hz]; the
    whole rectangle of them is summed (cos shapes only: sin(0) = 0), so that with the orders held the
    mobility is smooth in the parameters.
    """
    modes = belt_modes(belt, cutoff)
    top = int(modes.circumferential_orders.max())
    orders = np.arange(top + 1)
    return orders, modes.lateral_orders


def drive_point_mobility(belt, frequency, lateral, orders):
    """Radial velocity per unit radial force at the drive point (x = 0, y = ``lateral``) [m s⁻¹ N⁻¹], (F,).

    ``iω·`` :func:`~core.response.receptance.point_receptance` summed over every mode of ``orders`` (from
    :func:`mobility_modes`), kept whole.

    Parameters
    ----------
    belt : core.response.belt.Belt
    frequency : array_like
        Frequencies [Hz], (F,).
    lateral : float
        Lateral position of the drive from the centre line [m].
    orders : tuple
        (circumferential orders, lateral orders) of the modes summed.
    """
    circumferential, lateral_orders = orders
    modes = BeltModes(belt=belt, cutoff=math.inf, circumferential_orders=np.asarray(circumferential),
                      sine=np.zeros(len(circumferential), bool), lateral_orders=np.asarray(lateral_orders))
    f = np.asarray(frequency, float)
    point = (0.0, float(lateral))
    return 2j * np.pi * f * point_receptance(modes, f, point, point)


def stiffness_per_area(belt, n, m):
    """The stiffness per area of modes (n, m) [N/m³] (:func:`~core.response.belt.plate_stiffness`)."""
    return plate_stiffness(belt, circumferential_wavenumber(belt, n), lateral_wavenumber(belt, m))


def drive_point_mobility_gradient(belt, frequency, lateral, orders, names):
    """The drive-point mobility Y and its derivatives in the fit's parameters → (Y (F,), ∂Y/∂x (F, P)).

    x_j is ln p_j for every parameter but the loss exponent α (x = α). With the modal mass
    M_r = m''·c_r (c_r = ∫X²dx·∫Y²dy) and m''·ω_r² = K_r (:func:`stiffness_basis` @ p),
    Y = iω·Σ_r φ_r² / D_r with D_r = c_r·(K_r·(1 + iη(f)) − m''·ω²), so that
    ∂Y/∂q = −iω·Σ_r φ_r²·(∂D_r/∂q) / D_r²: the analytic Jacobian of :func:`drive_point_mobility`.

    Parameters
    ----------
    belt : core.response.belt.Belt
    frequency : array_like
        Frequencies [Hz], (F,).
    lateral : float
        Drive position from the centre line [m].
    orders : tuple
        (circumferential orders, lateral orders), from :func:`mobility_modes`.
    names : sequence of str
        The parameters, in the columns' order.
    """
    circumferential, lateral_orders = (np.asarray(a) for a in orders)
    modes = BeltModes(belt=belt, cutoff=math.inf, circumferential_orders=circumferential,
                      sine=np.zeros(circumferential.size, bool), lateral_orders=lateral_orders)
    f = np.asarray(frequency, float)
    omega2 = (2 * np.pi * f) ** 2
    n, m = np.meshgrid(circumferential, lateral_orders, indexing="xy")  # (L, C)
    basis = stiffness_basis(belt, n, m)  # (L, C, 6)
    stiffness = basis @ np.array([getattr(belt, name) for name in STIFFNESSES["plate"]])
    norm = modes.lateral_norm[:, None] * modes.circumferential_norm[None, :]
    weight = modes.lateral_shapes([float(lateral)])[0][:, None] ** 2 * np.ones_like(norm)
    eta = np.asarray(belt.loss(f), float)
    denominator = norm[None] * (stiffness[None] * (1 + 1j * eta[:, None, None])
                                - belt.mass_per_area * omega2[:, None, None])
    mobility = 2j * np.pi * f * np.einsum("lc,flc->f", weight, 1 / denominator)
    g = -2j * np.pi * f[:, None, None] * weight[None] * norm[None] / denominator**2  # ∂Y/∂D_r / c_r
    columns = []
    for name in names:
        if name in STIFFNESSES["plate"]:
            j = STIFFNESSES["plate"].index(name)
            d = np.einsum("flc,lc->f", g, basis[..., j]) * (1 + 1j * eta) * getattr(belt, name)
        elif name == "mass_per_area":
            d = -np.einsum("flc->f", g) * omega2 * belt.mass_per_area
        elif name == "loss_factor":
            d = np.einsum("flc,lc->f", g, stiffness) * 1j * eta  # ∂η/∂ln η0 = η
        else:  # loss_exponent: ∂η/∂α = η·ln(f/f_ref)
            d = np.einsum("flc,lc->f", g, stiffness) * 1j * eta * np.log(f / belt.loss_reference_frequency)
        columns.append(d)
    return mobility, np.stack(columns, axis=1)
