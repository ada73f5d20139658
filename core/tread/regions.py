"""Groove regions of a tread image and their rib-height annotations.

Non-contacting pixels are labelled into 8-connected regions; the band is
periodic along the rows, so a region crossing the bottom edge continues at the
top. Region ids are stable and ordered by position: id 1 is the region whose
first pixel in raster order (top row first, then left to right) comes first.

Each region has an area, a bounding box, a centroid, a width and a rib-height
ratio (0, a plain groove, unless annotated) with the resulting tread-pattern
value T from a rib-factor law (:mod:`core.tread.rib_factor`).

* **Width** (the spacing of the contacting elements the rib connects) is the
  median, over the region's ridge pixels, of the distance between the nearest
  contacting pixels on either side, minus one pixel. The ridge is where the
  Euclidean distance d to contact is not below any 8-neighbour's (the medial
  line); the far side's contact is the nearest contact of the pixel one step
  away from the near side. Exact for straight grooves of any pixel count; the
  median ignores the wider spots at junctions. Where there is no far side
  (a groove open to the image edge) 2·d − 1 pixel is used. Above
  :data:`WIDTH_PIXELS` pixels the distances are measured on a copy reduced by a
  whole factor k (:func:`width_reduction`): widths and key points to k pixels.
* **One pass**: every region's area, box, centroid, key point and width come from
  sums, extremes and one sort over the labelled pixels (:func:`_describe`), so the
  cost does not grow with the number of regions.
* **Annotations** are keyed by a point (mm from the image's top-left corner,
  along the rows then across) rather than by id, so they survive
  re-thresholding. Each region's own key point is its deepest pixel (largest
  d; the one nearest the centroid among equals), the most stable point inside it.
  A point that falls on contact is moved to the nearest groove pixel within
  :data:`SNAP_DISTANCE`.
"""

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import TreadexError, describe
from ..units import MILLIMETRE
from ._reduction import whole_factor
from .rib_factor import rib_factor_law

#: An annotation point on contact snaps to the nearest groove pixel within this [m].
SNAP_DISTANCE = 1e-3
#: ``format`` tag of annotation files.
ANNOTATION_FORMAT = "treadex-annotations"
#: Deepest nesting of an annotation file's JSON (file → regions → region → point, and room to spare).
MAX_NESTING = 6


@dataclass(frozen=True)
class GrooveRegion:
    """One connected non-contacting region.

    Attributes
    ----------
    id : int
        Position-ordered id, from 1.
    area_m2 : float
        Area [m²].
    bbox_m : tuple of float
        (x0, y0, x1, y1) from the image's top-left corner; x along the rows
        (rolling direction), y across the columns [m].
    centroid_m : tuple of float
        (x, y) centroid [m] (of the unwrapped pixels for a wrapped region).
    point_m : tuple of float
        (x, y) of the deepest pixel's centre, the region's annotation key [m].
    width_m : float
        Largest inscribed diameter (groove width, the rib spacing) [m].
    rib_height_ratio : float
        Rib height / tread height [-], 0 for a plain groove.
    t : float
        Tread-pattern value T of the region [-].
    annotated : bool
        True when the ratio comes from an annotation.
    """

    id: int
    area_m2: float
    bbox_m: tuple
    centroid_m: tuple
    point_m: tuple
    width_m: float
    rib_height_ratio: float = 0.0
    t: float = 0.0
    annotated: bool = False

    def to_dict(self):
        """JSON-ready record in mm."""
        mm = 1 / MILLIMETRE
        return {
            "id": self.id,
            "at_mm": [round(v * mm, 6) for v in self.point_m],
            "area_mm2": self.area_m2 * mm**2,
            "width_mm": self.width_m * mm,
            "bbox_mm": [round(v * mm, 6) for v in self.bbox_m],
            "centroid_mm": [round(v * mm, 6) for v in self.centroid_m],
            "rib_height_ratio": self.rib_height_ratio,
            "t": self.t,
            "annotated": self.annotated,
        }


@dataclass(frozen=True)
class GrooveRegions:
    """Labels and regions of one tread image.

    Attributes
    ----------
    labels : numpy.ndarray
        Region id per pixel (0 on contact), int32, shape (rows, cols).
    regions : tuple of GrooveRegion
        Regions in id order (``regions[i].id == i + 1``).
    pixel_size : tuple of float
        (dx, dy) pixel size [m].
    """

    labels: np.ndarray
    regions: tuple
    pixel_size: tuple

    def __len__(self):
        return len(self.regions)

    def t_lookup(self):
        """T per label (index 0 → contact, T = 1)."""
        return np.array([1.0] + [r.t for r in self.regions], dtype=np.float32)

    def pixel_t(self):
        """Pixel-level T: 1 on contact, each region's T elsewhere (float32)."""
        return self.t_lookup()[self.labels]


def label_grooves(contact, pixel_size, level_codes=None, periodic=True, width_pixels=None, labels=None):
    """Label the non-contacting pixels into position-ordered regions.

    Parameters
    ----------
    contact : numpy.ndarray of bool
        True on contacting pixels, shape (rows, cols).
    pixel_size : tuple of float
        (dx, dy) pixel size along rows and columns [m].
    level_codes : numpy.ndarray of int, optional
        Depth-map mode: an integer height level per pixel; a region holds one level.
    periodic : bool
        Join regions across the bottom/top edge (the band wraps around).
    width_pixels : int, optional
        Largest image whose widths are measured on its own pixels (default :data:`WIDTH_PIXELS`;
        see :func:`width_reduction`) [pixels].
    labels : tuple, optional
        (labels, count): the 8-connected labels of the non-contacting pixels, already found
        (the segmentation's cleanup finds them); image mode only.

    Returns
    -------
    GrooveRegions
        With ratio 0 and T 0 everywhere (see :func:`assign_rib_ratios`).

    Examples
    --------
    >>> contact = np.ones((5, 7), dtype=bool)
    >>> contact[:, 3] = False          # one circumferential groove, 1 px wide
    >>> found = label_grooves(contact, (1e-3, 1e-3))
    >>> len(found), round(found.regions[0].width_m * 1e3, 6)
    (1, 1.0)
    """
    from scipy import ndimage

    contact = np.asarray(contact, dtype=bool)
    groove = ~contact
    structure = np.ones((3, 3), dtype=bool)
    if labels is not None and level_codes is not None:
        raise TreadexError("labels: a depth map's regions are labelled by level, not given")
    if level_codes is None:
        labels, count = ndimage.label(groove, structure=structure) if labels is None else labels
        codes = None
    else:
        codes = np.asarray(level_codes)
        labels = np.zeros(contact.shape, dtype=np.int32)
        count = 0
        present = np.flatnonzero(np.bincount(codes[groove].ravel().astype(np.int64)))
        for code in present:
            part, n = ndimage.label(groove & (codes == code), structure=structure)
            labels[part > 0] = part[part > 0] + count
            count += n
    labels = labels.astype(np.int32, copy=False)
    if count == 0:
        return GrooveRegions(labels=labels, regions=(), pixel_size=tuple(pixel_size))
    labels, count, boxes = _relabel_in_raster_order(labels, count, codes, periodic)
    return GrooveRegions(
        labels=labels, pixel_size=tuple(pixel_size),
        regions=_describe(labels, count, groove, pixel_size, periodic, width_pixels or WIDTH_PIXELS, boxes),
    )


def _relabel_in_raster_order(labels, count, codes, periodic):
    """Merge regions across the periodic edge and number them by first pixel."""
    from scipy import ndimage
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    rows, cols = labels.shape
    first = np.empty(count + 1, dtype=np.int64)
    first[0] = -1
    boxes = ndimage.find_objects(labels)
    for index, sl in enumerate(boxes, start=1):
        top = sl[0].start
        row = labels[top, sl[1]]
        first[index] = top * cols + sl[1].start + int(np.argmax(row == index))
    a, b = [np.arange(count + 1)], [np.arange(count + 1)]
    if periodic and rows > 1:
        top, bottom = labels[0], labels[-1]
        for shift in (-1, 0, 1):  # 8-connectivity across the wrap
            t = top[max(shift, 0) : cols + min(shift, 0)]
            u = bottom[max(-shift, 0) : cols - max(shift, 0)]
            join = (t > 0) & (u > 0)
            if codes is not None:
                ct = codes[0, max(shift, 0) : cols + min(shift, 0)]
                cu = codes[-1, max(-shift, 0) : cols - max(shift, 0)]
                join &= ct == cu
            a.append(t[join])
            b.append(u[join])
    a, b = np.concatenate(a), np.concatenate(b)
    graph = coo_matrix((np.ones(a.size), (a, b)), shape=(count + 1, count + 1))
    n_comp, comp = connected_components(graph, directed=False)
    comp_first = np.full(n_comp, np.iinfo(np.int64).max)
    np.minimum.at(comp_first, comp[1:], first[1:])
    comp_first[comp[0]] = -1  # the background component sorts first → id 0
    rank = np.empty(n_comp, dtype=np.int32)
    rank[np.argsort(comp_first, kind="stable")] = np.arange(n_comp, dtype=np.int32)
    lookup = rank[comp]
    # the box of a merged region: the union of its parts' boxes
    box = np.array([[sl[0].start, sl[1].start, sl[0].stop, sl[1].stop] for sl in boxes], dtype=np.int64)
    merged = np.empty((n_comp, 4), dtype=np.int64)
    merged[:, :2], merged[:, 2:] = np.iinfo(np.int64).max, -1
    np.minimum.at(merged[:, :2], lookup[1:], box[:, :2])
    np.maximum.at(merged[:, 2:], lookup[1:], box[:, 2:])
    boxes = [(slice(a, c), slice(b, d)) for a, b, c, d in merged[1:].tolist()]
    return lookup[labels], n_comp - 1, boxes


def _ridge(distance):
    """Pixels whose distance is not below any of their 8 neighbours' (the medial ridge)."""
    ridge = distance > 0
    rows, cols = distance.shape
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if dr or dc:
                here = (slice(max(-dr, 0), rows - max(dr, 0)), slice(max(-dc, 0), cols - max(dc, 0)))
                there = (slice(max(dr, 0), rows - max(-dr, 0)), slice(max(dc, 0), cols - max(-dc, 0)))
                ridge[here] &= distance[here] >= distance[there]
    return ridge


def _distance_bound(groove, pixel_size, block=8):
    """An upper bound of the distance to contact over the groove pixels, without a distance transform [m].

    The nearest contact of a pixel is at most as far as the nearest one in its own row or
    in its own column (running maxima of the contact indices). It is found on a copy reduced
    by ``block`` in which a block is contact only when all its pixels are, so the copy's
    contact is part of the image's and the bound holds after adding one block diagonal.
    """
    dx, dy = pixel_size
    rows, cols = groove.shape
    padded = np.pad(groove, ((0, -rows % block), (0, -cols % block)), mode="edge")
    coarse = padded.reshape(padded.shape[0] // block, block, padded.shape[1] // block, block).any(axis=(1, 3))
    if coarse.all():
        return math.hypot(rows * dx, cols * dy)

    def along(axis):
        size = coarse.shape[axis]
        index = np.arange(size).reshape((size, 1) if axis == 0 else (1, size))
        before = np.maximum.accumulate(np.where(coarse, -size, index), axis=axis)
        after = np.flip(np.minimum.accumulate(np.flip(np.where(coarse, 2 * size, index), axis=axis), axis=axis),
                        axis=axis)
        return np.minimum(index - before, after - index)

    steps = np.minimum(along(1) * dy, along(0) * dx) * block
    return float(steps[coarse].max()) + block * math.hypot(dx, dy)


def _ridge_widths(groove, pixel_size, periodic=True):
    """Distance to contact, the ridge, and the local groove width at each ridge pixel.

    At a ridge pixel p with nearest contact pixel q, the step from p away from
    q reaches a pixel whose nearest contact q' lies on the far side; the width
    is |q' − q| minus one pixel (both are contact-pixel centres).
    """
    from scipy import ndimage

    dx, dy = pixel_size
    rows = groove.shape[0]
    # The band is periodic along the rows: measure on it wrapped by enough rows that a wall
    # across the seam is seen. Twice the largest distance (plus a pixel) bounds the reach of the
    # width measurement; a bound of it from running maxima spares a second distance transform.
    pad = 0
    if periodic:
        reach = min(_distance_bound(groove, pixel_size), rows * dx)
        pad = min(rows, int(math.ceil((2 * reach + 2 * dx) / dx)) + 1)
    wrapped = np.concatenate([groove[rows - pad :], groove, groove[:pad]])
    near_r, near_c = ndimage.distance_transform_edt(wrapped, sampling=(dx, dy), return_distances=False,
                                                    return_indices=True)
    r_all, c_all = np.indices(wrapped.shape, sparse=True)
    distance = np.hypot((r_all - near_r) * dx, (c_all - near_c) * dy)
    ridge = _ridge(distance)
    r, c = np.nonzero(ridge)
    qr, qc = near_r[r, c], near_c[r, c]
    vr, vc = (r - qr) * dx, (c - qc) * dy
    norm = np.hypot(vr, vc)
    step_r = np.rint(vr / norm).astype(np.int64)
    step_c = np.rint(vc / norm).astype(np.int64)
    nr = np.clip(r + step_r, 0, wrapped.shape[0] - 1)
    nc = np.clip(c + step_c, 0, wrapped.shape[1] - 1)
    far_r, far_c = near_r[nr, nc], near_c[nr, nc]
    span_r, span_c = (far_r - qr) * dx, (far_c - qc) * dy
    span = np.hypot(span_r, span_c)
    with np.errstate(invalid="ignore", divide="ignore"):
        pixel = np.hypot(span_r / span * dx, span_c / span * dy)
    width = span - pixel
    # at the image edge (or where both land on one side) fall back to 2·d − 1 pixel
    fallback = ~(width > 0)
    width[fallback] = 2 * distance[r, c][fallback] - np.sqrt(dx * dy)
    widths = np.full(wrapped.shape, np.nan)
    widths[r, c] = width
    return distance[pad : pad + rows], widths[pad : pad + rows]


#: Largest image whose groove widths and key points are measured on its own pixels; a larger one is
#: measured on a copy reduced by the smallest whole factor that brings it within this [pixels].
WIDTH_PIXELS = 2**21


def width_reduction(shape, max_pixels=WIDTH_PIXELS):
    """Whole factor k by which an image of ``shape`` is reduced for the width measurement (1: not reduced).

    Examples
    --------
    >>> width_reduction((1400, 1400)), width_reduction((2048, 2048)), width_reduction((4096, 4096))
    (1, 2, 3)
    """
    return whole_factor(shape, max_pixels)


def _reduced(groove, k):
    """The groove mask reduced by ``k`` (a k × k block is groove when at least half its pixels are)."""
    rows, cols = groove.shape
    padded = np.pad(groove, ((0, -rows % k), (0, -cols % k)), mode="edge") if rows % k or cols % k else groove
    count = np.zeros((padded.shape[0] // k, padded.shape[1] // k), dtype=np.uint16)
    for i in range(k):  # k² strided views: no k-fold reshape copy of the image
        for j in range(k):
            count += padded[i::k, j::k]
    return count * 2 >= k * k


def _describe(labels, count, groove, pixel_size, periodic=True, max_pixels=WIDTH_PIXELS, boxes=None):
    """Area, bbox, centroid, deepest point and width of every region, in one pass over the labels.

    Every statistic is a sum, an extreme or an order statistic per label of the groove
    pixels (``bincount``, ``find_objects`` and one sort), so the cost does not grow with
    the number of regions. Distances and ridge widths come from the groove mask reduced
    by :func:`width_reduction` (not reduced up to :data:`WIDTH_PIXELS` pixels).
    """
    from scipy import ndimage

    dx, dy = pixel_size
    k = width_reduction(labels.shape, max_pixels)
    measured = groove if k == 1 else _reduced(groove, k)
    distance, ridge_width = _ridge_widths(measured, (k * dx, k * dy), periodic)
    pixel = math.sqrt(dx * dy) * k
    inside = labels > 0
    label = labels[inside].astype(np.intp)  # raster order, as np.nonzero's
    r, c = np.nonzero(inside)
    if k == 1:
        depth, local_width = distance[inside], ridge_width[inside]
    else:  # each pixel's cell of the reduced copy, by lookups along the axes (no per-pixel division)
        rows, cols = labels.shape
        cell = ((np.arange(rows) // k) * measured.shape[1])[r] + (np.arange(cols) // k)[c]
        depth, local_width = np.take(distance.ravel(), cell), np.take(ridge_width.ravel(), cell)
    boxes = ndimage.find_objects(labels, count) if boxes is None else boxes
    # coordinates from each region's box corner: sums of whole numbers are exact in float64, so the
    # centroid is that of the box's own coordinates, equally deep pixels at equal distances from it tie
    # exactly, and the first in raster order wins
    r0 = np.array([0] + [sl[0].start for sl in boxes], dtype=np.int64)
    c0 = np.array([0] + [sl[1].start for sl in boxes], dtype=np.int64)
    area = np.bincount(label, minlength=count + 1)[1:]
    mean_r = (np.bincount(label, r, count + 1)[1:] - r0[1:] * area) / area
    mean_c = (np.bincount(label, c, count + 1)[1:] - c0[1:] * area) / area
    # key point: the deepest pixel; among equally deep ones the nearest the centroid, then the first
    deepest_depth = np.zeros(count + 1)
    np.maximum.at(deepest_depth, label, depth)
    deep = depth >= deepest_depth[label] * (1 - 1e-9)
    d_label = label[deep]
    d_r, d_c = r[deep] - r0[d_label], c[deep] - c0[d_label]
    cost = (d_r - mean_r[d_label - 1]) ** 2 * dx**2 + (d_c - mean_c[d_label - 1]) ** 2 * dy**2
    order = np.lexsort((cost, d_label))  # stable: among equal costs the first in raster order
    first = order[np.r_[True, d_label[order][1:] != d_label[order][:-1]]]
    key_r, key_c = d_r[first], d_c[first]
    key_depth = depth[deep][first]
    # width: the median of the ridge widths per region
    finite = np.isfinite(local_width)
    w_label, w_value = label[finite], local_width[finite]
    order = np.lexsort((w_value, w_label))
    w_label, w_value = w_label[order], w_value[order]
    counts = np.bincount(w_label, minlength=count + 1)[1:]
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    low = np.clip(starts + (counts - 1) // 2, 0, max(w_value.size - 1, 0))
    high = np.clip(starts + counts // 2, 0, max(w_value.size - 1, 0))
    median = 0.5 * (w_value[low] + w_value[high]) if w_value.size else np.zeros(count)
    width = np.where(counts > 0, median, 2 * key_depth - pixel)
    return tuple(
        GrooveRegion(
            id=i + 1,
            area_m2=float(area[i] * dx * dy),
            bbox_m=(sl[0].start * dx, sl[1].start * dy, sl[0].stop * dx, sl[1].stop * dy),
            centroid_m=(float((mean_r[i] + sl[0].start + 0.5) * dx), float((mean_c[i] + sl[1].start + 0.5) * dy)),
            point_m=(float((key_r[i] + sl[0].start + 0.5) * dx), float((key_c[i] + sl[1].start + 0.5) * dy)),
            width_m=max(float(width[i]), pixel),
        )
        for i, sl in enumerate(boxes)
    )


@dataclass(frozen=True)
class Annotation:
    """A rib-height ratio attached to the groove region under a point.

    Attributes
    ----------
    at : tuple of float
        (along, across) from the image's top-left corner [m].
    rib_height_ratio : float
        Rib height / tread height [-], in [0, 1].
    note : str
        Free text (e.g. "tie-bar").
    """

    at: tuple
    rib_height_ratio: float
    note: str = ""

    def to_dict(self, unit="mm"):
        """The record of an annotation file (``at_mm``, the default) or of a design (``unit="m"``, ``at_m``)."""
        if unit == "m":
            record = {"at_m": list(self.at)}
        else:
            record = {"at_mm": [round(v / MILLIMETRE, 9) for v in self.at]}
        record["rib_height_ratio"] = self.rib_height_ratio
        if self.note:
            record["note"] = self.note
        return record


def _number(value, name):
    """A finite real number (not a bool) or TreadexError."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TreadexError(f"{name}: expected a finite number, got {describe(value)}")
    return float(value)


def parse_annotations(data, source="annotations"):
    """Annotations from a JSON value: a list of records or ``{"regions": [...]}``.

    Each record needs the point [along, across] from the image's top-left corner,
    as ``at_mm`` (annotation files) or ``at_m`` (designs), and ``rib_height_ratio``
    in [0, 1]. The :class:`Annotation` holds the point in metres.

    Examples
    --------
    >>> parse_annotations([{"at_mm": [2, 3], "rib_height_ratio": 0.25}])[0].at
    (0.002, 0.003)
    """
    if isinstance(data, dict):
        if "regions" not in data:
            raise TreadexError(f"{source}: expected a list or an object with 'regions'")
        data = data["regions"]
    if not isinstance(data, list):
        raise TreadexError(f"{source}: expected a list of regions, got {describe(data)}")
    annotations = []
    for index, record in enumerate(data):
        where = f"{source}[{index}]"
        if not isinstance(record, dict):
            raise TreadexError(f"{where}: expected an object, got {describe(record)}")
        keys = [k for k in ("at_mm", "at_m") if k in record]
        if len(keys) != 1 or "rib_height_ratio" not in record:
            raise TreadexError(f"{where}: needs one of 'at_mm' or 'at_m', and 'rib_height_ratio'")
        key = keys[0]
        point = record[key]
        unit = "mm" if key == "at_mm" else "m"
        if not isinstance(point, (list, tuple)) or len(point) != 2:
            raise TreadexError(f"{where}.{key}: expected [along, across] in {unit}, got {describe(point)}")
        scale = MILLIMETRE if key == "at_mm" else 1.0
        point = tuple(_number(v, f"{where}.{key}") * scale for v in point)
        ratio = _number(record["rib_height_ratio"], f"{where}.rib_height_ratio")
        if not 0 <= ratio <= 1:
            raise TreadexError(f"{where}.rib_height_ratio: must lie in [0, 1], got {ratio!r}")
        note = record.get("note", "")
        if not isinstance(note, str):
            raise TreadexError(f"{where}.note: expected text, got {describe(note)}")
        annotations.append(Annotation(at=point, rib_height_ratio=ratio, note=note))
    return tuple(annotations)


def load_annotations(path):
    """Read annotations from a JSON file (see :func:`parse_annotations`)."""
    from ..jsonfile import read_json

    data = read_json(path, "annotations", MAX_NESTING, kind="annotation file")
    return parse_annotations(data, source=str(path))


def save_annotations(path, regions):
    """Write every region's key point, ratio and description as an annotation file.

    Editing ``rib_height_ratio`` in the file and loading it back annotates the pattern.
    """
    payload = {
        "format": ANNOTATION_FORMAT,
        "version": 1,
        "units": "mm; at_mm = [along rows (rolling), across columns] from the image top-left",
        "regions": [r.to_dict() for r in regions],
    }
    Path(path).write_text(json.dumps(payload, indent=2) + "\n", encoding="utf-8")


def locate(found, at, name="annotation"):
    """Id of the groove region under (or within :data:`SNAP_DISTANCE` of) a point.

    Parameters
    ----------
    found : GrooveRegions
        The labelled regions.
    at : tuple of float
        (along, across) from the image's top-left corner [m].
    name : str
        What the point is, for messages.

    Raises
    ------
    TreadexError
        When the point lies outside the image or no groove is within SNAP_DISTANCE.
    """
    dx, dy = found.pixel_size
    rows, cols = found.labels.shape
    along, across = (float(v) for v in at)
    length, width = rows * dx, cols * dy
    mm = 1 / MILLIMETRE
    if not (0 <= along < length and 0 <= across < width):
        raise TreadexError(
            f"{name}: point ({along * mm:g}, {across * mm:g}) mm lies outside the image "
            f"(0..{length * mm:g} x 0..{width * mm:g} mm)"
        )
    row, col = int(along // dx), int(across // dy)
    if found.labels[row, col]:
        return int(found.labels[row, col])
    reach_r = max(1, int(math.ceil(SNAP_DISTANCE / dx)))
    reach_c = max(1, int(math.ceil(SNAP_DISTANCE / dy)))
    r_lo, c_lo = max(row - reach_r, 0), max(col - reach_c, 0)
    window = found.labels[r_lo : row + reach_r + 1, c_lo : col + reach_c + 1]
    rr, cc = np.nonzero(window)
    if rr.size:
        dist = np.hypot((rr + r_lo - row) * dx, (cc + c_lo - col) * dy)
        best = int(np.argmin(dist))
        if dist[best] <= SNAP_DISTANCE:
            return int(window[rr[best], cc[best]])
    raise TreadexError(
        f"{name}: point ({along * mm:g}, {across * mm:g}) mm lies on the contacting surface, "
        f"no groove within {SNAP_DISTANCE * mm:g} mm"
    )


def assign_rib_ratios(found, annotations=(), law=None, base_ratios=None):
    """Give each region its rib-height ratio and T from a rib-factor law.

    Parameters
    ----------
    found : GrooveRegions
        Labelled regions.
    annotations : sequence of Annotation
        Ratios keyed by points; two different ratios for one region raise.
    law : str or RibFactorLaw, optional
        Rib-factor law (default: the paper's, see :func:`core.tread.rib_factor.rib_factor_law`).
    base_ratios : sequence of float, optional
        Ratio per region before annotations (depth maps); default 0.

    Returns
    -------
    GrooveRegions
        Same labels, regions with ``rib_height_ratio`` and ``t`` set.
    """
    law = rib_factor_law(law)
    ratios = np.zeros(len(found)) if base_ratios is None else np.asarray(base_ratios, dtype=float).copy()
    annotated = np.zeros(len(found), dtype=bool)
    given = {}
    for index, note in enumerate(annotations):
        region = locate(found, note.at, name=f"annotations[{index}]")
        if region in given and given[region][1] != note.rib_height_ratio:
            raise TreadexError(
                f"annotations[{index}]: region {region} already has ratio {given[region][1]:g} "
                f"from annotations[{given[region][0]}], got {note.rib_height_ratio:g}"
            )
        given[region] = (index, note.rib_height_ratio)
        ratios[region - 1] = note.rib_height_ratio
        annotated[region - 1] = True
    if not len(found):
        return found
    widths = np.array([r.width_m for r in found.regions])
    factors = law.factor(ratios, widths)
    regions = tuple(
        replace(r, rib_height_ratio=float(ratios[i]), t=float(factors[i]), annotated=bool(annotated[i]))
        for i, r in enumerate(found.regions)
    )
    return replace(found, regions=regions)


def annotate_region(found, annotations, region, ratio, source="ratio"):
    """The annotations with groove region ``region`` given rib-height ratio ``ratio``.

    The new annotation sits at the region's own key point; an earlier annotation
    of the same region is replaced, the others are kept as they are.

    Parameters
    ----------
    found : GrooveRegions
        The labelled regions of the tread image.
    annotations : sequence of Annotation
        The annotations in force.
    region : int
        Id of the region (from 1).
    ratio : float
        Rib height / tread height [-], in [0, 1].
    source : str
        What gave the ratio, for messages.

    Returns
    -------
    tuple of Annotation

    Raises
    ------
    TreadexError
        When there is no such region or the ratio is not a number in [0, 1].

    Examples
    --------
    >>> contact = np.ones((5, 7), dtype=bool)
    >>> contact[:, 3] = False
    >>> found = label_grooves(contact, (1e-3, 1e-3))
    >>> [a.rib_height_ratio for a in annotate_region(found, (), 1, 0.5)]
    [0.5]
    >>> annotate_region(found, (), 1, 1.5)
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: ratio: must lie in [0, 1], got 1.5
    """
    if isinstance(region, bool) or not isinstance(region, (int, np.integer)) or not 1 <= region <= len(found):
        raise TreadexError(f"{source}: no groove region {describe(region)} (the image has {len(found)})")
    ratio = _number(ratio, source)
    if not 0 <= ratio <= 1:
        raise TreadexError(f"{source}: must lie in [0, 1], got {ratio!r}")

    def elsewhere(note):
        try:
            return locate(found, note.at) != region
        except TreadexError:  # a point on no groove annotates nothing: keep it as it was
            return True

    kept = tuple(note for note in annotations if elsewhere(note))
    return kept + (Annotation(at=tuple(found.regions[region - 1].point_m), rib_height_ratio=ratio),)
