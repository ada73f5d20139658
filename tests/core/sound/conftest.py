"""Coarse designs shared by the sound tests (module-scoped: each is simulated once per module)."""

import warnings

import pytest

from core import Design

#: A coarse smooth-road design: 4 mm elements, a band below the quasi-static limit.
SMOOTH = {"road.kind": "smooth", "tread.element_size": 4e-3, "analysis.upper_frequency": 1500.0}


@pytest.fixture(scope="module")
def smooth_design():
    return Design().replace(SMOOTH)


@pytest.fixture(scope="module")
def random_design():
    return Design().replace({**SMOOTH, "road.kind": "random", "road.seed": 7})


@pytest.fixture(scope="module")
def smooth_record(smooth_design):
    """One revolution of the smooth design, simulated (the record a test reads its lines from)."""
    from core import simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(smooth_design.replace({"operating.revolutions": 1.0}), warn=False)
