"""The half-space texture pressure (Tamaas's Polonsky-Keer solver) against closed forms, and in a rolling run.

Closed forms: K. L. Johnson, *Contact Mechanics*, 1985, ch. 13 (Westergaard's
sinusoid: full contact at p* = π·E*·Δ/λ, below it a contact fraction
(2/π)·arcsin(√(p̄/p*)) and p(x) = 2p̄·cos(πx/λ)·√(sin²(πa/λ) − sin²(πx/λ)) / sin²(πa/λ)
with sin²(πa/λ) = p̄/p*) and ch. 4 (Hertz: a = (3FR/4E*)^(1/3), p0 = 3F/(2πa²)).
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import Design, simulate
from core.cache import ResultCache
from core.contact.footprint import parametric_footprint
from core.errors import TreadexError
from core.road.generators import random_road, sinusoidal_road, smooth_road
from core.road.halfspace import (
    DEFAULT_POISSON,
    contact_subdivision,
    effective_modulus,
    element_average,
    halfspace_road_pressure,
    nominal_pressure,
    patch_halfspace_pressure,
    solve_halfspace,
)
from core.road.surface import RoadSurface, coarsen_road
from core.rolling.engine import material_fields

E = 3.585e6  # the paper's 520 psi compound [Pa]
E_STAR = E / (1 - DEFAULT_POISSON**2)
WAVELENGTH, AMPLITUDE = 10e-3, 0.1e-3  # [m]
P_STAR = math.pi * E_STAR * AMPLITUDE / WAVELENGTH  # Westergaard's full-contact pressure [Pa]
CELLS = 256  # along one wavelength


def westergaard(ratio, cells=CELLS):
    """One wavelength of Δ·cos(2πx/λ) (ridges across x) pressed at p̄ = ratio·p*; returns (x, solve)."""
    x = (np.arange(cells) + 0.5) * WAVELENGTH / cells
    heights = np.tile(AMPLITUDE * np.cos(2 * np.pi * x / WAVELENGTH)[:, None], (1, 4))
    return x, solve_halfspace(heights, WAVELENGTH / cells, 1e-3, ratio * P_STAR, E)


def test_effective_modulus_is_plane_strain():
    assert effective_modulus(E, 0.49) == pytest.approx(E / (1 - 0.49**2), rel=1e-15)
    assert effective_modulus(2e6, 0.25) == pytest.approx(2e6 / 0.9375, rel=1e-15)


def test_westergaard_full_contact_from_p_star_with_the_closed_form_pressure():
    x, above = westergaard(1.02)
    assert above.contact_fraction == 1.0 and above.mean_gap < 1e-12
    exact = 1.02 * P_STAR + P_STAR * np.cos(2 * np.pi * x / WAVELENGTH)  # p̄(1 + (p*/p̄)·cos)
    assert np.abs(above.pressure[:, 0] - exact).max() < 1e-6 * P_STAR
    assert above.pressure.min() == pytest.approx(exact.min(), rel=1e-6)  # p̄ − p*: it reaches 0 exactly at p̄ = p*
    _, below = westergaard(0.98)
    assert below.contact_fraction < 1.0 and below.mean_gap > 0


@pytest.mark.parametrize("ratio", [0.05, 0.2, 0.5, 0.8])
def test_westergaard_contact_fraction_below_p_star(ratio):
    _, solved = westergaard(ratio)
    assert solved.contact_fraction == pytest.approx(2 / math.pi * math.asin(math.sqrt(ratio)), abs=2.5 / CELLS)
    assert solved.pressure.mean() == pytest.approx(ratio * P_STAR, rel=1e-12)  # the nominal pressure is met


def test_westergaard_pressure_distribution_in_partial_contact():
    x, solved = westergaard(0.5, cells=512)
    s2 = 0.5  # sin²(πa/λ) = p̄/p*
    xc = np.where(x < WAVELENGTH / 2, x, x - WAVELENGTH)  # from the crest
    inside = np.sin(np.pi * xc / WAVELENGTH) ** 2 < s2
    exact = np.zeros_like(x)
    exact[inside] = (2 * 0.5 * P_STAR * np.cos(np.pi * xc[inside] / WAVELENGTH) / s2
                     * np.sqrt(s2 - np.sin(np.pi * xc[inside] / WAVELENGTH) ** 2))
    peak = 2 * math.sqrt(0.5) * P_STAR  # 2√(p̄·p*)
    assert solved.pressure_max == pytest.approx(peak, rel=0.01)
    assert np.abs(solved.pressure[:, 0] - exact).max() < 0.05 * peak  # the square-root edges are the worst


@settings(max_examples=12, deadline=None)
@given(st.floats(0.05, 0.95))
def test_westergaard_contact_fraction_property(ratio):
    _, solved = westergaard(ratio, cells=128)
    assert solved.contact_fraction == pytest.approx(2 / math.pi * math.asin(math.sqrt(ratio)), abs=2.5 / 128)


def test_hertz_spherical_cap_radius_and_peak_pressure():
    radius, a_hertz, size, n = 10e-3, 2e-3, 20e-3, 256  # a stone cap of 10 mm radius, a periodic cell 10a wide
    force = 4 * E_STAR * a_hertz**3 / (3 * radius)
    dx = size / n
    x = (np.arange(n) + 0.5) * dx - size / 2
    r2 = x[:, None] ** 2 + x[None, :] ** 2
    solved = solve_halfspace(-r2 / (2 * radius), dx, dx, force / size**2, E)
    a = math.sqrt(np.count_nonzero(solved.contact) * dx * dx / math.pi)
    p0 = 3 * force / (2 * math.pi * a_hertz**2)
    assert a == pytest.approx(a_hertz, rel=0.015)
    assert solved.pressure_max == pytest.approx(p0, rel=0.01)
    inside = r2 < (0.9 * a_hertz) ** 2
    assert np.abs(solved.pressure - p0 * np.sqrt(np.clip(1 - r2 / a_hertz**2, 0, None)))[inside].max() < 0.01 * p0
    assert solved.pressure.sum() * dx * dx == pytest.approx(force, rel=1e-12)


def smooth_texture(seed, n=64, m=48, dx=1e-3):
    """A periodic surface of a few long waves, low enough for full contact at 200 kPa."""
    rng = np.random.default_rng(seed)
    x = np.arange(n)[:, None] * dx
    y = np.arange(m)[None, :] * dx
    h = np.zeros((n, m))
    for _ in range(4):
        kx, ky = rng.integers(1, 4), rng.integers(0, 3)
        phase = 2 * np.pi * (kx * x / (n * dx) + ky * y / (m * dx)) + rng.uniform(0, 6)
        h += 2e-6 * rng.uniform(0.5, 1) * np.cos(phase)
    return h


@settings(max_examples=8, deadline=None)
@given(st.integers(0, 10_000), st.floats(1.5, 4.0))
def test_full_contact_is_linear_in_the_texture(seed, factor):
    h, p0 = smooth_texture(seed), 2e5
    one = halfspace_road_pressure(h, 0.5e-3, 0.5e-3, p0, E, subdivision=(2, 2), margin=0, segment=None)
    scaled = halfspace_road_pressure(factor * h, 0.5e-3, 0.5e-3, p0, E, subdivision=(2, 2), margin=0, segment=None)
    assert one.contact_fraction == scaled.contact_fraction == 1.0
    np.testing.assert_allclose(scaled.pressure - p0, factor * (one.pressure - p0), atol=1e-6 * p0)
    np.testing.assert_allclose(scaled.R, factor * one.R, atol=1e-6 * p0)
    assert one.R.max() > 0


def test_smooth_road_gives_zero_r():
    road = smooth_road(0.4, 0.1, 1e-3)
    texture = halfspace_road_pressure(road.heights, 1e-3, 1e-3, 2e5, E)
    assert np.array_equal(texture.R, np.zeros(road.shape)) and texture.iterations == 0
    assert texture.contact_fraction == 1.0 and texture.pressure_max == 2e5 and texture.mean_gap == 0.0


def test_element_average_keeps_the_force_and_r_is_the_excess_over_p0():
    h = random_road(0.032, 0.024, 0.5e-3, mpd=None, seed=3).heights  # periodic
    h = h * (0.3e-3 / np.ptp(h))  # 0.3 mm deep: partial contact
    texture = halfspace_road_pressure(h, 0.5e-3, 0.5e-3, 2e5, E, subdivision=(2, 4), margin=0, segment=None)
    assert texture.R.shape == (32, 12) and 0 < texture.contact_fraction < 1
    assert texture.pressure.mean() == pytest.approx(2e5, rel=1e-12)  # Σ p̄·A = p0·area: nothing lost
    np.testing.assert_array_equal(texture.R, np.maximum(texture.pressure - 2e5, 0.0))
    assert texture.R.sum() < texture.pressure.sum()  # R alone carries less than the load


def test_segments_match_one_solve_of_the_whole_strip():
    road = random_road(0.6, 0.1, 2e-3, mpd=0.8e-3, seed=5)
    whole = halfspace_road_pressure(road.heights, 2e-3, 2e-3, 2e5, E, segment=None)  # the strip in one solve
    cut = halfspace_road_pressure(road.heights, 2e-3, 2e-3, 2e5, E, segment=0.2)
    assert cut.segments == 3 and whole.segments == 1
    difference = np.abs(cut.pressure - whole.pressure)
    assert difference.max() < 0.1 * 2e5 and difference.mean() < 0.005 * 2e5


def test_patch_solve_is_in_footprint_orientation_and_masked():
    heights = np.zeros((120, 60))
    heights[5:8] = 0.3e-3  # a ridge across the road near its start: under the trailing edge
    road = RoadSurface(heights, 1e-3, 1e-3)
    patch = parametric_footprint(0.08, 0.05, 1e-3, shoulder_ratio=0.0)
    texture = patch_halfspace_pressure(patch, road, 0, 2e5, E)
    rows = np.flatnonzero(texture.R.max(axis=1) > 0)
    assert rows.min() >= 80 - 8 and rows.max() <= 80 - 6  # road rows 5..7 are patch rows 74..72
    assert np.all(texture.R[~patch.mask] == 0)
    assert 0 < texture.contact_fraction < 1 and texture.segments == 1


def test_a_finer_contact_grid_averages_onto_the_elements():
    fine = random_road(0.3, 0.06, 0.5e-3, mpd=0.8e-3, seed=2)
    road = coarsen_road(fine, 2, 2)
    np.testing.assert_allclose(road.heights, element_average(fine.heights, 2, 2), rtol=0, atol=1e-18)
    patch = parametric_footprint(0.1, 0.06, 1e-3)
    texture = patch_halfspace_pressure(patch, fine, 10, 2e5, E, margin=0.02)
    assert texture.R.shape == patch.shape and texture.subdivision == (2, 2)
    assert texture.contact_cell == (0.5e-3, 0.5e-3)


def test_nominal_pressure_is_the_load_over_the_contact_area():
    patch = parametric_footprint(0.15, 0.16, 1e-3)
    assert nominal_pressure(4000.0, patch) == pytest.approx(4000.0 / (0.15 * 0.16), rel=1e-12)


def test_contact_subdivision():
    assert contact_subdivision(1e-3, 1e-3, None) == (1, 1)
    assert contact_subdivision(1e-3, 2e-3, 0.5e-3) == (2, 4)
    assert contact_subdivision(1e-3, 1e-3, 1e-3) == (1, 1)


# ------------------------------------------------------------------ rolling with it

COARSE = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": None, "operating.distance": 0.3,
                           "road.contact": "halfspace", "analysis.upper_frequency": 1500.0})  # below C/(4h)


def test_every_rolled_step_carries_the_load_with_the_halfspace_r():
    s = simulate(COARSE, cache=ResultCache())
    run = s.run
    assert run.contact == "halfspace" and run.stiffness is None and run.reference_height is None
    steps = np.arange(run.kinematics.steps)
    assert run.result.equilibrium_errors(steps).max() < 1e-12
    # the engine windows the strip's R: road rows are those the texture was solved for
    np.testing.assert_array_equal(run.result.setup.R_road, run.texture.R[: run.result.setup.R_road.shape[0]])
    assert run.texture.nominal_pressure == pytest.approx(4000.0 / s.footprint.contact_area)
    T, Q = material_fields(run.result.setup, run.kinematics)
    assert Q.max() > 0 and np.all(run.result.p_avg > 0)
    winkler = simulate(COARSE.replace("road.contact", "winkler"), cache=ResultCache())
    assert not np.allclose(winkler.result.zone_force["leading"], run.result.zone_force["leading"])


def test_stage_keys_hold_the_contact_fields_only_for_the_halfspace():
    cache = ResultCache()

    def built(design):  # the builds of each stage that simulating the design adds
        before = dict(cache.built)
        simulate(design, cache=cache)
        return {name: cache.built[name] - before.get(name, 0) for name in ("road", "contact", "roll", "run")}

    winkler = COARSE.replace("road.contact", "winkler")
    simulate(winkler, cache=cache)
    no_builds = {"road": 0, "contact": 0, "roll": 0, "run": 0}
    assert built(winkler.replace("road.poisson", 0.45)) == no_builds  # a new design key, the same stages
    # the road is shared; the contact solve and the roll are new
    assert built(COARSE) == {"road": 0, "contact": 1, "roll": 1, "run": 1}
    # the bedding does not touch the half-space
    assert built(COARSE.replace({"road.stiffness": 1e9, "road.reference_percentile": 50.0})) == no_builds
    assert built(COARSE.replace("operating.speed", 30.0)) == {**no_builds, "run": 1}  # re-timed: no new solve
    assert built(COARSE.replace("road.poisson", 0.45)) == {"road": 0, "contact": 1, "roll": 1, "run": 1}


def test_a_finer_contact_grid_in_a_design_builds_the_road_on_it():
    d = COARSE.replace({"road.contact_element_size": 1e-3, "operating.distance": 0.08, "footprint.length": 0.06,
                        "footprint.width": 0.06})
    s = simulate(d, cache=ResultCache())
    assert s.run.texture.subdivision == (2, 2)
    assert s.road.heights.shape == s.run.texture.R.shape and s.road.dx == pytest.approx(s.pattern.dx)
    assert s.result.equilibrium_error < 1e-12


# ------------------------------------------------------------------ bad input

@pytest.mark.parametrize("pressure", [0.0, -1e5])
def test_pressure_must_be_positive(pressure):
    with pytest.raises(TreadexError, match=r"^pressure: the nominal pressure must be > 0, got"):
        solve_halfspace(np.zeros((8, 8)), 1e-3, 1e-3, pressure, E)


@pytest.mark.parametrize("poisson", [0.0, 0.5, 0.6, -0.1])
def test_poisson_must_lie_in_the_open_interval(poisson):
    with pytest.raises(TreadexError, match=r"^poisson: must lie in \(0, 0.5\), got"):
        effective_modulus(E, poisson)
    with pytest.raises(TreadexError, match=r"^road.poisson: must lie in \(0, 0.5\), got"):
        Design().replace("road.poisson", poisson)


def test_a_contact_element_larger_than_the_road_element_is_refused():
    with pytest.raises(TreadexError, match=r"^contact_element_size: 2 mm is larger than the road element"):
        contact_subdivision(1e-3, 1e-3, 2e-3)
    with pytest.raises(TreadexError, match=r"^road.contact_element_size: 3 mm is larger than the road element"):
        simulate(COARSE.replace("road.contact_element_size", 3e-3), cache=ResultCache())


def test_a_solver_that_does_not_converge_reports_its_residual():
    road = sinusoidal_road(0.02, 0.004, 0.1e-3, wavelength=5e-3, amplitude=0.05e-3)
    message = r"did not converge in 2 iterations \(residual [0-9.e+-]+ > tolerance 1e-08\)"
    with pytest.raises(TreadexError, match=message) as caught:
        solve_halfspace(road.heights, road.dx, road.dy, 1e4, E, max_iterations=2)
    assert "\n" not in str(caught.value)


def test_a_halfspace_r_that_would_carry_more_than_the_load_is_refused_with_advice():
    from dataclasses import replace

    from core.errors import TextureOverloadError
    from core.rolling.run import RollingOptions, simulate_rolling

    s = simulate(COARSE, cache=ResultCache())
    heavy = replace(s.run.texture, R=s.run.texture.R * 50)  # fifty times the solved excess
    with pytest.raises(TextureOverloadError, match=r"^P_avg: is .* < 0 at step \d+ .*; the half-space R \(its excess "
                                                   r"over 204.1 kPa\) carries more than the load") as caught:
        simulate_rolling(s.pattern, s.footprint, s.road, 4000.0, 20.0, distance=0.3, texture=heavy,
                         options=RollingOptions(contact="halfspace", upper_frequency=1500.0))
    assert "\n" not in str(caught.value) and "bedding" not in str(caught.value)
    with pytest.raises(TreadexError, match=r"^texture: a half-space R is used only with contact 'halfspace'"):
        simulate_rolling(s.pattern, s.footprint, s.road, 4000.0, 20.0, distance=0.3, texture=s.run.texture,
                         options=RollingOptions(upper_frequency=1500.0))


def test_a_running_solve_does_not_hold_other_threads_simulations():
    """The app's server simulates a half-space design in a thread; other sessions' runs must not wait for it."""
    import threading

    solving, release = threading.Event(), threading.Event()

    def progress(fraction, message):
        solving.set()
        assert release.wait(60)  # the solve stands still here, inside its stage

    thread = threading.Thread(target=lambda: simulate(COARSE, cache=ResultCache(), progress=progress, warn=False),
                              daemon=True)
    thread.start()
    try:
        assert solving.wait(60)
        other = {}
        runner = threading.Thread(target=lambda: other.setdefault(
            "run", simulate(COARSE.replace("road.contact", "winkler"), cache=ResultCache(), warn=False)), daemon=True)
        runner.start()
        runner.join(60)
        assert "run" in other and other["run"].run.contact == "winkler"  # done while the solve still stands
        assert thread.is_alive()
    finally:
        release.set()
        thread.join(120)
    assert not thread.is_alive()
