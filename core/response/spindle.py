"""The spindle force: what the foundation (sidewalls and air) passes from the belt to the rim.

The foundation presses on the rim with s·(1 + iη)·w per area, along the radius at
the belt's angle θ = x/R from the patch. Its resultant towards the road (vertical)
is ``s·(1 + iη)·∫ w·cos θ dA`` and forward (longitudinal) ``s·(1 + iη)·∫ w·sin θ dA``:
of all the modes only the n = 1 shapes carry a resultant (∫cos²θ R dθ = πR), and
of the lateral shapes the plate's odd ones (∫Y_l dy = 2b/(lπ)) or the ring's one
(∫dy = b). The rim is held fixed (its own motion is not modelled).
"""

import math

import numpy as np


def lateral_integrals(modes):
    """∫Y_l dy over the width [m], (L,)."""
    b = modes.belt.width
    if modes.belt.model == "ring":
        return np.array([b])
    orders = modes.lateral_orders
    return np.where(orders % 2 == 1, 2 * b / (orders * math.pi), 0.0)


def spindle_forces(modes, displacement, frequency):
    """Vertical and longitudinal spindle force amplitudes [N], each (F,).

    Parameters
    ----------
    modes : core.response.modes.BeltModes
    displacement : numpy.ndarray
        Complex modal displacement amplitudes, (F, L, C) [m].
    frequency : numpy.ndarray
        The lines [Hz], (F,).

    Returns
    -------
    tuple of numpy.ndarray
        (vertical, longitudinal) complex amplitudes [N].
    """
    first = modes.circumferential_orders == 1
    cosine, sine = np.nonzero(first & ~modes.sine)[0], np.nonzero(first & modes.sine)[0]
    weight = modes.belt.foundation * math.pi * modes.belt.radius * lateral_integrals(modes)
    damping = (1 + 1j * np.asarray(modes.belt.loss(frequency), float))
    out = []
    for column in (cosine, sine):
        if column.size == 0:  # a cutoff below every n = 1 mode
            out.append(np.zeros(np.size(frequency), complex))
        else:
            out.append(damping * (displacement[:, :, column[0]] @ weight))
    return tuple(out)
