"""One drawn pitch repeated around the band by the pitch sequence, and T and IT on the element grid, exactly.

Each pitch of the layout (:func:`core.tread.pitch.plan_pitches`, the same sequence,
circumference and lengths as an image's) places the drawn pitch scaled along the rolling
direction to its length, as a mould's pitch sections are. The element grid tiles the
band (:func:`core.tread.grid.element_grid`). An element's contact fraction c is the area
of contact in it over its area (:func:`~core.tread.cad.coverage.cell_areas`, exact), and

    T = c + Σ_ribs f_rib · a_rib,        IT = [c ≥ it_threshold]

where a_rib is the fraction a rib covers and f_rib the rib law's T for its height ratio
and width (:mod:`core.tread.rib_factor`, the spacing being the rib's largest inscribed
diameter, as for an image's groove regions).
"""

from dataclasses import dataclass

import numpy as np

from ..grid import contact_to_it, element_grid
from ..pitch import PitchLayout, plan_pitches, source_pitches_from
from .coverage import cell_areas, ring_edges


@dataclass(frozen=True)
class DrawnBand:
    """A drawing on the element grid: T, IT, the contact fraction and what they came from.

    Attributes
    ----------
    T, IT : numpy.ndarray
        The tread pattern matrices [-] (rows along the band).
    contact : numpy.ndarray
        Contact fraction of each element [-].
    element_size : tuple of float
        (dx, dy) [m].
    layout : PitchLayout
        The pitches around the band.
    outlines : PitchOutlines
        The drawn pitch.
    rib_factors : tuple of (float, float, float)
        (ratio, width [m], T) of each rib polygon.
    """

    T: np.ndarray
    IT: np.ndarray
    contact: np.ndarray
    element_size: tuple
    layout: PitchLayout
    outlines: object
    rib_factors: tuple

    @property
    def pitch_starts(self):
        """Where each pitch starts along the band [m]."""
        return np.concatenate([[0.0], np.cumsum(self.layout.lengths_m)[:-1]])

    def outline_rings(self):
        """Every outline of the band by role, each pitch placed and scaled: [(role, points)], role ``contact``,
        ``void`` or ``rib:R``, points (n, 2) of a closed ring (exteriors counter-clockwise in (x, y), holes
        clockwise), x along the band and y across [m]."""
        import shapely

        o = self.outlines
        roles = [("contact", o.contact), ("void", o.void)] + [(f"rib:{r:g}", p) for r, p in o.ribs]
        scale = np.asarray(self.layout.lengths_m) / o.length
        out = []
        for role, geometry in roles:
            parts = shapely.get_parts(geometry)
            polygons = shapely.orient_polygons(parts[shapely.get_type_id(parts) == 3]) if parts.size else parts
            for ring in shapely.get_rings(polygons) if polygons.size else ():
                points = shapely.get_coordinates(ring)
                for start, factor in zip(self.pitch_starts, scale):
                    out.append((role, np.column_stack([start + points[:, 0] * factor, points[:, 1]])))
        return out


def drawing_layout(outlines, pitch_sequence=None, circumference=None, ratios=None):
    """The pitches around the band of a drawn pitch (a full-band drawing without them is one pitch, as drawn).

    The drawn pitch is an ``M`` pitch of its length; the sequence and circumference are laid
    out by :func:`core.tread.pitch.plan_pitches`.
    """
    if pitch_sequence is None and circumference is None:
        return PitchLayout(sequence="M", lengths_m=(outlines.length,), circumference_m=outlines.length)
    return plan_pitches(source_pitches_from(None, None, 1), outlines.length, pitch_sequence, circumference, ratios)


#: Peak bytes per placed edge of :func:`band_edges` (the placed copy and the scaled coordinates).
BYTES_PER_PLACED_EDGE = 96


def band_edges(edges, layout, pitch_length, what="drawing"):
    """The edges of one pitch placed at every pitch of ``layout``, each scaled along x to its length [m].

    Refused before the copies are made when they would exceed the memory budget (:mod:`core.budget`).
    """
    from ...budget import check_memory

    if edges.size == 0:
        return edges
    check_memory(what, float(len(edges)) * layout.count, "outline edges around the band", BYTES_PER_PLACED_EDGE)
    lengths = np.asarray(layout.lengths_m, dtype=float)
    starts = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    scale = lengths / pitch_length
    out = np.repeat(edges[None, :, :], lengths.size, axis=0)
    out[:, :, 0] = starts[:, None] + edges[None, :, 0] * scale[:, None]
    out[:, :, 2] = starts[:, None] + edges[None, :, 2] * scale[:, None]
    return out.reshape(-1, 4)


def rib_factors(outlines, law):
    """(ratio, width [m], T) of each rib polygon by the rib law (its width: the largest inscribed diameter)."""
    import shapely

    out = []
    for ratio, polygon in outlines.ribs:
        width = 2.0 * shapely.length(shapely.maximum_inscribed_circle(polygon))
        out.append((ratio, float(width), float(law.factor(ratio, max(width, 1e-9)))))
    return tuple(out)


def drawing_on_grid(outlines, layout, element_size, law, it_threshold):
    """T and IT of a drawn pitch laid out around the band (:class:`DrawnBand`).

    Parameters
    ----------
    outlines : PitchOutlines
        The drawn pitch (:func:`~core.tread.cad.outlines.pitch_outlines`).
    layout : PitchLayout
        The pitches around the band (:func:`drawing_layout`).
    element_size : float
        Requested element size [m] (adjusted to tile the band).
    law : RibFactorLaw
        T of a non-contacting rib.
    it_threshold : float
        Contact fraction at or above which IT = 1 [-].
    """
    import shapely

    rows, cols = element_grid((layout.circumference_m, outlines.width), element_size, 0)
    cell = (layout.circumference_m / rows, outlines.width / cols)
    area = cell[0] * cell[1]
    what = f"drawing: {outlines.source}"

    def fraction(geometry):
        placed = band_edges(ring_edges(geometry), layout, outlines.length, what)
        return cell_areas(placed, (rows, cols), cell, what) / area

    contact = fraction(outlines.contact)
    T = contact.copy()
    factors = rib_factors(outlines, law)
    by_factor = {}
    for (_, _, factor), (_, polygon) in zip(factors, outlines.ribs):
        by_factor.setdefault(factor, []).append(polygon)
    for factor, polygons in by_factor.items():
        if factor > 0:
            T += factor * fraction(shapely.MultiPolygon(polygons))
    np.clip(T, 0.0, 1.0, out=T)
    np.clip(contact, 0.0, 1.0, out=contact)
    return DrawnBand(T=T, IT=contact_to_it(contact, it_threshold), contact=contact, element_size=cell, layout=layout,
                     outlines=outlines, rib_factors=factors)
