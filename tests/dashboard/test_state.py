"""AppState without a browser: edits become design changes, results come from simulate, bad input changes nothing."""

import io
import warnings

import imageio.v3 as iio
import numpy as np
import pytest

from core.cache import RESULTS, ResultCache
from core.design import Design
from core.simulation import simulate
from core.tread.library import analyse_pattern
from core.tread.rib_factor import rib_factor_law
from core.units import KMH, MILLIMETRE
from dashboard.state import MAX_UPLOAD_BYTES, AppState


@pytest.fixture(scope="module")
def shared():
    """One computed state for read-only checks."""
    return AppState()


@pytest.fixture
def state():
    messages = []
    s = AppState(notify=messages.append)
    s.messages = messages
    return s


def _png_bytes(groove_columns, shape=(120, 640)):
    image = np.full(shape, 255, np.uint8)
    for start in groove_columns:
        image[:, start : start + 40] = 0
    buffer = io.BytesIO()
    iio.imwrite(buffer, image, extension=".png")
    return buffer.getvalue()


def _npy_bytes(heights_mm):
    buffer = io.BytesIO()
    np.save(buffer, heights_mm)
    return buffer.getvalue()


def core_simulate(design, cache=None):
    """simulate(design) as a script calls it (its warnings are the run's notes, checked elsewhere)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(design, cache=cache)


def histories(simulation):
    """Every history of a simulation's run, for exact comparisons."""
    r = simulation.run.result
    out = {"time": r.time, "p_avg": r.p_avg, "total": r.total_force, "probes": r.probe_force, "cop_x": r.cop_x}
    return out | {f"zone {k}": v for k, v in r.zone_force.items()}


def assert_bit_identical(a, b):
    ha, hb = histories(a), histories(b)
    assert ha.keys() == hb.keys()
    for name in ha:
        assert np.array_equal(ha[name], hb[name]), name
    assert np.array_equal(a.pattern.T, b.pattern.T) and np.array_equal(a.footprint.G, b.footprint.G)
    assert np.array_equal(a.road.heights, b.road.heights)


def test_opens_on_the_default_design_with_every_stage_computed(shared):
    reference = analyse_pattern("summer-4rib")
    assert shared.design == Design() and shared.simulation.design is shared.design
    assert shared.tread_result.pattern.t_mean == pytest.approx(reference.pattern.t_mean)
    assert shared.footprint_result.dx == shared.tread_result.pattern.dx  # the tread's exact grid
    assert shared.road_result.dy == shared.tread_result.pattern.dy
    assert shared.run is shared.simulation.run and shared.tread_result is shared.simulation.tread
    assert shared.run.kinematics.speed == pytest.approx(80 * KMH)
    assert shared.run.result.equilibrium_error < 1e-9
    assert shared.revision == 1 and shared.last_error == ""


def test_the_app_and_the_core_give_bit_identical_results(state):
    with state.hold():
        state.operating.speed = 97.0
        state.road.param.update(kind="aggregate", seed=5)
        state.footprint.cop_shift = 0.02
    state.set_region_ratio(1, 0.5)
    state.add_probe(30, 40)
    design = state.design
    assert design.operating.speed == pytest.approx(97 * KMH) and design.road.kind == "aggregate"
    assert core_simulate(design).run is state.run  # the one shared cache
    assert_bit_identical(state.simulation, core_simulate(design, cache=ResultCache()))  # computed afresh: the same bits
    fresh = AppState()
    assert fresh.open_project("design.treadex.json", state.project_json().encode("utf-8"))
    assert fresh.design == design and fresh.design.key == design.key
    assert_bit_identical(fresh.simulation, core_simulate(Design.from_json(state.project_json()), cache=ResultCache()))


def test_a_second_state_reuses_the_cached_simulation_of_the_default_design(shared):
    before = RESULTS.stats()
    second = AppState()
    after = RESULTS.stats()
    assert second.run is shared.run and second.tread_result is shared.tread_result
    assert after["misses"] == before["misses"] and after["hits"] > before["hits"]


def test_speed_change_re_times_the_run_without_rolling_again(state):
    peak = state.run.dominant_frequency("leading")
    forces = state.run.result.zone_force["leading"]
    tread, footprint, road = state.tread_result, state.footprint_result, state.road_result
    misses = RESULTS.stats()["misses"]
    state.operating.speed = 123.0  # a speed no other test uses: its timing is not cached yet
    assert state.design.operating.speed == pytest.approx(123 * KMH)
    assert RESULTS.stats()["misses"] == misses + 1  # the re-timing, nothing else
    assert (state.tread_result, state.footprint_result, state.road_result) == (tread, footprint, road)
    assert state.run.kinematics.speed == pytest.approx(123 * KMH)
    assert state.run.result.zone_force["leading"] is forces  # same forces per position, a new time axis
    # one element per step: dt = dx/V, so every frequency scales with the speed
    assert state.run.dominant_frequency("leading") == pytest.approx(peak * 123 / 80)
    state.operating.load = 5123.0  # a new load rolls again, at the current speed
    assert state.run.result.zone_force["leading"] is not forces
    assert state.run.kinematics.speed == pytest.approx(123 * KMH)


def test_road_seed_rebuilds_only_the_road_and_the_run(state):
    tread, footprint = state.tread_result, state.footprint_result
    heights = np.array(state.road_result.heights)
    sums, forces = state.run.result.tread_sums, state.run.result.zone_force["leading"]
    state.road.seed = 2
    assert state.design.road.seed == 2
    assert state.tread_result is tread and state.footprint_result is footprint
    assert not np.allclose(state.road_result.heights, heights)
    assert state.run.result.tread_sums is sums  # the tread side of the roll is reused for a new road
    assert not np.allclose(state.run.result.zone_force["leading"], forces)


def test_going_back_to_earlier_settings_is_a_cache_hit(state):
    run = state.run
    state.operating.load = 5000.0
    assert state.run is not run
    state.operating.load = 4000.0
    assert state.run is run and state.design == Design()


def test_an_impossible_value_keeps_the_previous_design_and_notifies(state):
    revision, run, design = state.revision, state.run, state.design
    state.footprint.width = 300.0  # wider than the 160 mm tread
    assert state.messages[-1] == "footprint.width: 300 mm is wider than the tread (160 mm)"
    assert state.last_error == state.messages[-1]
    assert state.footprint.width == 140.0  # the setting is put back
    assert state.design is design and state.revision == revision and state.run is run


def test_a_value_the_design_refuses_is_named_and_put_back(state):
    design = state.design
    state.road.reference_percentile = 50.0
    assert state.design.road.reference_percentile == 50.0
    edited = state.design
    state.road.param.reference_percentile.bounds = (-10.0, 100.0)  # a form that let a bad value through
    state.road.reference_percentile = -5.0
    assert state.messages[-1] == "road.reference_percentile: must lie in [0, 100] %, got -5.0 %"
    assert state.road.reference_percentile == 50.0 and state.design is edited
    assert edited.replace("road.reference_percentile", design.road.reference_percentile) == design


def test_choosing_a_pattern_resets_the_tread_to_the_patterns_own_settings(state):
    state.tread.element_size = 2.0  # a choice of the computation: kept
    state.tread.width = 150.0  # an override of the pattern's own value: dropped with the pattern
    state.add_probe(10, 20)
    assert state.design.tread.width == pytest.approx(0.150) and state.design.analysis.probes == ((10, 20),)
    state.tread.pattern = "variable-pitch"
    tread = state.design.tread
    assert tread.pattern == "variable-pitch" and tread.width is None and tread.length is None
    assert tread.element_size == pytest.approx(2e-3)
    assert state.design.analysis.probes == ()  # patch cells of another tread
    resolved = tread.resolved()
    assert (state.tread.width, state.tread.length) == pytest.approx((160.0, 90.0))  # shown: the pattern's own
    assert state.tread.pitch_sequence == resolved.pitch_sequence and len(resolved.pitch_sequence) > 10
    assert state.tread_result.pattern.pitch_count == len(resolved.pitch_sequence)
    state.tread.pattern = "summer-4rib"
    assert state.design.tread.width is None and state.tread.width == 160.0 and state.tread.length == 30.0
    assert state.tread.pitch_sequence == ""


def test_a_corrupt_upload_keeps_the_tread_and_names_the_file(state):
    tread, design = state.tread_result, state.design
    assert state.upload_tread_image("broken.png", b"\x89PNG\r\n\x1a\n not an image") is False
    assert "broken.png" in state.last_error and "/tmp" not in state.last_error and "\n" not in state.last_error
    assert state.tread_result is tread and state.design is design
    assert state.tread.source == "library"


def test_an_oversized_or_empty_upload_is_refused_before_decoding(state):
    design = state.design
    assert state.upload_tread_image("huge.png", b"\0" * (MAX_UPLOAD_BYTES + 1)) is False
    assert "limit" in state.last_error
    assert state.upload_road_file("empty.csv", b"") is False
    assert state.last_error == "upload: empty.csv is empty"
    assert state.design is design


def test_an_upload_segments_with_auto_unless_a_method_was_chosen(state):
    assert state.tread.method == "otsu"  # summer-4rib's own, shown
    assert state.upload_tread_image("mine.png", _png_bytes([100, 300]))
    assert state.design.tread.method == "auto" and state.tread.method == "auto"
    state.tread.source = "library"
    state.tread.method = "ridge"
    assert state.upload_tread_image("mine.png", _png_bytes([100, 300]))
    assert state.design.tread.method == "ridge"


def test_an_uploaded_png_becomes_the_tread_at_the_shown_scale(state):
    assert state.upload_tread_image("mine.png", _png_bytes([100, 300])) is True
    tread = state.design.tread
    assert tread.pattern is None and tread.image.filename == "mine.png"
    # the form's values when it was uploaded: the scale and the band around a 205/55R16
    assert (tread.width, tread.length) == pytest.approx((0.160, 0.030))
    assert (tread.band, tread.tire_size) == ("tire_size", "205/55R16")
    pattern = state.tread_result.pattern
    assert pattern.t_mean == pytest.approx(1 - 80 / 640, abs=0.01)
    assert pattern.name == "mine" and state.tread.source == "image"
    assert len(state.tread_result.regions) == 2
    state.tread.source = "library"  # back to the pattern, and to the upload again
    assert state.design.tread.pattern == "summer-4rib"
    state.tread.source = "image"
    assert state.design.tread == tread


def test_an_uploaded_saved_pattern_is_the_tread_as_saved(state, tmp_path):
    state.tread.element_size = 2.0
    state.tread_result.pattern.to_npz(tmp_path / "saved.npz")
    saved = state.tread_result.pattern
    assert state.upload_tread_image("saved.npz", (tmp_path / "saved.npz").read_bytes())
    assert state.tread.source == "saved" and state.design.tread.saved.filename == "saved.npz"
    np.testing.assert_array_equal(state.tread_result.pattern.T, saved.T)
    assert state.tread_result.regions is None


def test_switching_to_an_image_before_any_upload_is_refused(state):
    design = state.design
    state.tread.source = "image"
    assert state.messages[-1] == "tread: upload an image first"
    assert state.tread.source == "library" and state.design is design


def test_setting_a_region_ratio_changes_its_t_by_the_rib_factor_law(state):
    region = state.tread_result.regions.regions[0]  # circumferential groove, 8 mm
    before = state.tread_result.pattern.t_mean
    assert state.set_region_ratio(region.id, 0.5)
    updated = state.tread_result.regions.regions[0]
    expected = float(rib_factor_law("paper").factor(np.array([0.5]), np.array([region.width_m]))[0])
    assert updated.rib_height_ratio == 0.5 and updated.t == pytest.approx(expected)
    assert state.tread_result.pattern.t_mean > before
    # a second ratio for the same region replaces the first annotation
    state.set_region_ratio(region.id, 0.25)
    annotations = state.design.tread.annotations
    assert sum(1 for a in annotations if a.rib_height_ratio in (0.5, 0.25)) == 1
    assert state.tread_result.regions.regions[0].rib_height_ratio == 0.25


@pytest.mark.parametrize("ratio, message", [(3.0, "region 1 ratio: must lie in [0, 1], got 3.0"),
                                            ("half", "region 1 ratio: expected a finite number, got 'half'")])
def test_a_bad_region_ratio_is_refused_by_the_core(state, ratio, message):
    design = state.design
    assert state.set_region_ratio(1, ratio) is False
    assert state.messages[-1] == message and state.design is design


def test_tapping_selects_the_region_under_the_point(state):
    assert state.select_point(along=15 * MILLIMETRE, across=40 * MILLIMETRE) == 1
    assert state.select_point(along=2 * MILLIMETRE, across=20 * MILLIMETRE) is None  # on contact, far from a groove


def test_a_probe_is_followed_by_the_run(state):
    state.add_probe(70, 75)
    assert state.design.analysis.probes == ((70, 75),)
    assert state.run.result.setup.probes == ((70, 75),)
    assert state.run.result.probe_force.shape[0] == 1


def test_us_units_keep_the_design(state):
    run, design = state.run, state.design
    state.units = "US"
    assert state.design.units == "US" and state.design.replace("units", "SI") == design  # SI inside, exactly
    assert state.footprint.param.width.label.endswith("[in]") and state.operating.param.speed.label == "Speed [mph]"
    assert state.operating.speed == pytest.approx(80 * KMH / (1609.344 / 3600))
    assert state.run is run
    state.operating.speed = 50.0  # an mph value, rolled in SI
    assert state.design.operating.speed == pytest.approx(50 * 1609.344 / 3600)


def test_two_states_are_independent():
    first, second = AppState(), AppState()
    first.operating.speed = 150.0
    first.road.seed = 9
    assert second.operating.speed == 80.0 and second.road.seed == 1 and second.design == Design()
    assert second.run.kinematics.speed == pytest.approx(80 * KMH)
    assert first.design.road.seed == 9 and first.run is not second.run


def test_uploads_differing_in_one_byte_are_different_designs_and_roads(state):
    # the results are keyed on every byte of an upload: a one-byte change in the middle is a new road
    rng = np.random.default_rng(3)
    heights = 0.5 * rng.standard_normal((4000, 200))
    changed = heights.copy()
    changed[2000, 100] += 5.0
    assert state.upload_road_file("scan.npy", _npy_bytes(heights))
    first_key, first_road = state.design.key, state.road_result
    assert state.upload_road_file("scan.npy", _npy_bytes(changed))
    assert state.design.key != first_key and state.road_result is not first_road
    assert not np.array_equal(state.road_result.heights, first_road.heights)


def test_mechanics_solution_gives_the_fe_results(state):
    state.mechanics.param.update(element_size=0.5, steps=64)
    assert state.design.mechanics.element_size == pytest.approx(0.5e-3) and state.design.mechanics.steps == 64
    assert state.solve_mechanics()
    result = state.mechanics_result
    assert 0 < result.rib.rib_factor < 1.2
    assert result.frf.rod_frequency == pytest.approx(1833, rel=0.01)
    assert AppState(design=state.design).solve_mechanics()  # another session: the cached solution
    from core.simulation import solve_mechanics

    assert solve_mechanics(state.design.mechanics) is result


def test_validation_notes_survive_a_cache_hit():
    state = AppState(design=Design().replace("analysis.upper_frequency", 2500.0))
    notes = list(state.notes)
    assert any("quasi-static" in n for n in notes)  # the 2.5 kHz band set lies above C/(4h) = 1833 Hz
    state.operating.speed = 90.0
    state.operating.speed = 80.0  # back to a cached run
    assert state.notes == notes


def test_the_nyquist_note_follows_the_speed_of_a_re_timed_run(state):
    assert not any("Nyquist" in n for n in state.notes)
    forces = state.run.result.zone_force["leading"]
    state.operating.speed = 8.0  # dt = 1 mm / (8 km/h): Nyquist 1.1 kHz, below the 2.5 kHz band
    nyquist = 8 * KMH / (2 * state.tread_result.pattern.dx)
    assert [n for n in state.notes if "Nyquist" in n] == [
        f"Nyquist frequency {nyquist:.6g} Hz lies below the upper frequency of interest 2500 Hz: refine the element "
        f"size below {8 * KMH / 5000 * 1e3:.3g} mm (Nyquist is V/(2·dx)) or lower the upper frequency of interest"]
    assert state.run.result.zone_force["leading"] is forces  # re-timed, not rolled again
    state.operating.speed = 80.0
    assert not any("Nyquist" in n for n in state.notes)
    assert not any("quasi-static" in n for n in state.notes)  # the default band is not set: not checked


def test_an_uploaded_pressure_map_becomes_the_footprint(state):
    # A CSV grid with all its pressure in the front half: G must follow it (row 0 = leading edge).
    grid = np.zeros((60, 40))
    grid[:30, 5:35] = 1.0
    data = "\n".join(",".join(f"{v:g}" for v in row) for row in grid).encode()
    assert state.upload_footprint_map("film.csv", data) is True
    footprint = state.footprint_result
    assert state.footprint.kind == "measured" and state.design.footprint.map.filename == "film.csv"
    assert footprint.g_mean == pytest.approx(1.0, rel=1e-12)
    assert footprint.cop_x > 0  # pressure ahead of the centre
    assert state.run.footprint is footprint
    state.footprint.kind = "parametric"  # the map stays in the design, to switch back to
    assert state.footprint_result.cop_x == pytest.approx(0.0, abs=1e-12)
    state.footprint.kind = "measured"
    assert state.footprint_result is footprint


def test_an_uploaded_road_file_becomes_the_road(state):
    rng = np.random.default_rng(3)
    before = state.road_result
    assert state.upload_road_file("scan.npy", _npy_bytes(0.5 * rng.standard_normal((4000, 200)))) is True
    assert state.road.kind == "file" and state.design.road.file.filename == "scan.npy"
    assert state.design.road.file_spacing == pytest.approx(1e-3)  # the form's spacing, in m
    road = state.road_result
    assert road is not before and road.shape[1] >= state.footprint_result.shape[1]
    assert np.std(road.heights) > 1e-4  # the file's texture, in m


def test_a_bad_road_file_keeps_the_previous_road(state):
    before, design = state.road_result, state.design
    assert state.upload_road_file("objects.npy", b"not a numpy file") is False
    assert state.road_result is before and state.design is design
    assert state.messages[-1].endswith("objects.npy: not a .npy file (no NumPy header)")
    assert state.road.kind == "random"  # the widget shows the design in force


def test_a_slick_on_a_smooth_road_has_no_peak_and_says_why():
    from dashboard.views import status_html

    state = AppState(pattern="slick")
    state.road.kind = "smooth"
    assert state.run.dominant_peak("leading").frequency is None
    html = status_html(state)
    assert 'data-peak=""' in html and 'data-pitch-hz=""' in html
    assert "no leading-zone peak: the leading zone&#x27;s force is constant over the run" in html
    assert " Hz at " not in html  # no level from an all-zero spectrum
