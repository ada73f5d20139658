"""Modal receptances of the belt and the receptance between two points, by modal superposition.

A mode r of modal mass M_r and natural frequency ω_r, with the hysteretic loss
factor η(f) on all of its stiffness, answers a modal force Q_r at ω with

    q_r = Q_r / (M_r·(ω_r²·(1 + iη) − ω²))       [m per unit modal amplitude],

and the displacement at a point is w = Σ_r φ_r·q_r (Kropp [1]_, the normal-mode
solution of the plate equation in :mod:`core.response.belt`).

References
----------
.. [1] W. Kropp, "Structure-borne sound on a smooth tyre", Applied Acoustics 26 (1989) 181-192.
"""

import numpy as np


def modal_receptance(modes, frequency):
    """Receptance of every kept mode, 1 / (M_r·(ω_r²·(1 + iη(f)) − ω²)) [m/N], (F, L, C).

    Parameters
    ----------
    modes : core.response.modes.BeltModes
    frequency : array_like
        Frequencies f [Hz], (F,).

    Returns
    -------
    numpy.ndarray
        Complex receptances [m/N]; 0 for the modes above the cutoff.
    """
    f = np.atleast_1d(np.asarray(frequency, float))
    omega2 = (2 * np.pi * f) ** 2
    natural2 = (2 * np.pi * modes.frequency) ** 2
    eta = np.asarray(modes.belt.loss(f), float)
    stiffness = natural2[None] * (1 + 1j * eta[:, None, None]) - omega2[:, None, None]
    return np.where(modes.kept[None], 1.0 / (modes.modal_mass[None] * stiffness), 0.0)


def point_receptance(modes, frequency, response, excitation):
    """Radial displacement at ``response`` per unit outward force at ``excitation`` [m/N], (F,).

    ``response`` and ``excitation`` are points (x, y) [m]: x forward of the patch
    centre along the arc, y from the belt's centre line. The sum is symmetric in
    the two points (Maxwell-Betti reciprocity).
    """
    a = modes.shapes(*response)[0]
    b = modes.shapes(*excitation)[0]
    return np.einsum("flc,lc->f", modal_receptance(modes, frequency), a * b)
