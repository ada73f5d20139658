"""Shared test configuration."""

import os

from hypothesis import HealthCheck, settings

# Shared CI machines are noisy: no per-example deadline, and a fixed example budget.
settings.register_profile(
    "treadex", deadline=None, max_examples=200, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "treadex"))
