"""Road height fields (core.road): generators, imports, extrusion, the patch window."""


import numpy as np
import pyopencrg
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core.errors import TreadexError
from core.grid import resample, uniform_overlap_matrix
from core.road import (
    ExtrudedProfileWarning,
    RoadSurface,
    aggregate_road,
    load_road,
    macrotexture_spectrum,
    patch_heights,
    random_road,
    read_height_file,
    save_road_npy,
    sinusoidal_road,
    smooth_road,
)
from core.road.surface import check_length, required_length
from core.road.texture import mean_profile_depth


def test_smooth_road_is_flat_with_requested_size():
    road = smooth_road(0.5, 0.2, 1e-3)
    assert road.shape == (500, 200) and np.all(road.heights == 0)
    assert road.length == pytest.approx(0.5) and road.width == pytest.approx(0.2)
    stats = road.statistics()
    assert stats.mpd == 0 and stats.etd == pytest.approx(0.2e-3)


def test_sine_road_holds_exact_cell_averages():
    dx, lam, a = 1e-3, 8e-3, 1e-3
    road = sinusoidal_road(0.1, 0.004, dx, wavelength=lam, amplitude=a, direction=0.0)
    x_lo = np.arange(100) * dx
    exact = a * (np.sin(2 * np.pi * (x_lo + dx) / lam) - np.sin(2 * np.pi * x_lo / lam)) / (2 * np.pi * dx / lam)
    np.testing.assert_allclose(road.heights[:, 0], exact, atol=1e-15)
    assert np.ptp(road.heights[5]) < 1e-18  # crests straight across for θ = 0


def test_sine_road_direction_rotates_crests():
    road = sinusoidal_road(0.05, 0.05, 1e-3, wavelength=0.01, amplitude=1e-3, direction=90.0)
    np.testing.assert_allclose(road.heights[0], road.heights[17], atol=1e-15)  # varies across, not along
    assert np.ptp(road.heights[0]) > 1e-3


@pytest.mark.parametrize("mpd", [0.3e-3, 0.8e-3, 1.5e-3])
def test_random_road_reaches_target_mpd_within_2_percent(mpd):
    road = random_road(1.0, 0.1, 0.5e-3, mpd=mpd, seed=7)
    # MPD recomputed on a profile subset and on the whole field
    assert mean_profile_depth(road.heights, road.dx) == pytest.approx(mpd, rel=0.02)
    assert mean_profile_depth(road.heights[:, ::7], road.dx) == pytest.approx(mpd, rel=0.02)
    assert abs(road.heights.mean()) < 1e-12


@pytest.mark.parametrize("coverage", [0.3, 0.7, 0.9])
def test_aggregate_road_reaches_target_mpd_and_coverage(coverage):
    road = aggregate_road(1.0, 0.1, 0.5e-3, stone_size=8e-3, coverage=coverage, mpd=1.0e-3, seed=3)
    assert mean_profile_depth(road.heights, road.dx) == pytest.approx(1.0e-3, rel=0.02)
    # Boolean model: expected covered share equals the requested coverage (a little lost at the borders)
    assert road.parameters["covered"] == pytest.approx(coverage, abs=0.03)
    assert road.heights.min() >= 0  # binder at 0, stones above


def test_aggregate_without_target_keeps_stone_heights():
    road = aggregate_road(0.2, 0.05, 0.25e-3, stone_size=10e-3, coverage=0.5, mpd=None, seed=1,
                          size_spread=0.0, flatness=0.5, oversample=1)
    # tallest point of a half-ellipsoid of R = 5 mm, flatness 0.5: 2.5 mm (sampled close to it)
    assert road.heights.max() == pytest.approx(2.5e-3, rel=0.01)
    assert road.heights.max() <= 2.5e-3


@pytest.mark.parametrize("make", [random_road, aggregate_road])
def test_same_seed_same_road_other_seed_other_road(make):
    first = make(0.3, 0.05, 1e-3, seed=11)
    again = make(0.3, 0.05, 1e-3, seed=11)
    other = make(0.3, 0.05, 1e-3, seed=12)
    np.testing.assert_array_equal(first.heights, again.heights)
    assert not np.allclose(first.heights, other.heights)
    assert first.parameters["seed"] == 11


def test_random_road_spectrum_slope_follows_hurst():
    # Isotropic PSD C ∝ q^-2(1+H) → 1-D profile PSD ∝ q^-(1+2H) between roll-off and cutoff.
    from scipy.signal import welch

    road = random_road(2.0, 0.2, 0.5e-3, seed=5, rolloff_wavelength=0.05, cutoff_wavelength=1e-3, hurst=0.8)
    f, p = welch(road.heights, fs=1 / road.dx, nperseg=2048, axis=0)
    p = p.mean(axis=1)
    band = (f > 1 / 0.02) & (f < 1 / 0.004)
    slope = np.polyfit(np.log(f[band]), np.log(p[band]), 1)[0]
    assert slope == pytest.approx(-(1 + 2 * 0.8), abs=0.15)


def test_macrotexture_spectrum_closed_form():
    q0 = 2 * np.pi / 0.02
    c = macrotexture_spectrum(np.array([0.1, 1.0, 4.0, 100.0]) * q0, 0.02, 1e-3, 0.5)
    np.testing.assert_allclose(c, [1.0, 1.0, 4.0**-3, 0.0])


def test_area_average_conserves_integral_and_blocks():
    rng = np.random.default_rng(0)
    fine = rng.random((12, 9))
    coarse = resample(fine, 1.0, 1.0, 3.0, 3.0, (4, 3))
    np.testing.assert_allclose(coarse, fine.reshape(4, 3, 3, 3).mean(axis=(1, 3)))
    odd = resample(fine, 1.0, 1.0, 2.5, 2.0, (5, 5))  # covers the whole 12 x 9 source (12.5 x 10)
    assert odd.sum() * 5.0 == pytest.approx(fine.sum())
    w = uniform_overlap_matrix(3, 1.0, 2, 1.5).toarray()
    np.testing.assert_allclose(w, [[2 / 3, 1 / 3, 0], [0, 1 / 3, 2 / 3]])


@given(st.floats(0.1, 5.0), st.floats(0.1, 5.0))
def test_area_average_of_constant_is_constant_inside(step_x, step_y):
    values = np.full((20, 20), 3.0)
    rows, cols = int(20 // step_x), int(20 // step_y)
    out = resample(values, 1.0, 1.0, step_x, step_y, (max(rows, 1), max(cols, 1)))
    if rows >= 1 and cols >= 1:
        np.testing.assert_allclose(out, 3.0)


# ------------------------------------------------------------------ imports


@pytest.fixture
def sample_road():
    return random_road(0.3, 0.02, 1e-3, mpd=1e-3, seed=2)


def test_npy_round_trip(tmp_path, sample_road):
    path = tmp_path / "road.npy"
    save_road_npy(sample_road, path)
    back = load_road(path, 1e-3, dx=1e-3, dy=1e-3)
    np.testing.assert_allclose(back.heights, sample_road.heights, rtol=1e-12, atol=1e-18)
    assert back.parameters["kind"] == "file"


def test_csv_grid_round_trip_and_downsampling(tmp_path, sample_road):
    path = tmp_path / "road.csv"
    np.savetxt(path, sample_road.heights * 1e3, delimiter=",", fmt="%.17g")
    back = load_road(path, 1e-3, dx=1e-3, dy=1e-3)
    np.testing.assert_allclose(back.heights, sample_road.heights, rtol=1e-12, atol=1e-18)
    coarse = load_road(path, 2e-3, dx=1e-3, dy=1e-3)
    np.testing.assert_allclose(coarse.heights, sample_road.heights.reshape(150, 2, 10, 2).mean(axis=(1, 3)))


def test_csv_xyz_round_trip_in_any_order(tmp_path, sample_road):
    h = sample_road.heights
    xx, yy = np.meshgrid(np.arange(h.shape[0]) * 1.0, np.arange(h.shape[1]) * 1.0, indexing="ij")
    table = np.column_stack([xx.ravel(), yy.ravel(), h.ravel() * 1e3])
    table = table[np.random.default_rng(1).permutation(len(table))]
    path = tmp_path / "xyz.csv"
    np.savetxt(path, table, delimiter=",", header="X,Y,Z", comments="", fmt="%.17g")
    heights, dx, dy = read_height_file(path)
    assert dx == pytest.approx(1e-3) and dy == pytest.approx(1e-3)
    np.testing.assert_allclose(heights, h, rtol=1e-12, atol=1e-18)


@pytest.mark.parametrize("fmt", ["KRBI", "KDBI", "LRFI", "LDFI"])
def test_opencrg_round_trip(tmp_path, sample_road, fmt):
    h = sample_road.heights
    crg = pyopencrg.CrgRoad(h, u_inc=1e-3, v=(np.arange(h.shape[1]) - (h.shape[1] - 1) / 2) * 1e-3)
    path = tmp_path / f"road_{fmt}.crg"
    crg.save(str(path), fmt=fmt)
    back = load_road(path, 1e-3)
    assert back.shape == h.shape
    # KDBI/LDFI hold doubles, KRBI floats (1e-7 relative), LRFI a short text number (0.1 µm here)
    atol = {"KDBI": 1e-15, "LDFI": 1e-15, "KRBI": 1e-7 * np.abs(h).max(), "LRFI": 1e-7}[fmt]
    np.testing.assert_allclose(back.heights, h, rtol=0, atol=atol)


def test_laser_profile_is_extruded_with_warning(tmp_path):
    profile = np.cos(np.arange(400) * 0.3)  # mm
    path = tmp_path / "profile.csv"
    np.savetxt(path, np.column_stack([np.arange(400) * 0.5, profile]), delimiter=",", header="x,z", comments="")
    with pytest.warns(ExtrudedProfileWarning, match="extruded laterally"):
        road = load_road(path, 0.5e-3, width=0.02)
    assert road.shape == (400, 40)
    np.testing.assert_allclose(road.heights, np.repeat(profile[:, None] * 1e-3, 40, axis=1), atol=1e-15)
    assert len(road.warnings) == 1 and "no lateral texture" in road.warnings[0]
    assert road.parameters["extruded"] is True


def test_npy_profile_is_extruded_too(tmp_path):
    path = tmp_path / "p.npy"
    np.save(path, np.linspace(0, 1, 300))
    with pytest.warns(ExtrudedProfileWarning):
        road = load_road(path, 1e-3, dx=1e-3, width=0.01)
    assert road.shape == (300, 10)


def test_requested_length_crops_and_too_long_raises(tmp_path, sample_road):
    path = tmp_path / "r.npy"
    save_road_npy(sample_road, path)
    assert load_road(path, 1e-3, length=0.2, dx=1e-3, dy=1e-3).shape == (200, 20)
    with pytest.raises(TreadexError, match="shorter than the 0.5 m needed"):
        load_road(path, 1e-3, length=0.5, dx=1e-3, dy=1e-3)


# ------------------------------------------------------------------ the patch window


def test_patch_window_is_reversed_and_centred():
    heights = np.arange(20 * 6, dtype=float).reshape(20, 6) * 1e-6
    road = RoadSurface(heights, 1e-3, 1e-3)
    window = patch_heights(road, 5, 4, start_row=3)
    # leading edge (row 0) is over the farthest road row, 3 + 5 − 1 = 7; columns 1..4
    np.testing.assert_array_equal(window, heights[7:2:-1, 1:5])
    with pytest.raises(TreadexError, match="shorter than the"):
        patch_heights(road, 5, 4, start_row=16)
    with pytest.raises(TreadexError, match="narrower than"):
        patch_heights(road, 5, 7)


def test_required_length():
    assert required_length(5.0, 0.15) == pytest.approx(5.15)
    check_length(5.15, required_length(5.0, 0.15))
    with pytest.raises(TreadexError, match="5.1 m long, shorter than the 5.15 m needed"):
        check_length(5.1, 5.15)


def test_road_surface_is_frozen():
    road = smooth_road(0.2, 0.01, 1e-3)
    with pytest.raises(AttributeError):
        road.dx = 2.0
    with pytest.raises(ValueError):
        road.heights[0, 0] = 1.0


# ------------------------------------------------------------------ bad input


def _write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda p: load_road(_write(p / "a.csv", "1,2,3\n4,nan,6\n"), 1e-3, dx=1e-3, dy=1e-3), "must be finite"),
        (lambda p: load_road(_write(p / "b.csv", "1,2,3\n4,5\n"), 1e-3, dx=1e-3, dy=1e-3), "not a numeric grid"),
        (lambda p: load_road(_write(p / "c.csv", "1,2,x\n4,5,6\n"), 1e-3, dx=1e-3, dy=1e-3), "not a numeric grid"),
        (lambda p: load_road(_write(p / "d.csv", "x,y,z\n0,0,1\n1,0,2\n0,1,3\n"), 1e-3), "not a full grid"),
        (lambda p: load_road(_write(p / "e.csv", "x,y,z\n0,0,1\n1,0,2\n3,0,3\n"), 1e-3), "not evenly spaced"),
        (lambda p: load_road(_write(p / "f.csv", "1,2\n3,4\n"), 1e-3), "give the sample spacing dx"),
        (lambda p: load_road(_write(p / "g.txt", "1"), 1e-3), "unknown road file type"),
        (lambda p: smooth_road(-1.0, 0.2, 1e-3), "length: must be > 0"),
        (lambda p: smooth_road(1.0, 0.2, 0.0), "element_size: must be > 0"),
        (lambda p: smooth_road(1e-4, 0.2, 1e-3), "smaller than one element"),
        (lambda p: sinusoidal_road(1.0, 0.2, 1e-3, wavelength=-0.01, amplitude=1e-3), "wavelength: must be > 0"),
        (lambda p: sinusoidal_road(1.0, 0.2, 1e-3, wavelength=0.01, amplitude=-1e-3), "amplitude: must be >= 0"),
        (lambda p: random_road(1.0, 0.2, 1e-3, mpd=-1e-3), "mpd: must be > 0"),
        (lambda p: random_road(1.0, 0.2, 1e-3, seed=-3), "seed: expected a non-negative integer"),
        (lambda p: random_road(1.0, 0.2, 1e-3, cutoff_wavelength=1e-3), "shorter than the grid resolves"),
        (lambda p: aggregate_road(1.0, 0.2, 1e-3, coverage=1.2), "coverage: must lie in"),
        (lambda p: aggregate_road(1.0, 0.2, 1e-3, stone_size=0.0), "stone_size: must be > 0"),
    ],
)
def test_bad_input_is_one_line(tmp_path, make, match):
    with pytest.raises(TreadexError, match=match) as info:
        make(tmp_path)
    assert "\n" not in str(info.value)


def test_npy_with_objects_is_refused(tmp_path):
    path = tmp_path / "objects.npy"
    np.save(path, np.array([{"a": 1}, None], dtype=object), allow_pickle=True)
    with pytest.raises(TreadexError, match="holds Python objects"):
        load_road(path, 1e-3, dx=1e-3, dy=1e-3)


def test_crg_with_nan_is_refused(tmp_path):
    z = np.zeros((50, 5))
    z[10, 2] = np.nan
    path = tmp_path / "hole.crg"
    pyopencrg.CrgRoad(z, u_inc=1e-3, v=np.arange(5) * 1e-3).save(str(path), fmt="KDBI")
    with pytest.raises(TreadexError, match="must be finite"):
        load_road(path, 1e-3)
