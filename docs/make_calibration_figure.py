"""Render docs/response-calibration.png: a belt fitted to synthetic modes and a synthetic mobility.

    .venv/bin/python docs/make_calibration_figure.py

The data are generated from a known belt (core.response.calibration.synthetic, never a
measurement): the modes n = 0-40, m = 1-4 with 0.3 % noise on the frequencies, and the
drive-point mobility on the centre line, 50-1250 Hz, with 2 % noise. The belt of the
default design is fitted to both jointly (core.response.calibration.fit_design, the one
path of the command line and the app). Left, the measured modes over the fitted belt's
dispersion curves; right, the measured mobility over the fitted one.
"""

import dataclasses
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "docs")]

from core import Design  # noqa: E402
from core.response.belt import natural_frequency  # noqa: E402
from core.response.calibration import design_belt, fit_design, synthetic_mobility, synthetic_modes  # noqa: E402
from core.response.calibration.model import (  # noqa: E402
    default_mobility_cutoff,
    drive_point_mobility,
    mobility_modes,
)

FIGURE = ROOT / "docs" / "response-calibration.png"
#: The synthetic tire's belt (the default design's radius and width).
TRUTH = {"mass_per_area": 10.0, "bending_x": 7.0, "bending_y": 1.5, "bending_xy": 0.8, "tension_x": 3.5e4,
         "tension_y": 6.0e3, "foundation": 1.3e6, "loss_factor": 0.08}


def calibration():
    """(modes, mobility, fit) of the default design's belt fitted to the synthetic tire."""
    truth = dataclasses.replace(design_belt(Design()), **TRUTH)
    modes = synthetic_modes(truth, max_n=40, max_m=4, noise=3e-3, seed=1)
    mobility = synthetic_mobility(truth, np.geomspace(50.0, 1250.0, 160), noise=0.02, seed=2)
    return modes, mobility, fit_design(Design(), modes=modes, mobility=mobility)


def calibration_figure(modes, mobility, fit):
    from bokeh.layouts import row
    from bokeh.plotting import figure

    colours = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728")
    left = figure(width=460, height=420, toolbar_location=None, x_axis_label="circumferential order n",
                  y_axis_label="natural frequency [Hz]",
                  title=f"Modes: synthetic data (dots), fitted belt (RMS error {100 * fit.rms_relative_error:.2f} %)")
    n = np.arange(41)
    for m, colour in zip(range(1, 5), colours):
        left.line(n, natural_frequency(fit.belt, n, m), color=colour, line_width=1.5, legend_label=f"m = {m}")
        mine = modes.m == m
        left.scatter(modes.n[mine], modes.frequency[mine], color=colour, size=4)
    left.legend.location = "top_left"
    fitted = drive_point_mobility(fit.belt, mobility.frequency, 0.0,
                                  mobility_modes(fit.belt, default_mobility_cutoff(mobility.frequency)))
    right = figure(width=460, height=420, toolbar_location=None, x_axis_type="log", x_axis_label="frequency [Hz]",
                   x_range=(45.0, 1400.0),
                   y_axis_label="mobility [dB re 1 m/(s·N)]",
                   title=f"Drive-point mobility (RMS error {fit.mobility_rms_error_db:.2f} dB)")
    right.scatter(mobility.frequency, 20 * np.log10(np.abs(mobility.mobility)), color="grey", size=3,
                  legend_label="synthetic data (2 % noise)")
    right.line(mobility.frequency, 20 * np.log10(np.abs(fitted)), color="darkorange", line_width=2,
               legend_label="fitted belt")
    right.legend.location = "bottom_right"
    return row(left, right)


if __name__ == "__main__":
    from make_figures import screenshot

    modes, mobility, fit = calibration()
    screenshot(calibration_figure(modes, mobility, fit), FIGURE, size=(940, 440))
    print(f"{FIGURE}: RMS frequency error {100 * fit.rms_relative_error:.3f} %, mobility "
          f"{fit.mobility_rms_error_db:.2f} dB; " + ", ".join(f"{k} {v / TRUTH[k] - 1:+.2%}"
                                                             for k, v in fit.values.items()))
