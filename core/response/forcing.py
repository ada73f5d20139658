"""Modal forces: the rolled patch force field projected on the belt's modes at every step.

The element forces F = P·A act on the belt at the contact patch, which stays at one
place of a frame that does not rotate (x = 0 at the patch centre, y = 0 on the belt's
centre line). They press the belt towards the axle, against its outward radial
displacement w, so the modal force of mode r is

    Q_r(k) = −Σ_ij φ_r(x_i, y_j)·F_ij(k)       [N].

:func:`rolled_modal_forces` is the fast path for a roll: Eq. 7 is
``P = G·T·P_avg + C·R·IT`` with T, IT and R read at the material row
``k − i + n − 1`` (:mod:`core.grid`), so the lateral projection is made once per
material row (a matrix product), the rows of each step are gathered along the
patch's diagonal, and the circumferential projection is a second product: no force
frame is built. :func:`field_modal_forces` projects any force field given frame by
frame (a synthetic load, or frames of a run).
"""

import numpy as np

from ..errors import TreadexError
from ..grid import patch_coordinates
from ..rolling.kinematics import material_tread_rows


def patch_inside_belt(y, active, modes):
    """Refuse a patch whose loaded elements lie outside the belt's width (TreadexError naming ``belt.width``)."""
    columns = np.nonzero(active.any(axis=0))[0]
    if columns.size == 0:
        return
    half = modes.belt.width / 2
    reach = max(abs(y[columns[0]]), abs(y[columns[-1]]))
    if reach > half * (1 + 1e-9):
        raise TreadexError(f"belt.width: {modes.belt.width * 1e3:g} mm is narrower than the loaded patch "
                           f"({2 * reach * 1e3:.4g} mm of element centres)")


def rolled_modal_forces(result, modes):
    """Modal force histories of a roll, Q_r(k) = −Σ φ_r·P·A [N], without building a frame.

    Parameters
    ----------
    result : core.rolling.result.RollingResult
        The histories of the roll (its setup holds G, T, IT, R and the contact share).
    modes : core.response.modes.BeltModes

    Returns
    -------
    numpy.ndarray
        Q, shape (steps, L, C) [N].
    """
    s = result.setup
    n, columns = s.G.shape
    steps = result.kinematics.steps
    x, y = patch_coordinates(s.G.shape, s.dx, s.dy)
    patch_inside_belt(y, (s.G > 0) | (s.contact > 0), modes)
    lateral = modes.lateral_shapes(y)  # (m, L)
    circumferential = modes.circumferential_shapes(x)  # (n, C)
    tread_rows = material_tread_rows(steps, n, s.T_band.shape[0], s.start_row)
    rows = steps + n - 1
    textured = s.R_road[:rows] * s.IT_band[tread_rows]
    diagonal = np.arange(steps)[:, None] + (n - 1) - np.arange(n)[None, :]  # material row of (k, i)
    total = 0.0
    for band, weight, scale in ((s.T_band[tread_rows], s.G, result.p_avg), (textured, s.contact, None)):
        # V[row, i, l] = Σ_j weight[i, j]·Y_l(y_j)·band[row, j]
        per_row = band @ (weight.T[:, :, None] * lateral[:, None, :]).reshape(columns, -1)
        per_row = per_row.reshape(rows, n, -1)
        gathered = per_row[diagonal, np.arange(n)[None, :]]  # (K, n, L): patch row i at step k
        projected = np.einsum("kil,ic->klc", gathered, circumferential, optimize=True)
        total = total + (projected if scale is None else projected * scale[:, None, None])
    return -s.area * total


def field_modal_forces(forces, x, y, modes):
    """Modal force histories of a force field given frame by frame, Q_r(k) = −Σ φ_r·F [N].

    Parameters
    ----------
    forces : array_like
        Element forces pressing on the belt, (steps, n, m) [N].
    x : array_like
        Arc position of each row, forward of the patch centre, (n,) [m].
    y : array_like
        Lateral position of each column from the belt's centre line, (m,) [m].
    modes : core.response.modes.BeltModes

    Returns
    -------
    numpy.ndarray
        Q, shape (steps, L, C) [N].
    """
    forces = np.asarray(forces, float)
    if forces.ndim != 3 or forces.shape[1:] != (np.size(x), np.size(y)):
        raise TreadexError(f"forces: expected (steps, {np.size(x)}, {np.size(y)}) element forces, got shape "
                           f"{forces.shape}")
    patch_inside_belt(np.asarray(y, float), np.any(forces != 0, axis=0), modes)
    lateral = modes.lateral_shapes(y)
    circumferential = modes.circumferential_shapes(x)
    return -np.einsum("kij,jl,ic->klc", forces, lateral, circumferential, optimize=True)
