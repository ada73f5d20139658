"""Ink prints: dotted sipes closed along their direction before the holes are removed by area.

A closed sipe prints as a dotted line: ink bridges the thin slot every so often, so
the sipe becomes a row of small groove "holes" in the contact, which the area cleanup
would remove as ink holes. Holes that sit in a line are a sipe: when three or more
small holes (of at most :data:`DOT_AREA`) follow each other at most
:data:`DOT_SPACING` apart and turn by at most :data:`DOT_TURN` at each, the gaps
between them are erased (made groove) along the line, as wide as the dots. Isolated
holes are left to the area cleanup.
"""

import math

import numpy as np

#: Largest hole that may be a dot of a dotted sipe [m²].
DOT_AREA = 1e-6
#: Largest distance between the centres of neighbouring dots [m].
DOT_SPACING = 1.5e-3
#: Largest turn of a dotted line at a dot [deg].
DOT_TURN = 20.0


def close_dotted_lines(contact, pixel_size, dot_area=DOT_AREA, spacing=DOT_SPACING, turn=DOT_TURN):
    """The contact with the dotted lines of small groove holes joined into continuous sipes.

    Parameters
    ----------
    contact : numpy.ndarray of bool
        True on contact.
    pixel_size : tuple of float
        (dx, dy) [m].
    dot_area : float
        Largest hole that may be a dot [m²].
    spacing : float
        Largest centre distance of neighbouring dots [m].
    turn : float
        Largest turn of the line at a dot [deg].

    Returns
    -------
    numpy.ndarray of bool

    Examples
    --------
    >>> contact = np.ones((5, 20), dtype=bool)
    >>> contact[2, 1:19:3] = False                      # a dotted line across: 1 px dots, 2 px gaps
    >>> close_dotted_lines(contact, (1e-3, 1e-3), dot_area=2e-6, spacing=3.5e-3)[2].astype(int).tolist()
    [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1]
    """
    from scipy import ndimage
    from scipy.spatial import cKDTree

    from .corrections import Stroke, stroke_mask

    dx, dy = pixel_size
    labels, count = ndimage.label(~contact, structure=np.ones((3, 3), dtype=bool))
    if count < 3:
        return contact
    area = np.bincount(labels.ravel(), minlength=count + 1)[1:]
    dots = np.flatnonzero(area * dx * dy <= dot_area) + 1
    if dots.size < 3:
        return contact
    is_dot = np.zeros(count + 1, dtype=bool)
    is_dot[dots] = True
    index = np.flatnonzero(is_dot[labels])
    label = labels.ravel()[index]
    r, c = np.divmod(index, contact.shape[1])
    total = np.bincount(label, minlength=count + 1)
    centre = np.stack([np.bincount(label, (r + 0.5) * dx, count + 1), np.bincount(label, (c + 0.5) * dy, count + 1)],
                      axis=1)[dots] / total[dots, None]
    size = np.sqrt(total[dots] * dx * dy)  # a dot's width across its line
    pairs = cKDTree(centre).query_pairs(spacing, output_type="ndarray")
    if pairs.size == 0:
        return contact
    # both directions of every pair, sorted by the dot they leave
    start = np.concatenate([pairs[:, 0], pairs[:, 1]])
    stop = np.concatenate([pairs[:, 1], pairs[:, 0]])
    edge = np.concatenate([np.arange(len(pairs))] * 2)
    step = centre[stop] - centre[start]
    step /= np.linalg.norm(step, axis=1, keepdims=True)
    order = np.argsort(start, kind="stable")
    start, edge, step = start[order], edge[order], step[order]
    bounds = np.searchsorted(start, np.arange(len(dots) + 1))
    straight = -math.cos(math.radians(turn))
    in_line = np.zeros(len(pairs), dtype=bool)
    for dot in np.flatnonzero(np.diff(bounds) >= 2):  # a dot with two neighbours on opposite sides is inside a line
        lo, hi = bounds[dot], bounds[dot + 1]
        cosines = step[lo:hi] @ step[lo:hi].T
        i, j = np.nonzero(np.triu(cosines <= straight, 1))
        in_line[edge[lo:hi][i]] = True
        in_line[edge[lo:hi][j]] = True
    closed = np.array(contact, copy=True)
    for a, b in pairs[in_line]:
        bridge = Stroke("erase", float(min(size[a], size[b])), (tuple(centre[a]), tuple(centre[b])))
        closed[stroke_mask(contact.shape, pixel_size, bridge)] = False
    return closed
