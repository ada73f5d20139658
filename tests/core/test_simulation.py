"""simulate(design): the one path from a design to its result, against the stages composed by hand."""

import warnings

import numpy as np
import pytest

from core import Design, simulate
from core.cache import ResultCache
from core.contact.footprint import parametric_footprint
from core.design import EmbeddedFile, TreadDesign
from core.errors import TreadexError, TreadexWarning
from core.road.generators import random_road
from core.rolling.kinematics import rolling_kinematics
from core.rolling.run import RollingOptions, TreadCompound, road_extent, simulate_rolling
from core.simulation import solve_mechanics
from core.tread.library import load_pattern
from core.units import KMH

pytestmark = pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")

#: Coarse and short: 2 mm elements, a quarter revolution.
COARSE = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": 0.25, "analysis.probes": [[5, 30]],
                           "analysis.upper_frequency": 2500.0})


def histories(result):
    """Every history of a run as one dict of arrays (for exact comparisons)."""
    out = {"time": result.time, "p_avg": result.p_avg, "total": result.total_force, "pitch": result.pitching_moment,
           "roll": result.rolling_moment, "probes": result.probe_force}
    out |= {f"zone {k}": v for k, v in result.zone_force.items()}
    return out


def assert_identical(a, b):
    ha, hb = histories(a), histories(b)
    assert ha.keys() == hb.keys()
    for name in ha:
        assert np.array_equal(ha[name], hb[name]), name


def test_simulate_is_the_stages_composed_by_hand():
    s = simulate(COARSE, cache=ResultCache())
    tread = load_pattern("summer-4rib", element_size=2e-3)
    footprint = parametric_footprint(0.14, 0.14, tread.dx, tread.dy)
    kinematics = rolling_kinematics(80 * KMH, tread.dx, tread.circumferential_length, footprint.shape[0],
                                    revolutions=0.25, upper_frequency=0.0)
    length, width = road_extent(kinematics, footprint.shape[1], tread.dy)
    road = random_road(length, width, tread.dx, mpd=0.8e-3, seed=1, rolloff_wavelength=20e-3, hurst=0.8,
                       element_width=tread.dy)
    by_hand = simulate_rolling(tread, footprint, road, 4000.0, 80 * KMH, revolutions=0.25, compound=TreadCompound(),
                               options=RollingOptions(probes=((5, 30),)))
    assert_identical(s.result, by_hand.result)
    assert s.road.shape == (kinematics.road_rows_needed, footprint.shape[1])  # road_extent: no more, no less


def test_a_speed_change_retimes_the_cached_roll_exactly():
    shared = ResultCache()
    simulate(COARSE, cache=shared)
    built = shared.stats()["misses"]
    faster = COARSE.replace("operating.speed", 120 * KMH)
    retimed = simulate(faster, cache=shared)
    assert shared.stats()["misses"] == built + 1  # only the re-timing: no stage is built again
    fresh = simulate(faster, cache=ResultCache())
    assert_identical(retimed.result, fresh.result)
    assert retimed.kinematics.speed == fresh.kinematics.speed == 120 * KMH


def test_a_run_given_as_a_duration_rolls_again_at_another_speed():
    timed = COARSE.replace({"operating.revolutions": None, "operating.duration": 0.02})
    shared = ResultCache()
    slow = simulate(timed, cache=shared)
    fast = simulate(timed.replace("operating.speed", 30.0), cache=shared)
    assert fast.kinematics.steps > slow.kinematics.steps  # more road passes in the same time
    assert_identical(fast.result, simulate(timed.replace("operating.speed", 30.0), cache=ResultCache()).result)


def test_a_new_road_reuses_the_tread_side_and_gives_the_fresh_result():
    shared = ResultCache()
    first = simulate(COARSE, cache=shared)
    second = simulate(COARSE.replace("road.seed", 2), cache=shared)
    assert second.result.tread_sums is first.result.tread_sums  # reused, not recomputed
    assert_identical(second.result, simulate(COARSE.replace("road.seed", 2), cache=ResultCache()).result)


def test_same_design_same_numbers_in_a_new_cache():
    a = simulate(COARSE, cache=ResultCache())
    b = simulate(Design.from_json(COARSE.to_json()), cache=ResultCache())
    assert_identical(a.result, b.result)
    assert a.notes == b.notes


def test_warnings_come_on_every_call_cached_or_not():
    shared = ResultCache()
    for _ in range(2):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = simulate(COARSE, cache=shared)
        messages = [str(w.message) for w in caught if issubclass(w.category, TreadexWarning)]
        assert any("quasi-static" in m for m in messages)  # COARSE sets its band above C/(4h)
        assert s.notes == tuple(sorted(set(m.splitlines()[0] for m in messages)))


def test_shared_results_are_read_only():
    s = simulate(COARSE)
    for array in (s.result.p_avg, s.pattern.T, s.footprint.G, s.road.heights, s.result.zone_force["leading"]):
        assert not array.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0
    assert simulate(COARSE).run is s.run  # the second call is the cached run itself


def test_a_footprint_wider_than_the_tread_is_refused():
    with pytest.raises(TreadexError, match=r"footprint.width: 170 mm is wider than the tread \(160 mm\)"):
        simulate(COARSE.replace("footprint.width", 0.17))


def test_a_broken_upload_is_named_by_its_file_name():
    tread = TreadDesign.from_image("<b>scan</b>.png", b"not a png", width=0.16)
    with pytest.raises(TreadexError, match=r"<b>scan</b>\.png"):
        simulate(COARSE.replace("tread", tread), cache=ResultCache())


def test_a_slick_on_a_smooth_road_has_no_dominant_line():
    s = simulate(COARSE.replace({"tread.pattern": "slick", "road.kind": "smooth"}), cache=ResultCache())
    peak = s.dominant_peak("leading")
    assert peak.frequency is None and "constant" in peak.reason
    assert s.run.dominant_frequency("leading") is None
    tone = s.pitch_tone("leading")  # the same rule: no tone in a flat spectrum
    assert tone.frequency is None and "constant" in tone.reason


def test_the_pitch_tone_is_the_pitch_line_of_the_spectrum():
    s = simulate(COARSE.replace("road.kind", "smooth"), cache=ResultCache())
    tone = s.pitch_tone("leading")
    resolution = s.kinematics.frequency_resolution
    assert abs(tone.frequency - s.run.pitch_frequency) <= 1.5 * resolution
    spectrum = s.run.spectrum("leading")
    line = int(round(tone.frequency / resolution))
    assert tone.amplitude == spectrum.values[line] > 0
    # on a smooth road the tread's own tone is the strongest line of the leading zone
    assert tone.amplitude == pytest.approx(s.dominant_peak("leading").amplitude, rel=0.5)


def test_an_embedded_road_file_is_the_road():
    rows, cols = 700, 160
    heights = np.tile(np.linspace(0, 1, cols), (rows, 1))  # [mm], a lateral ramp
    csv = "\n".join(",".join(f"{v:.4f}" for v in row) for row in heights).encode()
    d = COARSE.replace({"road.kind": "file", "road.file": EmbeddedFile("ramp.csv", csv), "road.file_spacing": 1e-3})
    s = simulate(d, cache=ResultCache())
    assert s.road.heights.shape[1] == s.footprint.shape[1]
    assert np.all(np.diff(s.road.heights[0]) > 0)  # the ramp, laterally centred under the patch


def test_mechanics_are_solved_once_and_shared():
    shared = ResultCache()
    coarse = Design().replace({"mechanics.element_size": 1.0e-3, "mechanics.steps": 32}).mechanics
    first = solve_mechanics(coarse, cache=shared)
    assert solve_mechanics(coarse, cache=shared) is first
    assert 0.5 < first.rib.rib_factor < 1.0 and first.frf.peak_frequency > 0
