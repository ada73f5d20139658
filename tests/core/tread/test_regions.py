"""Groove regions: labelling, ids, geometry, widths and annotations."""

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import TreadexError
from core.tread.regions import (
    Annotation,
    assign_rib_ratios,
    label_grooves,
    load_annotations,
    locate,
    parse_annotations,
    save_annotations,
)
from core.tread.rib_factor import PaperRibFactorLaw

MM = (1e-3, 1e-3)  # 1 mm pixels


def land(rows=40, cols=60):
    return np.ones((rows, cols), dtype=bool)


class TestLabelling:
    def test_ids_follow_raster_order_of_first_pixel(self):
        contact = land()
        contact[20:25, 40:50] = False  # starts at row 20
        contact[5:8, 30:35] = False  # starts at row 5
        contact[5:8, 2:6] = False  # starts at row 5, further left
        found = label_grooves(contact, MM, periodic=False)
        firsts = [(r.bbox_m[0], r.bbox_m[1]) for r in found.regions]
        assert [r.id for r in found.regions] == [1, 2, 3]
        assert firsts == sorted(firsts)
        assert found.labels[6, 3] == 1 and found.labels[6, 31] == 2 and found.labels[22, 45] == 3

    def test_ids_stable_under_rethreshold(self):
        grey = np.ones((40, 60))
        grey[20:25, 40:50] = 0.1
        grey[5:8, 2:6] = 0.3
        one = label_grooves(grey > 0.5, MM)
        two = label_grooves(grey > 0.2, MM)  # the 0.3 region now counts as contact
        assert len(one) == 2 and len(two) == 1
        assert one.regions[1].area_m2 == two.regions[0].area_m2

    def test_periodic_wrap_joins_top_and_bottom(self):
        contact = land()
        contact[:3, 10:14] = False
        contact[-4:, 11:15] = False
        assert len(label_grooves(contact, MM, periodic=True)) == 1
        assert len(label_grooves(contact, MM, periodic=False)) == 2

    def test_diagonal_neighbours_are_connected(self):
        contact = land(10, 10)
        contact[2, 2] = contact[3, 3] = contact[4, 4] = False
        assert len(label_grooves(contact, MM)) == 1

    def test_no_groove(self):
        found = label_grooves(land(), MM)
        assert len(found) == 0 and not found.labels.any()
        assert (found.pixel_t() == 1).all()

    def test_depth_levels_split_regions(self):
        contact = land(20, 30)
        contact[:, 10:20] = False
        codes = np.zeros((20, 30), dtype=np.uint8)
        codes[8:12, 10:20] = 5  # a tie-bar at another level across the groove
        found = label_grooves(contact, MM, level_codes=codes)
        assert len(found) == 2  # the groove wraps around, so one floor region + the bar
        bar = found.labels[10, 15]
        assert found.regions[bar - 1].area_m2 == pytest.approx(40e-6)


class TestGeometry:
    def test_area_bbox_centroid_point(self):
        contact = land()
        contact[10:15, 20:29] = False  # 5 x 9 mm
        region = label_grooves(contact, (1e-3, 2e-3)).regions[0]
        assert region.area_m2 == pytest.approx(45 * 2e-6)
        assert region.bbox_m == pytest.approx((10e-3, 40e-3, 15e-3, 58e-3))
        assert region.centroid_m == pytest.approx((12.5e-3, 49e-3))
        assert region.point_m[0] == pytest.approx(12.5e-3)  # deepest pixel on the middle row

    @pytest.mark.parametrize("width", [1, 2, 3, 5, 8, 13])
    def test_width_of_straight_grooves(self, width):
        contact = land(30, 60)
        contact[:, 20 : 20 + width] = False
        assert label_grooves(contact, MM).regions[0].width_m == pytest.approx(width * 1e-3)

    def test_width_ignores_junction(self):
        contact = land(60, 60)
        contact[:, 20:26] = False  # 6 mm circumferential groove
        contact[30:36, :20] = False  # 6 mm lateral groove joining it
        assert label_grooves(contact, MM).regions[0].width_m == pytest.approx(6e-3)

    def test_width_of_a_diagonal_groove(self):
        rows, cols = np.mgrid[0:200, 0:200]
        contact = ~(np.abs(cols - rows) / np.sqrt(2) < 3)  # 6 px across the line
        assert label_grooves(contact, MM).regions[0].width_m == pytest.approx(6e-3, rel=0.05)

    def test_width_in_physical_units(self):
        contact = land(20, 40)
        contact[:, 10:14] = False
        assert label_grooves(contact, (0.25e-3, 0.25e-3)).regions[0].width_m == pytest.approx(1e-3)


def two_slots():
    contact = land(40, 60)
    contact[10:14, 5:25] = False  # slot A, 4 mm wide
    contact[10:14, 35:55] = False  # slot B
    return contact


class TestAnnotations:
    def test_assign_gives_paper_factors(self):
        found = label_grooves(two_slots(), MM)
        notes = [Annotation((12.0e-3, 10.0e-3), 0.25), Annotation((12.0e-3, 40.0e-3), 0.75)]
        done = assign_rib_ratios(found, notes, PaperRibFactorLaw())
        assert [r.t for r in done.regions] == pytest.approx([0.6, 0.95])
        assert all(r.annotated for r in done.regions)
        t = done.pixel_t()
        assert t[11, 10] == pytest.approx(0.6) and t[11, 40] == pytest.approx(0.95) and t[0, 0] == 1

    def test_default_ratio_is_plain_groove(self):
        done = assign_rib_ratios(label_grooves(two_slots(), MM))
        assert [r.rib_height_ratio for r in done.regions] == [0.0, 0.0]
        assert [r.t for r in done.regions] == [0.0, 0.0]

    def test_point_on_land_snaps_to_nearest_groove(self):
        found = label_grooves(two_slots(), MM)
        assert locate(found, (14.6e-3, 10.0e-3)) == 1  # 0.6 mm below slot A
        with pytest.raises(TreadexError, match="on the contacting surface"):
            locate(found, (30.0e-3, 30.0e-3))

    @pytest.mark.parametrize("point", [(-1.0e-3, 5.0e-3), (12.0e-3, 60.0e-3), (40.0e-3, 5.0e-3)])
    def test_point_outside_image(self, point):
        with pytest.raises(TreadexError, match="outside the image"):
            assign_rib_ratios(label_grooves(two_slots(), MM), [Annotation(point, 0.5)])

    def test_conflicting_ratios(self):
        found = label_grooves(two_slots(), MM)
        notes = [Annotation((12.0e-3, 10.0e-3), 0.25), Annotation((11.0e-3, 20.0e-3), 0.75)]
        with pytest.raises(TreadexError, match="already has ratio"):
            assign_rib_ratios(found, notes)

    def test_round_trip_survives_rethresholding(self, tmp_path):
        # groove with soft (grey) edges: a lower threshold gives narrower regions
        grey = np.ones((40, 60))
        grey[10:14, 5:25] = 0.0
        grey[9, 5:25] = grey[14, 5:25] = 0.4
        grey[10:14, 35:55] = 0.0
        first = label_grooves(grey > 0.5, MM)
        notes = [Annotation((12.0e-3, 10.0e-3), 0.25, "tie-bar"), Annotation((12.0e-3, 40.0e-3), 0.75)]
        annotated = assign_rib_ratios(first, notes)
        path = tmp_path / "a.json"
        save_annotations(path, annotated.regions)
        loaded = load_annotations(path)
        assert [a.rib_height_ratio for a in loaded] == [0.25, 0.75]
        second = label_grooves(grey > 0.3, MM)  # re-thresholded: region A lost a row each side
        assert second.regions[0].area_m2 < first.regions[0].area_m2
        again = assign_rib_ratios(second, loaded)
        assert [r.rib_height_ratio for r in again.regions] == [0.25, 0.75]
        assert [r.t for r in again.regions] == pytest.approx([0.6, 0.95])

    def test_saved_file_layout(self, tmp_path):
        found = assign_rib_ratios(label_grooves(two_slots(), MM))
        save_annotations(tmp_path / "a.json", found.regions)
        data = json.loads((tmp_path / "a.json").read_text())
        assert data["format"] == "treadex-annotations"
        record = data["regions"][0]
        assert {"id", "at_mm", "area_mm2", "width_mm", "rib_height_ratio", "t"} <= set(record)
        assert record["width_mm"] == pytest.approx(4.0)
        assert record["area_mm2"] == pytest.approx(80.0)


class TestAnnotationInputs:
    @pytest.mark.parametrize(
        "data, message",
        [
            ([{"at_mm": [1, 2], "rib_height_ratio": 1.5}], r"must lie in \[0, 1\], got 1.5"),
            ([{"at_mm": [1, 2], "rib_height_ratio": -0.1}], r"must lie in \[0, 1\]"),
            ([{"at_mm": [1, 2], "rib_height_ratio": "high"}], "expected a finite number, got 'high'"),
            ([{"at_mm": [1, 2], "rib_height_ratio": None}], "expected a finite number"),
            ([{"at_mm": [1, 2], "rib_height_ratio": True}], "expected a finite number"),
            ([{"at_mm": [1, 2]}], "needs one of 'at_mm' or 'at_m', and 'rib_height_ratio'"),
            ([{"at_mm": [1], "rib_height_ratio": 0.5}], r"\[along, across\]"),
            ([{"at_mm": ["a", 2], "rib_height_ratio": 0.5}], "at_mm: expected a finite number"),
            ({"other": []}, "'regions'"),
            ("text", "expected a list"),
            ([3], "expected an object"),
        ],
    )
    def test_bad_records(self, data, message):
        with pytest.raises(TreadexError, match=message):
            parse_annotations(data)

    def test_nan_ratio_from_json(self, tmp_path):
        (tmp_path / "a.json").write_text('[{"at_mm": [1, 2], "rib_height_ratio": NaN}]')
        with pytest.raises(TreadexError, match="finite number"):
            load_annotations(tmp_path / "a.json")

    def test_bad_files(self, tmp_path):
        with pytest.raises(TreadexError, match="file not found"):
            load_annotations(tmp_path / "none.json")
        (tmp_path / "b.json").write_text("{oops")
        with pytest.raises(TreadexError, match="not a valid annotation file"):
            load_annotations(tmp_path / "b.json")


@settings(max_examples=60)
@given(seed=st.integers(0, 10_000), fill=st.floats(0.3, 0.8), periodic=st.booleans())
def test_regions_partition_the_grooves(seed, fill, periodic):
    contact = np.random.default_rng(seed).random((24, 31)) < fill
    found = label_grooves(contact, (0.5e-3, 0.25e-3), periodic=periodic)
    # every groove pixel is in exactly one region, ids are 1..n, areas add up
    assert (found.labels > 0).sum() == (~contact).sum()
    assert ((found.labels > 0) == ~contact).all()
    assert sorted(np.unique(found.labels[found.labels > 0]).tolist()) == list(range(1, len(found) + 1))
    assert sum(r.area_m2 for r in found.regions) == pytest.approx((~contact).sum() * 0.125e-6)
    # ids follow the raster order of each region's first pixel
    flat = found.labels.ravel()
    firsts = [int(np.flatnonzero(flat == i)[0]) for i in range(1, len(found) + 1)]
    assert firsts == sorted(firsts)
    # key points lie inside their own region
    for r in found.regions:
        row, col = int(r.point_m[0] // 0.5e-3), int(r.point_m[1] // 0.25e-3)
        assert found.labels[row, col] == r.id


@pytest.mark.parametrize("shift", [0, 40, 95, 100, 105, 160])
def test_groove_width_is_the_same_across_the_band_seam(shift):
    # A 4 mm lateral groove (40 px at 0.1 mm) in a 20 mm band: rolled so that it straddles the seam.
    contact = np.ones((200, 120), dtype=bool)
    contact[80:120, 20:100] = False
    rolled = np.roll(contact, shift, axis=0)
    regions = label_grooves(rolled, (1e-4, 1e-4)).regions
    assert len(regions) == 1
    assert regions[0].width_m == pytest.approx(4e-3, rel=0.03)


# --------------------------------------------------------------------------- the fast region pass and its oracle
def _oracle_ridge_widths(groove, pixel_size, periodic=True):
    """The width measurement as it was: two distance transforms, the first to size the periodic pad."""
    from scipy import ndimage

    from core.tread.regions import _ridge

    dx, dy = pixel_size
    rows = groove.shape[0]
    pad = 0
    if periodic:
        unwrapped = ndimage.distance_transform_edt(groove, sampling=(dx, dy))
        pad = min(rows, int(np.ceil((2 * unwrapped.max() + 2 * dx) / dx)) + 1)
    wrapped = np.concatenate([groove[rows - pad:], groove, groove[:pad]])
    distance, (near_r, near_c) = ndimage.distance_transform_edt(wrapped, sampling=(dx, dy), return_indices=True)
    ridge = _ridge(distance)
    r, c = np.nonzero(ridge)
    qr, qc = near_r[r, c], near_c[r, c]
    vr, vc = (r - qr) * dx, (c - qc) * dy
    norm = np.hypot(vr, vc)
    nr = np.clip(r + np.rint(vr / norm).astype(np.int64), 0, wrapped.shape[0] - 1)
    nc = np.clip(c + np.rint(vc / norm).astype(np.int64), 0, wrapped.shape[1] - 1)
    span_r, span_c = (near_r[nr, nc] - qr) * dx, (near_c[nr, nc] - qc) * dy
    span = np.hypot(span_r, span_c)
    with np.errstate(invalid="ignore", divide="ignore"):
        width = span - np.hypot(span_r / span * dx, span_c / span * dy)
    fallback = ~(width > 0)
    width[fallback] = 2 * distance[r, c][fallback] - np.sqrt(dx * dy)
    widths = np.full(wrapped.shape, np.nan)
    widths[r, c] = width
    return distance[pad:pad + rows], widths[pad:pad + rows]


def oracle_describe(labels, groove, pixel_size, periodic=True):
    """The region pass as it was: one loop over the regions, each on its bounding box."""
    from scipy import ndimage

    dx, dy = pixel_size
    distance, ridge_width = _oracle_ridge_widths(groove, pixel_size, periodic)
    pixel = np.sqrt(dx * dy)
    out = []
    for index, sl in enumerate(ndimage.find_objects(labels), start=1):
        inside = labels[sl] == index
        r, c = np.nonzero(inside)
        local = distance[sl][inside]
        deep = np.flatnonzero(local >= local.max() * (1 - 1e-9))
        deepest = int(deep[np.argmin((r[deep] - r.mean()) ** 2 * dx**2 + (c[deep] - c.mean()) ** 2 * dy**2)])
        on_ridge = ridge_width[sl][inside]
        on_ridge = on_ridge[np.isfinite(on_ridge)]
        width = float(np.median(on_ridge)) if on_ridge.size else 2 * float(local[deepest]) - pixel
        r0, c0 = sl[0].start, sl[1].start
        out.append(dict(area=r.size * dx * dy, bbox=(r0 * dx, c0 * dy, sl[0].stop * dx, sl[1].stop * dy),
                        centroid=((r.mean() + r0 + 0.5) * dx, (c.mean() + c0 + 0.5) * dy),
                        point=((r[deepest] + r0 + 0.5) * dx, (c[deepest] + c0 + 0.5) * dy),
                        width=max(width, pixel)))
    return out


def assert_matches_oracle(found, contact, pixel_size, periodic):
    expected = oracle_describe(found.labels, ~contact, pixel_size, periodic)
    assert len(found.regions) == len(expected)
    for region, old in zip(found.regions, expected):
        assert region.area_m2 == pytest.approx(old["area"], rel=1e-12)
        assert region.bbox_m == pytest.approx(old["bbox"], rel=1e-12)
        assert region.centroid_m == pytest.approx(old["centroid"], rel=1e-9)
        assert region.point_m == pytest.approx(old["point"], rel=1e-12)
        assert region.width_m == pytest.approx(old["width"], rel=1e-9)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), fill=st.floats(0.3, 0.9), periodic=st.booleans(),
       pixel=st.sampled_from([(1e-3, 1e-3), (0.5e-3, 0.25e-3)]))
def test_one_pass_matches_the_per_region_oracle(seed, fill, periodic, pixel):
    rng = np.random.default_rng(seed)
    contact = rng.random((30, 41)) < fill
    contact[:, rng.integers(0, 36):][:, :5] = False  # and one groove across the band
    assert_matches_oracle(label_grooves(contact, pixel, periodic=periodic), contact, pixel, periodic)


@pytest.mark.parametrize("name", ["summer-4rib", "directional-v", "offroad-lug", "variable-pitch"])
def test_library_patterns_match_the_oracle(name):
    from core.tread.library import analyse_pattern

    result = analyse_pattern(name, element_size=2e-3)
    found = label_grooves(result.contact, result.pixel_size)
    assert_matches_oracle(found, result.contact, result.pixel_size, True)


def test_reduced_width_measurement_stays_within_its_pixel():
    # above the width-pixel limit the widths are measured on a copy reduced by k: within k pixels
    from core.tread.library import analyse_pattern
    from core.tread.regions import width_reduction

    result = analyse_pattern("directional-v", element_size=2e-3)
    full = label_grooves(result.contact, result.pixel_size)
    limit = result.contact.size // 4
    k = width_reduction(result.contact.shape, limit)
    reduced = label_grooves(result.contact, result.pixel_size, width_pixels=limit)
    assert k == 2
    assert [r.area_m2 for r in reduced.regions] == [r.area_m2 for r in full.regions]  # exact: full resolution
    assert [r.centroid_m for r in reduced.regions] == [r.centroid_m for r in full.regions]
    big = [i for i, r in enumerate(full.regions) if r.area_m2 > 20e-6]
    assert big
    for i in big:
        assert abs(reduced.regions[i].width_m - full.regions[i].width_m) <= k * result.pixel_size[1] * 1.5


def test_distance_bound_holds():
    from scipy import ndimage

    from core.tread.regions import _distance_bound

    rng = np.random.default_rng(3)
    for _ in range(20):
        groove = ndimage.binary_dilation(rng.random((60, 70)) < 0.02, iterations=int(rng.integers(1, 8)))
        if groove.all() or not groove.any():
            continue
        exact = ndimage.distance_transform_edt(groove, sampling=(0.5e-3, 0.25e-3)).max()
        assert _distance_bound(groove, (0.5e-3, 0.25e-3)) >= exact - 1e-12
