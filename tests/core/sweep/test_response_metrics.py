"""The belt response's sweep metrics: the figures of core.simulation.respond, asked for by name only."""

import json
import math

import pytest

from core import Design, simulate
from core.simulation import respond
from core.sweep.metrics import DEFAULT_METRICS, RESPONSE_METRICS, SCALARS, point_metrics

from ..cli.in_process import run

DESIGN = Design().replace({"tread.element_size": 4e-3, "road.kind": "smooth", "analysis.upper_frequency": 1500.0})


def test_response_metrics_are_the_responses_figures():
    simulation = simulate(DESIGN, warn=False)
    scalars = point_metrics(simulation, metrics=RESPONSE_METRICS)["scalars"]
    _, response = respond(DESIGN, warn=False)
    assert scalars["overall_velocity_level"] == response.overall_velocity_level
    assert scalars["radiated_power_proxy"] == response.radiated_power_level
    assert scalars["spindle_force_peak_frequency"] == response.spindle_force_peak
    assert all(math.isfinite(v) for v in scalars.values())
    assert all(name in SCALARS for name in RESPONSE_METRICS)
    assert not set(RESPONSE_METRICS) & set(DEFAULT_METRICS)  # a sweep drives the belt only when asked


def test_the_sweep_command_takes_response_metrics_and_a_belt_axis():
    status, out, err = run("sweep", "summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80",
                           "--road-kind", "smooth", "--fmax", "1500", "--vary", "belt.loss_factor=0.05,0.2",
                           "--metrics", "overall_velocity_level,radiated_power_proxy", "--workers", "1",
                           "--no-progress", "--json")
    assert status == 0, err
    metrics = json.loads(out)["metrics"]
    assert set(metrics) == {"overall_velocity_level", "radiated_power_proxy"}
    # more damping, less vibration
    low = respond(DESIGN.replace("belt.loss_factor", 0.2), warn=False)[1].overall_velocity_level
    high = respond(DESIGN.replace("belt.loss_factor", 0.05), warn=False)[1].overall_velocity_level
    assert metrics["overall_velocity_level"]["min"] == pytest.approx(low) and low < high
    assert metrics["overall_velocity_level"]["max"] == pytest.approx(high)


def test_an_unknown_metric_is_refused_in_one_line():
    status, out, err = run("sweep", "summer-4rib", "--load-n", "4000", "--speed-kmh", "80", "--vary",
                           "road.seed=1,2", "--metrics", "loudness", "--workers", "1", "--no-progress")
    assert status == 2 and err.startswith("treadex sweep: error: metrics: unknown metric 'loudness'")
