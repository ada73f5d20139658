"""A coarse roll shared by the response tests: 4 mm elements on a random road (both terms of Eq. 7 load the belt)."""

import pytest

from core import Design, simulate

COARSE = {"tread.element_size": 4e-3, "road.kind": "random", "road.seed": 5, "analysis.upper_frequency": 1500.0}


@pytest.fixture(scope="session")
def coarse_design():
    return Design().replace(COARSE)


@pytest.fixture(scope="session")
def coarse_roll(coarse_design):
    return simulate(coarse_design, warn=False)
