"""The rolling engine on plain arrays: fast path against the oracle and closed forms."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.contact.excitation import solve_excitation
from core.contact.zones import edge_bands, lateral_bands, rib_columns
from core.errors import TreadexError, TreadexWarning
from core.rolling import RollingInput, roll
from core.rolling.kinematics import rolling_kinematics
from core.spectra import amplitude_spectrum
from tests.rolling_reference import roll_reference

DX = 1e-3


def parabolic_patch(n, m):
    x = np.linspace(-1, 1, n)
    return np.clip(1.0 - x[:, None] ** 2, 0, None) * np.ones((1, m)) + 0.05


def standard_zones(G, band_rows=2, bands=3):
    lead, trail = edge_bands(G > 0, band_rows)
    return {"leading": lead, "trailing": trail, **{f"band_{b}": z for b, z in enumerate(lateral_bands(G.shape, bands))}}


def relative_difference(fast, reference):
    fast, reference = np.asarray(fast), np.asarray(reference)
    return np.max(np.abs(fast - reference)) / max(np.max(np.abs(reference)), 1e-300)


@st.composite
def rolling_cases(draw):
    n = draw(st.integers(2, 12))
    m = draw(st.integers(1, 8))
    n_c = draw(st.integers(n, 40))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    T = rng.choice([0.0, 0.6, 0.95, 1.0], size=(n_c, m))
    T[:, 0] = 1.0  # a land column, so every patch window bears load (ΣG·T > 0)
    IT = (T == 1.0).astype(float)
    G = 0.2 + rng.random((n, m))
    G[rng.random((n, m)) < 0.25] = 0.0  # outside the outline: no texture pressure either
    G[n // 2] = 1.0
    contact = np.where(G > 0, rng.choice([0.3, 1.0], size=(n, m)), 0.0)  # partial edge elements
    steps = draw(st.integers(n, 3 * n_c))
    R = 50.0 * rng.random((steps + n - 1 + draw(st.integers(0, 5)), m))
    probes = tuple((int(rng.integers(0, n)), int(rng.integers(0, m))) for _ in range(3))
    setup = RollingInput(
        G=G, T_band=T, IT_band=IT, R_road=R, load=1.0, dx=DX, dy=2e-3,
        zones={**standard_zones(G, 1, min(2, m)),  # per-column (bands, rib) and row-dependent (edges, random) zones
               "rib": (np.arange(m) < max(1, m // 2))[None, :] & (G > 0), "random": rng.random((n, m)) < 0.5},
        probes=probes, start_row=draw(st.integers(0, n_c - 1)),
        contact=contact,
    )
    return setup, rolling_kinematics(10.0, DX, n_c * DX, n, distance=steps * DX, upper_frequency=1.0)


@settings(max_examples=60)
@given(rolling_cases())
def test_fast_path_equals_oracle(case):
    setup, kinematics = case
    fast = roll(setup, kinematics)
    ref = roll_reference(setup, kinematics)
    assert relative_difference(fast.p_avg, ref["p_avg"]) <= 1e-9
    assert relative_difference(fast.total_force, ref["total_force"]) <= 1e-9
    assert relative_difference(fast.pitching_moment, ref["pitching_moment"]) <= 1e-9
    assert relative_difference(fast.rolling_moment, ref["rolling_moment"]) <= 1e-9
    assert relative_difference(list(fast.zone_force.values()), ref["zones"]) <= 1e-9
    assert relative_difference(fast.probe_force, ref["probes"]) <= 1e-9


def test_equilibrium_at_every_step():
    rng = np.random.default_rng(4)
    G = parabolic_patch(20, 16)
    T = rng.choice([0.0, 0.95, 1.0], size=(120, 16))
    IT = (T == 1).astype(float)
    kin = rolling_kinematics(25.0, DX, 0.12, 20, revolutions=2, upper_frequency=1.0)
    R = 2e4 * rng.random((kin.road_rows_needed, 16))
    result = roll(RollingInput(G, T, IT, R, 2000.0, DX, DX), kin)
    assert result.equilibrium_error <= 1e-9
    for k in (0, 57, kin.steps - 1):
        assert result.frame(k).sum() * DX * DX == pytest.approx(2000.0, rel=1e-9)
    errors = result.equilibrium_errors([0, 57, kin.steps - 1])
    assert errors.shape == (3,) and errors.max() <= 1e-9
    assert result.equilibrium_errors(57)[0] == pytest.approx(abs(result.frame(57).sum() * DX * DX - 2000) / 2000,
                                                             abs=1e-15)
    off = dataclasses.replace(result, p_avg=result.p_avg * 1.01)  # a wrong P_avg breaks Eq. 5 by its share of G·T
    assert off.equilibrium_errors([57])[0] > 1e-3 and off.equilibrium_error > 1e-3
    with pytest.raises(TreadexError, match="step"):
        result.equilibrium_errors([kin.steps])


def test_the_road_under_the_patch_moves_back_one_row_per_step_and_makes_the_frame():
    rng = np.random.default_rng(8)
    G = parabolic_patch(20, 16)
    T = np.ones((120, 16))  # slick: P = G·P_avg + contact·R
    kin = rolling_kinematics(25.0, DX, 0.12, 20, revolutions=1, upper_frequency=1.0)
    R = 2e4 * rng.random((kin.road_rows_needed, 16))
    result = roll(RollingInput(G, T, T.copy(), R, 2000.0, DX, DX), kin)
    first = result.road_under_patch(0)
    np.testing.assert_array_equal(first[-1], R[0])  # the trailing edge starts on the road's first row
    np.testing.assert_array_equal(result.road_under_patch(1)[1:], first[:-1])  # leading edge (row 0) -> trailing
    k = 37
    np.testing.assert_allclose(result.frame(k) - G * result.p_avg[k], (G > 0) * result.road_under_patch(k),
                               rtol=1e-12, atol=1e-9)
    with pytest.raises(TreadexError, match="step"):
        result.road_under_patch(kin.steps)


def test_slick_on_smooth_road_gives_flat_histories():
    G = parabolic_patch(25, 12)
    T = np.ones((200, 12))
    kin = rolling_kinematics(20.0, DX, 0.2, 25, revolutions=1, upper_frequency=1.0)
    setup = RollingInput(G, T, T.copy(), np.zeros((kin.road_rows_needed, 12)), 3000.0, DX, DX,
                         zones=standard_zones(G), probes=((3, 4), (12, 6)))
    result = roll(setup, kin)
    for history in [result.p_avg, result.cop_x, result.cop_y, *result.zone_force.values(), *result.probe_force]:
        assert np.ptp(history) <= 1e-9 * max(np.abs(history).max(), 1e-6)
    assert result.p_avg[0] == pytest.approx(3000.0 / (G.sum() * DX * DX), rel=1e-12)


def test_without_texture_each_frame_is_the_static_solution():
    rng = np.random.default_rng(5)
    G = parabolic_patch(15, 10)
    T = rng.choice([0.0, 0.6, 0.95, 1.0], size=(60, 10))
    T[::7] = 1.0
    IT = (T == 1).astype(float)
    kin = rolling_kinematics(15.0, DX, 0.06, 15, revolutions=1.5, upper_frequency=1.0)
    result = roll(RollingInput(G, T, IT, np.zeros((kin.road_rows_needed, 10)), 900.0, DX, DX, start_row=3), kin)
    for k in (0, 11, 44, kin.steps - 1):
        tread_rows = (k - np.arange(15) + 3) % 60
        static = solve_excitation(900.0, DX * DX, G, T[tread_rows])  # Eq. 4-6
        np.testing.assert_allclose(result.frame(k), static.pressure, rtol=1e-9, atol=1e-9 * static.p_avg)
        assert result.p_avg[k] == pytest.approx(static.p_avg, rel=1e-9)


@pytest.mark.parametrize("speed_kmh", [40.0, 80.0, 120.0])
def test_single_pitch_peak_at_speed_over_pitch_length(speed_kmh):
    pitch_rows, pitches, m, n = 25, 40, 8, 60  # 25 mm pitch, 1 m circumference
    one_pitch = np.ones((pitch_rows, m))
    one_pitch[:5] = 0.0  # a 5 mm transverse groove per pitch
    T = np.tile(one_pitch, (pitches, 1))
    G = parabolic_patch(n, m)
    V = speed_kmh / 3.6
    kin = rolling_kinematics(V, DX, pitches * pitch_rows * DX, n, revolutions=1, upper_frequency=1.0)
    lead, trail = edge_bands(G > 0, 3)
    setup = RollingInput(G, T, T.copy(), np.zeros((kin.road_rows_needed, m)), 4000.0, DX, DX, zones={"leading": lead})
    result = roll(setup, kin)
    spectrum = amplitude_spectrum(result.zone_force["leading"], kin.time_step)
    peak = spectrum.frequency[np.argmax(spectrum.values[1:]) + 1]
    assert abs(peak - V / (pitch_rows * DX)) <= spectrum.resolution


def test_zones_partition_and_ribs():
    G = parabolic_patch(10, 9)
    bands = lateral_bands(G.shape, 4)
    assert np.array_equal(np.sum(bands, axis=0), np.ones(G.shape))
    lead, trail = edge_bands(np.ones((10, 9), bool), 3)
    assert lead[:3].all() and not lead[3:].any() and trail[-3:].all() and not trail[:-3].any()
    IT = np.ones((50, 12))
    IT[:, 3:5] = 0  # circumferential groove
    IT[:, 9] = 0
    assert rib_columns(IT) == [(0, 3), (5, 9), (10, 12)]


def test_curved_edge_bands_follow_the_outline():
    contact = np.zeros((8, 3), bool)
    contact[2:6, 0] = contact[0:8, 1] = contact[3:5, 2] = True
    lead, trail = edge_bands(contact, 2)
    assert np.flatnonzero(lead[:, 0]).tolist() == [2, 3]
    assert np.flatnonzero(lead[:, 1]).tolist() == [0, 1]
    assert np.flatnonzero(trail[:, 2]).tolist() == [3, 4]


def _setup(**changes):
    G = parabolic_patch(10, 4)
    T = np.ones((40, 4))
    base = dict(G=G, T_band=T, IT_band=T.copy(), R_road=np.zeros((200, 4)), load=100.0, dx=DX, dy=DX)
    base.update(changes)
    return RollingInput(**base)


def _kin(**changes):
    args = dict(speed=10.0, element_length=DX, circumference=0.04, patch_rows=10, revolutions=1, upper_frequency=1.0)
    args.update(changes)
    return rolling_kinematics(**args)


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: _kin(speed=0.0), "speed: must be > 0, got 0.0 m/s"),
        (lambda: _kin(speed=-3.0), "speed: must be > 0, got -3.0"),
        (lambda: _kin(revolutions=None, distance=0.005), "shorter than one patch passage"),
        (lambda: _kin(revolutions=1, duration=1.0), "give exactly one of revolutions, distance, duration"),
        (lambda: roll(_setup(R_road=np.zeros((20, 4))), _kin()),
         r"road: 20 rows \(0.02 m\) is shorter than the 49 rows"),
        (lambda: roll(_setup(T_band=np.ones((40, 3)), IT_band=np.ones((40, 3))), _kin()),
         "T_band: must have 4 columns"),
        (lambda: roll(_setup(), _kin(element_length=2e-3, circumference=0.08)),
         "element_length 0.002 m differs from dx 0.001 m"),
        (lambda: roll(_setup(R_road=np.full((200, 4), 1e9)), _kin()), r"P_avg: is .* < 0 at step 0 \(t = 0 s\)"),
        (lambda: roll(_setup(probes=((10, 0),)), _kin()), r"probe \(10, 0\): outside the patch"),
        (lambda: roll(_setup(zones={"z": np.ones((3, 3), bool)}), _kin()), "zone 'z': mask shape"),
        (lambda: roll(_setup(T_band=np.zeros((40, 4))), _kin()), r"step 0 \(t = 0 s\): sum\(G\*T\) is 0"),
    ],
)
def test_bad_input(make, message):
    with pytest.raises(TreadexError, match=message):
        make()


def test_nyquist_below_band_of_interest_warns():
    with pytest.warns(TreadexWarning,
                      match="Nyquist frequency 5000 Hz lies below the upper frequency of interest 6000 Hz"):
        _kin(upper_frequency=6000.0)


def test_negative_p_avg_names_the_step_and_time():
    R = np.zeros((200, 4))
    R[30:, :] = 1e9  # texture arrives later in the run
    with pytest.raises(TreadexError, match=r"at step 21 \(t = 0.0021 s\)"):
        roll(_setup(R_road=R), _kin())


def test_frames_exports_and_tables(tmp_path):
    rng = np.random.default_rng(9)
    G = parabolic_patch(6, 5)
    T = rng.choice([0.6, 1.0], size=(30, 5))
    kin = rolling_kinematics(10.0, DX, 0.03, 6, revolutions=1, upper_frequency=1.0)
    R = 1e3 * rng.random((kin.road_rows_needed, 5))
    setup = RollingInput(G, T, (T == 1).astype(float), R, 50.0, DX, DX, zones=standard_zones(G, 1, 2),
                         probes=((2, 2),))
    result = roll(setup, kin)
    table = result.to_dataframe()
    assert len(table) == kin.steps and "zone_leading_n" in table and "probe_2_2_n" in table
    assert np.allclose(table["total_force_n"], 50.0, rtol=1e-12)
    dataset = result.to_xarray()
    assert dataset["zone_force"].shape == (4, kin.steps)
    field = result.force_field(3, 8)
    assert field.shape == (5, 6, 5)
    np.testing.assert_allclose(field.sum(("x", "y")), 50.0, rtol=1e-12)
    np.testing.assert_allclose(field.isel(time=0).values, result.frame(3) * DX * DX, rtol=1e-15)
    assert field["x"].values[0] > field["x"].values[-1]  # row 0 is the leading edge, x forward
    import pandas as pd
    import xarray as xr

    result.export_force_field(tmp_path / "f.nc", 3, 8)
    np.testing.assert_allclose(xr.open_dataset(tmp_path / "f.nc", engine="h5netcdf")["force"].values, field.values)
    result.export_force_field(tmp_path / "f.csv", 3, 8)
    long = pd.read_csv(tmp_path / "f.csv")
    assert list(long.columns) == ["time_s", "x_m", "y_m", "force_n"] and len(long) == 5 * 6 * 5
    result.export_force_field(tmp_path / "f.npz", 3, 8)
    with np.load(tmp_path / "f.npz", allow_pickle=False) as saved:
        np.testing.assert_allclose(saved["force_n"], field.values)
    with pytest.raises(TreadexError, match="unknown format '.txt'"):
        result.export_force_field(tmp_path / "f.txt")
    with pytest.raises(TreadexError, match=r"step: must be an integer in \[0, 29\], got 30"):
        result.frame(30)


def test_kinematics_pair_a_tread_row_with_one_road_spot():
    # Independent of the oracle's indexing: a single textured road row and a single marked tread
    # row must enter at the leading edge together and travel back one row per step, paired.
    n, m, n_c = 8, 3, 40
    G = np.ones((n, m))
    T = np.ones((n_c, m))
    IT = np.ones((n_c, m))
    IT[12] = 0.0  # tread row 12 cannot take texture pressure
    R = np.zeros((60, m))
    R[12 + n - 1] = 1e4  # the road spot that tread row 12 meets
    kin = rolling_kinematics(10.0, DX, n_c * DX, n, distance=30 * DX, upper_frequency=1.0)
    result = roll(RollingInput(G, T, IT, R, 10.0, DX, DX), kin)
    for k in range(kin.steps):
        frame = result.frame(k)
        excess = frame - frame.min()
        assert np.allclose(excess, 0.0, atol=1e-6)  # the bump always lands on the row that ignores it
    IT2 = np.ones((n_c, m))
    result = roll(RollingInput(G, T, IT2, R, 10.0, DX, DX), kin)
    for k in range(kin.steps):
        rows = np.flatnonzero(result.frame(k).max(axis=1) > result.frame(k).min() + 1.0)
        expected = [k - 12] if 0 <= k - 12 < n else []  # enters at row 0 (leading edge) at step 12
        assert rows.tolist() == expected


def _fields_of(result):
    return [result.p_avg, result.pitching_moment, result.rolling_moment, result.probe_force,
            *result.zone_force.values()]


def test_a_new_road_reuses_the_tread_side_sums_and_gives_the_same_run():
    rng = np.random.default_rng(11)
    G = parabolic_patch(12, 10)
    T = rng.choice([0.0, 0.6, 1.0], size=(40, 10))
    T[:, 0] = 1.0
    IT = (T == 1.0).astype(float)
    kinematics = rolling_kinematics(10.0, DX, 40 * DX, 12, distance=40 * DX, upper_frequency=1.0)

    def setup(road_seed, T_band=T):
        R = 30.0 * np.random.default_rng(road_seed).random((kinematics.road_rows_needed, 10))
        return RollingInput(G=G, T_band=T_band, IT_band=(T_band == 1.0).astype(float), R_road=R, load=1.0, dx=DX,
                            dy=DX, zones=standard_zones(G), probes=((3, 4),))

    first = roll(setup(1), kinematics)
    fresh, reused = roll(setup(2), kinematics), roll(setup(2), kinematics, previous=first)
    assert reused.tread_sums is first.tread_sums  # not computed again
    for a, b in zip(_fields_of(reused), _fields_of(fresh)):
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=0)
    other_tread = 1.0 - IT * 0.4  # a different tread: nothing may be reused
    changed = roll(setup(2, other_tread), kinematics, previous=first)
    assert changed.tread_sums is not first.tread_sums
    for a, b in zip(_fields_of(changed), _fields_of(roll(setup(2, other_tread), kinematics))):
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=0)
