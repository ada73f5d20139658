"""Rolling runs composed from tread patterns, footprints and roads."""

import warnings

import numpy as np
import pytest

from core.contact.footprint import parametric_footprint
from core.errors import TreadexError, TreadexWarning
from core.road import aggregate_road, random_road, sinusoidal_road, smooth_road
from core.rolling.run import RollingOptions, TreadCompound, simulate_rolling
from core.tread.library import list_patterns, load_pattern
from core.tread.pattern import TreadPattern

ROADS = {
    "smooth": lambda L, W, dx, dy: smooth_road(L, W, dx, element_width=dy),
    "sine": lambda L, W, dx, dy: sinusoidal_road(L, W, dx, wavelength=0.02, amplitude=0.4e-3, element_width=dy),
    "random": lambda L, W, dx, dy: random_road(L, W, dx, mpd=0.8e-3, seed=3, element_width=dy),
    "aggregate": lambda L, W, dx, dy: aggregate_road(L, W, dx, stone_size=0.01, coverage=0.7, mpd=1.0e-3, seed=3,
                                                     element_width=dy),
}


@pytest.fixture(scope="module")
def library_treads():
    return {name: load_pattern(name, element_size=2e-3) for name in list_patterns()}


def single_pitch_tread(dx=1e-3, pitch_rows=25, pitches=40, cols=120):
    one = np.ones((pitch_rows, cols))
    one[:5] = 0.0  # 5 mm transverse groove per pitch
    T = np.tile(one, (pitches, 1))
    return TreadPattern(T=T, IT=T.astype(np.int8), dx=dx, dy=dx, name="single-pitch",
                        pitch_lengths=(pitch_rows * dx,) * pitches)


@pytest.mark.parametrize("road_kind", sorted(ROADS))
@pytest.mark.parametrize("name", list_patterns())
def test_every_library_pattern_rolls_on_every_road(library_treads, name, road_kind):
    tread = library_treads[name]
    footprint = parametric_footprint(0.14, min(0.15, tread.width), tread.dx, tread.dy, shoulder_ratio=0.9)
    road = ROADS[road_kind](tread.circumferential_length + 0.16, footprint.shape[1] * tread.dy, tread.dx, tread.dy)
    run = simulate_rolling(tread, footprint, road, 4000.0, 60 / 3.6, options=RollingOptions(upper_frequency=1000))
    result = run.result
    assert result.equilibrium_error <= 1e-9
    assert result.p_avg.min() > 0
    assert run.kinematics.steps == tread.shape[0]
    spectrum = run.spectrum("leading")
    assert spectrum.values[1:].max() > 0
    assert np.isfinite(result.cop_x).all() and abs(result.cop_x).max() < 0.07
    if road_kind == "smooth" and name not in ("slick", "variable-pitch"):
        # On a smooth road a constant-pitch tread beats at a pitch harmonic.
        ratio = run.dominant_frequency() / run.pitch_frequency
        assert abs(ratio - round(ratio)) * run.pitch_frequency <= 3 * run.kinematics.frequency_resolution


@pytest.mark.parametrize("speed_kmh", [30.0, 70.0, 130.0])
def test_single_pitch_peak_follows_speed(speed_kmh):
    tread = single_pitch_tread()
    footprint = parametric_footprint(0.12, 0.12, tread.dx, tread.dy)
    road = smooth_road(1.2, 0.12, tread.dx)
    run = simulate_rolling(tread, footprint, road, 3000.0, speed_kmh / 3.6, options=RollingOptions(upper_frequency=100))
    expected = speed_kmh / 3.6 / 0.025
    assert abs(run.dominant_frequency() - expected) <= run.kinematics.frequency_resolution
    assert run.pitch_frequency == pytest.approx(expected, rel=1e-12)


def test_slick_on_smooth_road_is_flat():
    tread = load_pattern("slick", element_size=2e-3)
    footprint = parametric_footprint(0.14, 0.15, tread.dx, tread.dy)
    road = smooth_road(tread.circumferential_length + 0.2, 0.15, tread.dx, element_width=tread.dy)
    run = simulate_rolling(tread, footprint, road, 4000.0, 20.0, options=RollingOptions(upper_frequency=100))
    for history in [run.result.p_avg, run.result.cop_x, *run.result.zone_force.values()]:
        assert np.ptp(history) <= 1e-9 * np.abs(history).max() + 1e-12  # 1e-12 m: round-off of a centred CoP


def test_texture_adds_excitation_over_the_smooth_road():
    tread = load_pattern("summer-4rib", element_size=2e-3)
    footprint = parametric_footprint(0.14, 0.15, tread.dx, tread.dy)
    L, W = tread.circumferential_length + 0.2, 0.15
    smooth = simulate_rolling(tread, footprint, smooth_road(L, W, tread.dx, element_width=tread.dy), 4000.0, 20.0,
                              options=RollingOptions(upper_frequency=100))
    rough = simulate_rolling(tread, footprint, random_road(L, W, tread.dx, mpd=1e-3, seed=2, element_width=tread.dy),
                             4000.0, 20.0, options=RollingOptions(upper_frequency=100))
    assert np.std(rough.result.p_avg) > np.std(smooth.result.p_avg)
    assert np.std(rough.result.zone_force["leading"]) > np.std(smooth.result.zone_force["leading"])
    compound = TreadCompound()
    assert rough.reference_height > 0 and rough.stiffness == pytest.approx(compound.modulus / compound.depth)


def test_compound_natural_frequency_is_the_paper_rod():
    assert TreadCompound().natural_frequency == pytest.approx(1833, abs=1.5)


def test_band_above_natural_frequency_warns():
    tread = single_pitch_tread()
    run = simulate_rolling(tread, parametric_footprint(0.1, 0.1, tread.dx, tread.dy), smooth_road(1.2, 0.12, tread.dx),
                           3000.0, 20.0, options=RollingOptions(upper_frequency=100))
    with pytest.warns(TreadexWarning, match="above the tread natural frequency"):
        run.spectrum("leading", max_frequency=2500.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run.spectrum("leading", max_frequency=1000.0)


def test_user_masks_and_probes():
    tread = single_pitch_tread()
    footprint = parametric_footprint(0.1, 0.1, tread.dx, tread.dy)
    mask = np.zeros(footprint.shape, bool)
    mask[:, :50] = True
    run = simulate_rolling(tread, footprint, smooth_road(1.2, 0.12, tread.dx), 3000.0, 20.0,
                           options=RollingOptions(masks={"left_half": mask}, probes=((50, 50),), upper_frequency=100))
    halves = run.result.zone_force["left_half"]
    assert np.all(halves > 0) and np.all(halves < 3000.0)
    np.testing.assert_allclose(run.result.probe_force[0],
                               [run.result.frame(k)[50, 50] * 1e-6 for k in range(run.kinematics.steps)], rtol=1e-9)


@pytest.mark.parametrize(
    "change, message",
    [
        (dict(speed=0.0), "speed: must be > 0, got 0.0 m/s"),
        (dict(distance=0.05), "shorter than one patch passage"),
        (dict(road_length=0.5), r"road: 0.5 m long, shorter than the 1.099 m the run needs"),
        (dict(footprint_dx=2e-3), r"element size: dx differs \(tread 1 mm, footprint 2 mm, road 1 mm\)"),
        (dict(tread_cols=80), r"tread band: 80 columns \(80 mm\) is narrower than the patch \(100 columns, 100 mm\)"),
        (dict(load=10.0, rough=True), r"P_avg: is .* at step 0 \(t = 0 s\).*lower the bedding stiffness"),
    ],
)
def test_bad_input(change, message):
    tread = single_pitch_tread(cols=change.get("tread_cols", 120))
    dx = change.get("footprint_dx", 1e-3)
    footprint = parametric_footprint(0.1, 0.1, dx, dx)
    length = change.get("road_length", 1.2)
    road = random_road(length, 0.12, 1e-3, mpd=2e-3, seed=1) if change.get("rough") else smooth_road(length, 0.12, 1e-3)
    kwargs = {"distance": change["distance"]} if "distance" in change else {}
    with pytest.raises(TreadexError, match=message):
        simulate_rolling(tread, footprint, road, change.get("load", 3000.0), change.get("speed", 20.0),
                         options=RollingOptions(upper_frequency=100), **kwargs)


def test_centre_of_pressure_follows_the_footprint_orientation():
    # A slick on a smooth road carries G itself: the rolling CoP is the footprint's, ahead for cop_shift > 0.
    tread = load_pattern("slick", element_size=2e-3)
    footprint = parametric_footprint(0.14, 0.15, tread.dx, tread.dy, cop_shift=0.03, lateral="crowned",
                                     lateral_strength=0.2)
    road = smooth_road(tread.circumferential_length + 0.2, 0.15, tread.dx, element_width=tread.dy)
    run = simulate_rolling(tread, footprint, road, 4000.0, 20.0, options=RollingOptions(upper_frequency=100))
    np.testing.assert_allclose(run.result.cop_x, footprint.cop_x, rtol=1e-9)
    assert footprint.cop_x == pytest.approx(0.03 * 0.14, rel=0.01) and run.result.cop_x.min() > 0
    assert run.result.zone_force["leading"].mean() > run.result.zone_force["trailing"].mean()


def test_a_run_at_another_speed_equals_rolling_again():
    tread = single_pitch_tread()
    footprint = parametric_footprint(0.12, 0.12, tread.dx, tread.dy)
    road = random_road(1.2, 0.124, tread.dx, mpd=0.8e-3, seed=5)
    options = RollingOptions(upper_frequency=1000, probes=((40, 30),))
    slow = simulate_rolling(tread, footprint, road, 3000.0, 30 / 3.6, options=options)
    fast = simulate_rolling(tread, footprint, road, 3000.0, 90 / 3.6, options=options)
    retimed = slow.at_speed(90 / 3.6)
    assert retimed.kinematics == fast.kinematics
    assert np.allclose(retimed.result.time, fast.result.time, rtol=1e-14, atol=0)
    for name in ("p_avg", "pitching_moment", "rolling_moment", "probe_force"):
        assert np.allclose(getattr(retimed.result, name), getattr(fast.result, name), rtol=1e-12, atol=0)
    for zone, force in fast.result.zone_force.items():
        assert np.allclose(retimed.result.zone_force[zone], force, rtol=1e-12, atol=0)
    assert retimed.dominant_frequency() == pytest.approx(3 * slow.dominant_frequency(), rel=1e-12)
    assert retimed.result.equilibrium_error == pytest.approx(fast.result.equilibrium_error, abs=1e-12)
    assert slow.kinematics.speed == pytest.approx(30 / 3.6)  # the original is left as it was


def test_a_faster_retimed_run_warns_about_nyquist_like_a_new_run():
    tread = single_pitch_tread(dx=5e-3, pitch_rows=10, pitches=20, cols=24)
    footprint = parametric_footprint(0.12, 0.12, tread.dx, tread.dy)
    road = smooth_road(1.2, 0.13, tread.dx)
    run = simulate_rolling(tread, footprint, road, 3000.0, 10.0, options=RollingOptions(upper_frequency=1000))
    assert run.warnings == ()
    with pytest.warns(TreadexWarning, match="Nyquist frequency 500 Hz lies below") as caught:
        retimed = run.at_speed(5.0)
    assert retimed.warnings == tuple(str(w.message) for w in caught)
    with pytest.raises(TreadexError, match="speed: must be .*-1"):
        run.at_speed(-1.0)


def test_retiming_shares_an_equilibrium_check_once_made_and_stays_lazy_before():
    tread = single_pitch_tread(dx=5e-3, pitch_rows=10, pitches=20, cols=24)
    footprint = parametric_footprint(0.12, 0.12, tread.dx, tread.dy)
    road = random_road(1.2, 0.13, tread.dx, mpd=0.8e-3, seed=2)
    run = simulate_rolling(tread, footprint, road, 3000.0, 10.0, options=RollingOptions(upper_frequency=500))
    lazy = run.at_speed(12.0)
    assert "equilibrium_error" not in vars(lazy.result)  # a speed change does not pay for the check
    checked = run.result.equilibrium_error
    shared = run.at_speed(14.0)
    assert vars(shared.result)["equilibrium_error"] == checked
    assert lazy.result.equilibrium_error == pytest.approx(checked, abs=1e-15)
