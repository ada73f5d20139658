"""The two contact models side by side on one patch: the figures against their definitions, and against the run."""

import numpy as np
import pytest

from core import Design, simulate
from core.cache import ResultCache
from core.contact.footprint import parametric_footprint
from core.errors import TextureOverloadError
from core.road.comparison import compare_contact_models, r_figures
from core.road.generators import random_road, smooth_road
from core.road.halfspace import nominal_pressure, patch_halfspace_pressure
from core.road.pressure import patch_road_pressure

E, DEPTH = 3.585e6, 7.62e-3  # the paper's compound [Pa] and tread depth [m]
COARSE = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": None, "operating.distance": 0.3,
                           "road.contact": "halfspace", "analysis.upper_frequency": 1500.0})


@pytest.fixture(scope="module")
def patch():
    footprint = parametric_footprint(0.08, 0.08, 2e-3, 2e-3)
    road = random_road(0.2, 0.1, 2e-3, mpd=0.8e-3, seed=4)
    p0 = nominal_pressure(2000.0, footprint)
    return footprint, road, p0, compare_contact_models(footprint, road, p0, E, DEPTH)


def test_each_model_is_its_own_patch_solve(patch):
    footprint, road, p0, c = patch
    np.testing.assert_array_equal(c.winkler.R, patch_road_pressure(footprint, road, 0, None, 75.0, E, DEPTH).R)
    np.testing.assert_allclose(c.halfspace.R, patch_halfspace_pressure(footprint, road, 0, p0, E).R, rtol=0, atol=1e-6)


def test_figures_follow_their_definitions(patch):
    footprint, road, p0, c = patch
    figures = c.figures(load=2000.0)
    mask = footprint.mask
    w, h = figures["winkler"], figures["halfspace"]
    Rw = c.winkler.R[mask]
    assert w["contact_fraction"] == pytest.approx(np.count_nonzero(Rw > 0) / Rw.size, rel=1e-15)
    assert w["pressure_max_kpa"] == pytest.approx((p0 - Rw.mean() + Rw.max()) / 1e3, rel=1e-12)
    assert (w["mean_gap_um"], w["solver_iterations"]) == (0.0, 0)
    assert h["contact_fraction"] == c.halfspace.contact_fraction and 0 < h["contact_fraction"] < 1
    assert h["mean_gap_um"] == pytest.approx(c.halfspace.mean_gap * 1e6) and h["mean_gap_um"] > 0
    assert h["solver_iterations"] == c.halfspace.iterations > 0
    for model, pressure in (("winkler", c.winkler), ("halfspace", c.halfspace)):
        f = figures[model]
        assert f["texture_load_n"] == pytest.approx(pressure.R.sum() * footprint.element_area, rel=1e-12)
        # Eq. 8 with T = IT = 1: P_avg·ΣG·A + ΣR·A = F_t
        carried = f["p_avg_kpa"] * 1e3 * footprint.G[mask].sum() * footprint.element_area + f["texture_load_n"]
        assert carried == pytest.approx(2000.0, rel=1e-12)
        assert f["texture_share"] == pytest.approx(f["texture_load_n"] / 2000.0, rel=1e-15)


def test_a_smooth_road_gives_no_texture_pressure_under_either_model():
    footprint = parametric_footprint(0.06, 0.06, 2e-3, 2e-3)
    c = compare_contact_models(footprint, smooth_road(0.1, 0.08, 2e-3), 2e5, E, DEPTH)
    assert not c.winkler.R.any() and not c.halfspace.R.any()
    assert c.figures()["halfspace"]["contact_fraction"] == 1.0


def test_an_overload_is_an_error_unless_only_compared(patch):
    footprint, road, p0, c = patch
    with pytest.raises(TextureOverloadError):
        r_figures(footprint, c.halfspace, load=1.0)
    lenient = r_figures(footprint, c.halfspace, load=1.0, strict=False)
    assert lenient["p_avg_kpa"] is None and lenient["texture_share"] > 1
    assert c.figures(load=1.0)["halfspace"]["p_avg_kpa"] is None


def test_a_designs_comparison_stands_where_its_run_starts():
    s = simulate(COARSE, cache=ResultCache())
    c = s.contact_comparison
    assert c.nominal_pressure == pytest.approx(COARSE.operating.load / s.footprint.contact_area, rel=1e-15)
    run_r = s.result.road_under_patch(0) * s.footprint.mask
    # the run's strip is solved in segments with margins, the comparison's patch alone: the same R near enough
    assert np.abs(c.halfspace.R - run_r).max() < 0.01 * run_r.max()
    assert np.abs(c.halfspace.R - s.result.road_under_patch(3) * s.footprint.mask).max() > 0.1 * run_r.max()
    # the bedding at the same place (its h_ref under this patch, not the whole strip's as in a Winkler run)
    winkler = simulate(COARSE.replace("road.contact", "winkler"), cache=ResultCache())
    np.testing.assert_array_equal(winkler.contact_comparison.winkler.R, c.winkler.R)


def test_a_design_on_a_finer_contact_grid_compares_on_it():
    d = COARSE.replace({"road.contact_element_size": 1e-3, "operating.distance": 0.08, "footprint.length": 0.06,
                        "footprint.width": 0.06})
    s = simulate(d, cache=ResultCache())
    c = s.contact_comparison
    assert s.contact_road.dx == pytest.approx(s.road.dx / 2) and c.halfspace.subdivision == (2, 2)
    assert c.winkler.R.shape == c.halfspace.R.shape == s.footprint.shape


def test_the_comparison_is_cached_on_what_it_reads():
    cache = ResultCache()
    s = simulate(COARSE, cache=cache)
    first = s.contact_comparison
    faster = simulate(COARSE.replace("operating.speed", 30.0), cache=cache)
    assert faster.contact_comparison is first and cache.built["contact comparison"] == 1  # the speed is not read
    other = simulate(COARSE.replace("road.poisson", 0.4), cache=cache)
    assert other.contact_comparison.halfspace.poisson == 0.4
