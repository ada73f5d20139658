"""Hypothesis properties of Eq. 4-8: equilibrium, positivity, unit independence."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from core import units
from core.contact import excitation as ex
from core.errors import TreadexError

shapes = st.one_of(
    st.tuples(st.integers(1, 40)), st.tuples(st.integers(1, 12), st.integers(1, 12))
)


@st.composite
def patches(draw):
    shape = draw(shapes)
    G = draw(arrays(float, shape, elements=st.floats(0.0, 3.0)))
    T = draw(arrays(float, shape, elements=st.sampled_from([0.0, 0.6, 0.95, 1.0]) | st.floats(0, 1)))
    IT = (T >= 0.5).astype(float)
    R = draw(arrays(float, shape, elements=st.floats(0.0, 5e5)))
    load = draw(st.floats(1.0, 1e5))
    area = draw(st.floats(1e-8, 1e-2))
    return load, area, G, T, R, IT


@given(patches())
def test_equilibrium_holds(case):
    load, area, G, T, R, IT = case
    assume(np.sum(G * T) > 1e-6)
    try:
        result = ex.solve_excitation(load, area, G, T, R, IT)
    except TreadexError as exc:  # only the texture-overload case may refuse
        assert str(exc).startswith("P_avg:")
        assert np.sum(R * IT) * area > load
        return
    assert result.equilibrium_error < 1e-12


@given(patches())
def test_pressure_is_eq_7_with_eq_8s_average(case):
    # the closed forms, written out independently of core.contact.excitation
    load, area, G, T, R, IT = case
    assume(np.sum(G * T) > 1e-6 and np.sum(R * IT) * area <= load)
    result = ex.solve_excitation(load, area, G, T, R, IT)
    p_avg = (load / area - np.sum(R * IT)) / np.sum(G * T)
    assert result.p_avg == pytest.approx(p_avg, rel=1e-12, abs=1e-9 * load / area)
    expected = G * T * p_avg + R * IT
    assert result.pressure == pytest.approx(expected, rel=1e-9, abs=1e-9 * max(1.0, float(np.max(expected))))
    # no tread in contact and no texture: no pressure
    empty = (G * T == 0) & (R * IT == 0)
    assert np.all(result.pressure[empty] == 0)


@given(patches())
def test_result_does_not_depend_on_units(case):
    load, area, G, T, R, IT = case
    assume(np.sum(G * T) > 1e-6 and np.sum(R * IT) * area <= 0.99 * load)
    si = ex.solve_excitation(load, area, G, T, R, IT)
    # Same physics in the paper's units: lbf, in², psi, then back to SI.
    us = ex.solve_excitation(
        units.n_to_lbf(load), units.m2_to_in2(area), G, T, units.pa_to_psi(R), IT
    )
    np.testing.assert_allclose(units.psi_to_pa(us.pressure), si.pressure, rtol=1e-9, atol=1e-9 * si.p_avg)
    assert units.psi_to_pa(us.p_avg) == pytest.approx(si.p_avg, rel=1e-9)
    np.testing.assert_allclose(units.lbf_to_n(us.force), si.force, rtol=1e-9, atol=1e-9 * load)
