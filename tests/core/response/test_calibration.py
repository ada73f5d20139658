"""Calibrating the belt: the fit recovers known parameters from synthetic data, its standard errors are honest,
unidentifiable fits are refused, and bad files are refused with one line.

Every expected value is the truth the synthetic data were generated from (core.response.calibration.synthetic);
the coverage tests count how often the truth lies within 3 reported standard errors over seeded trials.
"""

import dataclasses
import io
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import Design
from core.errors import TreadexError, TreadexWarning
from core.response.belt import Belt, natural_frequency, plate_stiffness
from core.response.calibration import (
    ModalData,
    fit_belt,
    read_mobility,
    read_modes,
    stiffness_basis,
    synthetic_mobility,
    synthetic_modes,
)
from core.response.calibration.model import (
    STIFFNESSES,
    drive_point_mobility,
    drive_point_mobility_gradient,
    mobility_modes,
)
from core.response.calibration.synthetic import mobility_csv, modes_csv

GEOMETRY = {"radius": 0.316, "width": 0.16}
TRUTH = Belt(**GEOMETRY, mass_per_area=10.0, bending_x=7.0, bending_y=1.5, bending_xy=0.8, tension_x=3.5e4,
             tension_y=6.0e3, foundation=1.3e6, loss_factor=0.08)
RING_TRUTH = Belt(model="ring", **GEOMETRY, mass_per_area=10.0, bending_x=7.0, tension_x=3.5e4, foundation=4.0e6)
START = Belt(**GEOMETRY)  # the default belt's parameters: every fit starts from them
MASS = {"mass_per_area": 10.0}  # a weighed belt
TRIALS = 100  # seeded trials of each coverage test (a fit of 164 modes takes ~10 ms)


def relative_errors(fit, truth):
    return {name: getattr(fit.belt, name) / getattr(truth, name) - 1 for name in fit.free}


# --------------------------------------------------------------------------- the model the fit varies
def test_the_stiffness_basis_is_kropps_plate_stiffness():
    n, m = np.meshgrid(np.arange(6), np.arange(1, 4))
    p = np.array([getattr(TRUTH, name) for name in STIFFNESSES["plate"]])
    kx, ky = n / TRUTH.radius, m * math.pi / TRUTH.width
    np.testing.assert_allclose(stiffness_basis(TRUTH, n, m) @ p, plate_stiffness(TRUTH, kx, ky), rtol=1e-13)


def test_the_mobility_model_is_the_point_receptance_times_i_omega():
    """Oracle: the modal sum written out mode by mode at the drive point (x = 0, y)."""
    belt, y, f = TRUTH, 0.02, np.array([80.0, 300.0, 900.0])
    orders = mobility_modes(belt, 1500.0)
    expected = np.zeros(f.size, complex)
    for n in orders[0]:
        for m in orders[1]:
            mass = belt.mass_per_area * (2.0 if n == 0 else 1.0) * math.pi * belt.radius * belt.width / 2
            shape = math.sin(m * math.pi * (y + belt.width / 2) / belt.width)
            w2 = (2 * math.pi * natural_frequency(belt, n, m)) ** 2
            expected += shape**2 / (mass * (w2 * (1 + 1j * belt.loss_factor) - (2 * math.pi * f) ** 2))
    np.testing.assert_allclose(drive_point_mobility(belt, f, y, orders), 2j * math.pi * f * expected, rtol=1e-10)


def test_the_mobilitys_analytic_gradient_is_its_central_difference():
    belt = dataclasses.replace(TRUTH, loss_exponent=-0.2, loss_reference_frequency=400.0)
    names = ("mass_per_area", *STIFFNESSES["plate"], "loss_factor", "loss_exponent")
    f, orders = np.array([70.0, 240.0, 610.0]), mobility_modes(belt, 1500.0)
    mobility, gradient = drive_point_mobility_gradient(belt, f, 0.03, orders, names)
    np.testing.assert_allclose(mobility, drive_point_mobility(belt, f, 0.03, orders), rtol=1e-12)
    step = 1e-6
    for j, name in enumerate(names):
        value = getattr(belt, name)
        if name == "loss_exponent":
            up, down = value + step, value - step
        else:
            up, down = value * math.exp(step), value * math.exp(-step)
        difference = (drive_point_mobility(dataclasses.replace(belt, **{name: up}), f, 0.03, orders)
                      - drive_point_mobility(dataclasses.replace(belt, **{name: down}), f, 0.03, orders)) / (2 * step)
        np.testing.assert_allclose(gradient[:, j], difference, rtol=1e-6, atol=1e-9 * np.abs(mobility).max())


# --------------------------------------------------------------------------- fits to modal frequencies
@pytest.fixture(scope="module")
def plate_fit():
    return fit_belt(START, modes=synthetic_modes(TRUTH, max_n=40, max_m=4, noise=1e-3, seed=1), fixed=MASS)


def test_with_a_tenth_of_a_percent_noise_the_plate_fit_recovers_every_parameter(plate_fit):
    assert set(plate_fit.free) == set(STIFFNESSES["plate"])
    assert len(plate_fit.modes) == 41 * 4
    for name, error in relative_errors(plate_fit, TRUTH).items():
        assert abs(error) < 0.05, name
    assert plate_fit.rms_relative_error < 0.01
    errors = [row["relative_error"] for row in plate_fit.modes]
    assert plate_fit.rms_relative_error == pytest.approx(math.sqrt(np.mean(np.square(errors))), rel=1e-12)
    assert all(row["fitted_hz"] == pytest.approx(float(natural_frequency(plate_fit.belt, row["n"], row["m"])),
                                               rel=1e-12) for row in plate_fit.modes)


def test_the_fits_figures_are_plain_values(plate_fit):
    out = json.loads(json.dumps(plate_fit.to_dict()))
    assert set(out["parameters"]) == set(plate_fit.free)
    assert out["fixed"] == MASS and out["model"] == "plate"
    matrix = np.array(out["correlation"]["matrix"])
    np.testing.assert_allclose(np.diag(matrix), 1.0, rtol=1e-12)
    np.testing.assert_allclose(matrix, matrix.T, atol=1e-12)
    assert out["condition_number"] >= 1 and out["mobility"] is None
    assert out["unmatched_model_modes"] and all(row["m"] > 4 or row["n"] > 40
                                              for row in out["unmatched_model_modes"])


def test_apply_puts_the_fitted_belt_in_the_design(plate_fit):
    design = plate_fit.apply(Design())
    for name in (*plate_fit.free, "mass_per_area"):
        assert getattr(design.belt, name) == pytest.approx(getattr(plate_fit.belt, name), rel=1e-15)
    assert design.belt.radius is None and design.belt.width is None  # the tread band's, as before


def coverage(truth, start, trials, **kwargs):
    """Share of seeded trials with 0.5 % noise whose every fitted parameter lies within 3σ of the truth."""
    covered = 0
    for seed in range(trials):
        fit = fit_belt(start, modes=synthetic_modes(truth, noise=5e-3, seed=100 + seed, **kwargs), fixed=MASS)
        covered += all(abs(getattr(fit.belt, k) - getattr(truth, k)) <= 3 * fit.standard_errors[k] for k in fit.free)
    return covered / trials


def test_with_half_a_percent_noise_the_standard_errors_cover_the_truth():
    assert coverage(TRUTH, START, TRIALS, max_n=40, max_m=4) >= 0.95


def test_the_ring_fit_recovers_its_parameters_and_covers_the_truth():
    start = dataclasses.replace(START, model="ring")
    fit = fit_belt(start, modes=synthetic_modes(RING_TRUTH, max_n=40, noise=1e-3, seed=3), fixed=MASS)
    assert set(fit.free) == set(STIFFNESSES["ring"]) and {row["m"] for row in fit.modes} == {0}
    for name, error in relative_errors(fit, RING_TRUTH).items():
        assert abs(error) < 0.05, name
    assert fit.rms_relative_error < 0.01
    assert coverage(RING_TRUTH, start, TRIALS, max_n=40) >= 0.95


@settings(max_examples=8, deadline=None)
@given(bending_x=st.floats(1.0, 20.0), bending_y=st.floats(0.3, 5.0), bending_xy=st.floats(0.2, 5.0),
       tension_x=st.floats(1e4, 8e4), tension_y=st.floats(2e3, 2e4), foundation=st.floats(3e5, 4e6),
       mass=st.floats(6.0, 20.0), seed=st.integers(0, 1000))
def test_over_the_parameter_ranges_the_fit_recovers_the_truth(bending_x, bending_y, bending_xy, tension_x,
                                                              tension_y, foundation, mass, seed):
    truth = Belt(**GEOMETRY, mass_per_area=mass, bending_x=bending_x, bending_y=bending_y, bending_xy=bending_xy,
                 tension_x=tension_x, tension_y=tension_y, foundation=foundation)
    fit = fit_belt(START, modes=synthetic_modes(truth, noise=1e-3, seed=seed), fixed={"mass_per_area": mass})
    for name, error in relative_errors(fit, truth).items():
        assert abs(error) < 0.05, name
    assert fit.rms_relative_error < 0.01


def test_unlabelled_modes_are_matched_by_assignment():
    data = synthetic_modes(TRUTH, noise=1e-3, seed=2)
    n, m = data.n.copy(), data.m.copy()
    n[::3] = m[::3] = np.nan  # a third of the modes without their orders
    fit = fit_belt(START, modes=ModalData(n=n, m=m, frequency=data.frequency), fixed=MASS)
    for name, error in relative_errors(fit, TRUTH).items():
        assert abs(error) < 0.05, name
    matched = [(row["n"], row["m"]) == (a, b) for row, a, b in zip(fit.modes, data.n, data.m)]
    assert np.mean(matched) > 0.9  # near-coincident pairs may swap within the noise
    assert [row["labelled"] for row in fit.modes] == (~np.isnan(n)).tolist()


def test_modes_all_unlabelled_are_matched_from_a_near_start():
    near = dataclasses.replace(TRUTH, bending_x=7.35, bending_y=1.42, tension_x=3.64e4, foundation=1.25e6)
    data = synthetic_modes(TRUTH, noise=1e-3, seed=4, labelled=False, below=600.0)
    fit = fit_belt(near, modes=data, fixed=MASS)
    for name, error in relative_errors(fit, TRUTH).items():
        assert abs(error) < 0.05, name
    assert fit.rms_relative_error < 0.01


def test_damping_values_fit_the_loss_factor_and_its_law():
    law = dataclasses.replace(TRUTH, loss_factor=0.1, loss_exponent=-0.3, loss_reference_frequency=500.0)
    data = synthetic_modes(law, noise=1e-3, seed=5, loss_noise=0.05)
    constant = fit_belt(dataclasses.replace(START, loss_reference_frequency=500.0), modes=data, fixed=MASS)
    assert "loss_factor" in constant.free and "loss_exponent" not in constant.free
    expected = math.exp(np.mean(np.log(data.loss_factor)))  # a constant η: the geometric mean
    assert constant.belt.loss_factor == pytest.approx(expected, rel=1e-10)
    free = (*STIFFNESSES["plate"], "loss_factor", "loss_exponent")
    fit = fit_belt(dataclasses.replace(START, loss_reference_frequency=500.0), modes=data, fixed=MASS, free=free)
    assert fit.belt.loss_factor == pytest.approx(0.1, rel=0.05)
    assert abs(fit.belt.loss_exponent + 0.3) < 3 * fit.standard_errors["loss_exponent"] + 1e-9


# --------------------------------------------------------------------------- fits to a mobility
FRF_FREQUENCY = np.geomspace(50.0, 1250.0, 160)


@pytest.fixture(scope="module")
def mobility_fit():
    return fit_belt(START, mobility=synthetic_mobility(TRUTH, FRF_FREQUENCY, noise=0.02, seed=6))


def test_a_mobility_fit_recovers_the_mass_and_the_stiffnesses(mobility_fit):
    assert "mass_per_area" in mobility_fit.free and "loss_factor" in mobility_fit.free
    for name, error in relative_errors(mobility_fit, TRUTH).items():
        assert abs(error) < 0.05, name


def test_a_mobility_fit_matches_the_bands_within_a_decibel(mobility_fit):
    truth = synthetic_mobility(TRUTH, FRF_FREQUENCY)  # without the noise
    fitted = drive_point_mobility(mobility_fit.belt, FRF_FREQUENCY, 0.0, mobility_modes(mobility_fit.belt, 3750.0))
    from core.response.calibration.fit import mobility_bands

    bands = [b for b in mobility_bands(FRF_FREQUENCY, truth.mobility, fitted) if 100 <= b["centre_hz"] <= 1000]
    assert len(bands) == 11
    assert all(abs(b["fitted_db"] - b["measured_db"]) < 1.0 for b in bands)
    reported = [b for b in mobility_fit.mobility_bands if 100 <= b["centre_hz"] <= 1000]
    assert all(abs(b["fitted_db"] - b["measured_db"]) < 1.0 for b in reported)


def test_modes_and_a_mobility_fit_jointly():
    fit = fit_belt(START, modes=synthetic_modes(TRUTH, noise=1e-3, seed=7),
                   mobility=synthetic_mobility(TRUTH, FRF_FREQUENCY, lateral=0.02, noise=0.02, seed=8), lateral=0.02)
    assert "mass_per_area" in fit.free and fit.sources == ("synthetic modes", "synthetic mobility")
    for name, error in relative_errors(fit, TRUTH).items():
        assert abs(error) < 0.05, name
    assert fit.rms_relative_error < 0.01 and fit.mobility_rms_error_db < 1.0


# --------------------------------------------------------------------------- identifiability
def test_modes_of_one_lateral_order_are_refused_naming_what_they_cannot_tell_apart():
    data = synthetic_modes(TRUTH, max_m=1, noise=1e-3)
    with pytest.raises(TreadexError, match=r"bending_y, tension_y and foundation cannot be told apart.*m = 1.*"
                                           r"other lateral orders.*--fix"):
        fit_belt(START, modes=data, fixed=MASS)
    fit = fit_belt(START, modes=data, fixed=MASS | {"tension_x": 3.5e4, "tension_y": 6e3, "foundation": 1.3e6})
    assert set(fit.free) == {"bending_x", "bending_xy", "bending_y"}  # the advice followed: identified


def test_frequencies_without_the_mass_are_refused_naming_the_mass():
    with pytest.raises(TreadexError, match=r"mass_per_area is free.*--belt-mass-kg or --mass-per-area-kg-m2.*"
                                           r"mobility") as refused:
        fit_belt(START, modes=synthetic_modes(TRUTH, noise=1e-3))
    assert "\n" not in str(refused.value)


def test_parameters_barely_told_apart_are_warned_of():
    data = synthetic_modes(RING_TRUTH, noise=1e-3, seed=9)
    high = data.n >= 30  # over n = 30-40 alone k_x⁴, k_x² and 1 are nearly proportional
    data = ModalData(n=data.n[high], m=data.m[high], frequency=data.frequency[high])
    with pytest.warns(TreadexWarning, match=r"are correlated \(.*\): the data barely tell them apart; give modes"):
        fit = fit_belt(dataclasses.replace(START, model="ring"), modes=data, fixed=MASS)
    assert any(line.startswith("belt fit: bending_x and tension_x are correlated") for line in fit.warnings)
    assert fit.warnings and np.max(np.abs(fit.correlation - np.eye(len(fit.free)))) > 0.99


# --------------------------------------------------------------------------- bad input
def modes_file(text):
    return io.StringIO(text)


@pytest.mark.parametrize(("text", "message"), [
    ("n,m,frequency\n0,1,91\n", r"column 'frequency' has no unit.*frequency_hz"),
    ("n,m,frequency_hz\n0,1,91\n0,1,92\n", r"\(n, m\) = \(0, 1\) is given twice"),
    ("n,m,frequency_hz\n0,1,-91\n", r"frequency of row 1 must be a positive number"),
    ("n,m,frequency_hz\n0,1,nan\n", r"frequency of row 1 must be a positive number, got nan"),
    ("n,m,frequency_hz\n0,,91\n", r"row 1 gives one of n and m"),
    ("n,m,frequency_hz,frequency_khz\n0,1,91,0.091\n", r"give the same quantity \(mixed units\?\)"),
    ("n,m,frequency [furlong]\n0,1,91\n", r"unit 'furlong' is not one of"),
    ("n,m,frequency_hz,damping_ratio,loss_factor\n0,1,91,0.05,0.1\n", r"damping_ratio or loss_factor, not both"),
])
def test_bad_modal_files_are_refused_with_one_line(text, message):
    with pytest.raises(TreadexError, match=message) as refused:
        read_modes(modes_file(text), name="modes.csv")
    assert str(refused.value).startswith("modes.csv: ") and "\n" not in str(refused.value)


@pytest.mark.parametrize(("text", "message"), [
    ("frequency_hz,mobility_real_m_s_n,mobility_imag_m_s_n\n100,1e-3,1e-3\n90,1e-3,1e-3\n",
     r"must increase; row 2 gives 90.0 Hz after 100.0 Hz"),
    ("frequency_hz,mobility_real_m_s_n,mobility_imag_mm_s_n\n100,1e-3,1\n", r"different units \(mixed units\)"),
    ("frequency_hz,magnitude,phase_deg\n100,1e-3,10\n", r"column 'magnitude' has no unit"),
    ("frequency_hz,magnitude_m_s_n\n100,1e-3\n", r"give frequency_hz with mobility_real and mobility_imag"),
])
def test_bad_mobility_files_are_refused_with_one_line(text, message):
    with pytest.raises(TreadexError, match=message):
        read_mobility(io.StringIO(text), name="frf.csv")


def test_the_files_read_back_what_was_written_in_si():
    data = synthetic_modes(TRUTH, max_n=3, max_m=2, loss_noise=0.1)
    back = read_modes(io.StringIO(modes_csv(data)))
    np.testing.assert_allclose(back.frequency, data.frequency, rtol=1e-8)
    np.testing.assert_allclose(back.loss_factor, data.loss_factor, rtol=1e-5)
    khz = read_modes(io.StringIO("n,m,frequency [kHz],damping_ratio\n0,1,0.0915,0.05\n,,0.095,0.04\n"))
    np.testing.assert_allclose(khz.frequency, [91.5, 95.0], rtol=1e-12)
    np.testing.assert_allclose(khz.loss_factor, [0.1, 0.08], rtol=1e-12)  # η = 2ζ
    assert khz.labelled.tolist() == [True, False]
    mobility = synthetic_mobility(TRUTH, FRF_FREQUENCY[:5])
    np.testing.assert_allclose(read_mobility(io.StringIO(mobility_csv(mobility))).mobility, mobility.mobility,
                               rtol=1e-8)
    polar = read_mobility(io.StringIO("frequency_hz,magnitude [mm/(s N)],phase_deg\n100,2,90\n"))
    np.testing.assert_allclose(polar.mobility, [2e-3j], atol=1e-18)


def test_fewer_modes_than_free_parameters_are_refused():
    data = synthetic_modes(TRUTH, max_n=1, max_m=2)
    with pytest.raises(TreadexError, match=r"4 modes for 6 free parameters.*give at least 6 or --fix some"):
        fit_belt(START, modes=dataclasses.replace(data, source="modes.csv"), fixed=MASS)


def test_a_diverging_fit_says_what_was_tried():
    data = synthetic_modes(TRUTH, max_n=20, max_m=3)
    shuffled = dataclasses.replace(data, frequency=np.random.default_rng(0).permutation(data.frequency))
    with pytest.raises(TreadexError, match=r"diverged: least_squares \(trust-region reflective on the "
                                           r"log-parameters .*matching round.*evaluations.*RMS residual"):
        fit_belt(START, modes=shuffled, fixed=MASS)


def test_parameters_the_model_does_not_have_are_refused():
    with pytest.raises(TreadexError, match=r"bending_y does not enter the ring's frequencies"):
        fit_belt(dataclasses.replace(START, model="ring"), modes=synthetic_modes(RING_TRUTH), fixed=MASS,
                 free=("bending_x", "bending_y"))
    with pytest.raises(TreadexError, match=r"'stiffness' is not a fittable parameter"):
        fit_belt(START, modes=synthetic_modes(TRUTH), fixed=MASS, free=("stiffness",))
    with pytest.raises(TreadexError, match=r"row 1 has m = 0; the plate's lateral orders start at m = 1"):
        fit_belt(START, modes=synthetic_modes(RING_TRUTH), fixed=MASS)
