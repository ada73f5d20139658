"""Running sweeps: the physics of a speed sweep, point-by-point agreement with simulate, failures, resume, Dask."""

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from core import simulation as simulation_module
from core.design import Design, TreadDesign
from core.errors import TreadexError
from core.simulation import simulate
from core.spectra import third_octave_edges
from core.sweep import read_dataset, run_sweep, write_dataset
from core.units import KMH

pytestmark = pytest.mark.filterwarnings("ignore::core.errors.TreadexWarning")

COARSE = {"tread.element_size": 2e-3}


@pytest.fixture(scope="module")
def base():
    return Design().replace(COARSE)


def quiet_simulate(design):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(design)


def overall_level_oracle(force, time_step, upper):
    """Energy in the 1/3-octave bands up to ``upper``, from a plain periodogram loop (dB re 1 N)."""
    x = np.asarray(force) - np.mean(force)
    n = x.size
    spectrum = np.fft.rfft(x)
    frequency = np.arange(spectrum.size) / (n * time_step)
    _, lower, upper_edges = third_octave_edges()
    total = 0.0
    for k in range(1, spectrum.size):
        power = abs(spectrum[k]) ** 2 / n**2 * (1 if 2 * k == n else 2)
        for lo, hi, centre in zip(lower, upper_edges, (10, 12.5, 16, 20, 25, 31.5, 40, 50, 63, 80, 100, 125, 160,
                                                       200, 250, 315, 400, 500, 630, 800, 1000, 1250, 1600,
                                                       2000, 2500, 3150, 4000, 5000, 6300, 8000, 10000, 12500,
                                                       16000, 20000)):
            if centre <= upper and lo <= frequency[k] < hi and hi <= 0.5 / time_step:
                total += power
    return 10 * math.log10(total)


def test_a_speed_sweep_moves_the_dominant_frequency_in_proportion_to_speed_exactly(base, monkeypatch):
    rolls = []
    roll = simulation_module.simulate_rolling
    monkeypatch.setattr(simulation_module, "simulate_rolling", lambda *a, **k: rolls.append(1) or roll(*a, **k))
    design = base.replace("road.seed", 9173)  # a road no other test rolls: the roll is not cached yet
    ds = run_sweep(design, ["operating.speed_kmh=40:120:5"], workers=1)
    speed = ds["operating.speed_kmh"].values
    np.testing.assert_allclose(ds.dominant_frequency.values / speed, ds.dominant_frequency.values[0] / speed[0],
                               rtol=1e-13)
    np.testing.assert_allclose(ds.pitch_frequency.values / (speed * KMH), ds.pitch_frequency.values[0] / (40 * KMH),
                               rtol=1e-13)
    assert len(rolls) == 1  # five speeds, one roll: re-timed (quasi-static)
    np.testing.assert_allclose(ds.overall_level.values, ds.overall_level.values[0], atol=0.2)  # same forces


def test_a_seed_sweep_matches_simulate_point_by_point(base):
    ds = run_sweep(base, ["road.seed=1:3:3"], workers=1)
    assert ds.status.values.tolist() == ["ok"] * 3
    for seed in (1, 2, 3):
        s = quiet_simulate(base.replace("road.seed", seed))
        point = ds.sel({"road.seed": seed})
        assert float(point.dominant_frequency) == s.dominant_peak().frequency
        assert float(point.p_avg_range) == float(np.ptp(s.result.p_avg))
        assert float(point.cop_x_range) == float(np.ptp(s.result.cop_x))
        k = s.kinematics
        oracle = overall_level_oracle(s.result.zone_force["leading"], k.time_step, base.analysis.top_frequency)
        assert float(point.overall_level) == pytest.approx(oracle, abs=1e-9)
        bands = point.band_level.sel(zone="leading")  # energy sum of the bands = the overall level
        total = 10 * math.log10(np.nansum(10 ** (bands.values / 10)))
        assert total == pytest.approx(float(point.overall_level), abs=1e-9)
    assert len(set(ds.overall_level.values.round(9))) == 3  # three roads, three levels


def test_every_variable_carries_units_and_a_description_and_the_base_design(base):
    ds = run_sweep(base, ["operating.load_n=3500,4500"], workers=1, bands=True, spectra=True)
    for name, variable in ds.variables.items():
        if name in ("zone", "point"):
            continue
        assert variable.attrs.get("units") and variable.attrs.get("description"), name
    assert Design.from_json(ds.attrs["base_design"]) == base and ds.attrs["base_design_key"] == base.key
    assert ds["operating.load_n"].attrs == {"units": "N", "path": "operating.load", "si_scale": 1.0,
                                            "description": "swept design field operating.load"}
    assert ds.amplitude.dims == ("operating.load_n", "zone", "frequency")
    # the peak-held spectrum keeps the line amplitudes of each point's own spectrum
    s = quiet_simulate(base.replace("operating.load", 4500.0))
    line = s.run.spectrum("leading")
    kept = ds.amplitude.sel({"operating.load_n": 4500.0, "zone": "leading"})
    assert float(kept.max()) == pytest.approx(float(line.values[line.frequency <= 2500].max()), rel=1e-12)


def test_failed_points_are_recorded_and_the_sweep_goes_on(base):
    ds = run_sweep(base, ["footprint.width_mm=100,400", "operating.load_n=0.5,4000"], workers=1)
    status = ds.status.values
    assert status[0, 1] == "ok"
    assert status[1, 1].startswith("failed: footprint.width: 400 mm is wider than the tread")  # in simulate
    assert status[0, 0] == ("failed: footprint.width_mm=100, operating.load_n=0.5: operating.load: must lie in "
                            "[1, 1e+06] N, got 0.5 N")  # the point's design cannot be made
    assert ds.attrs["failed"] == 3
    assert np.isnan(ds.dominant_frequency.values[1, 1]) and np.isfinite(ds.dominant_frequency.values[0, 1])


def test_resume_skips_the_finished_points(base, tmp_path):
    out = tmp_path / "seeds.nc"
    first = run_sweep(base, ["road.seed=1:4:4"], workers=1, out=out)
    partial = read_dataset(out)
    partial["dominant_frequency"][0] = 12345.0  # a finished point a rerun would overwrite
    partial["status"][2] = "not run"
    partial["dominant_frequency"][2] = np.nan
    write_dataset(partial, out)
    seen = []
    resumed = run_sweep(base, ["road.seed=1:4:4"], workers=1, out=out, resume=True,
                        progress=lambda done, total: seen.append((done, total)))
    assert seen[0] == (3, 4) and seen[-1] == (4, 4)  # three points kept, one run
    assert float(resumed.dominant_frequency[0]) == 12345.0
    assert float(resumed.dominant_frequency[2]) == float(first.dominant_frequency[2])
    xr.testing.assert_identical(resumed.band_level, first.band_level)
    assert read_dataset(out).status.values.tolist() == ["ok"] * 4


def test_resume_refuses_the_file_of_another_sweep(base, tmp_path):
    out = tmp_path / "s.nc"
    run_sweep(base, ["road.seed=1,2"], workers=1, out=out, bands=False)
    with pytest.raises(TreadexError, match="resume: .* holds a sweep with other values of road.seed"):
        run_sweep(base, ["road.seed=1,3"], workers=1, out=out, resume=True, bands=False)
    with pytest.raises(TreadexError, match="another base design"):
        run_sweep(base.replace("operating.load", 4100.0), ["road.seed=1,2"], workers=1, out=out, resume=True,
                  bands=False)
    with pytest.raises(TreadexError, match="another choice of band_level"):
        run_sweep(base, ["road.seed=1,2"], workers=1, out=out, resume=True)


def test_cancel_leaves_the_other_points_not_run(base):
    ds = run_sweep(base, ["road.seed=1:3:3"], workers=1, cancel=lambda: True, bands=False)
    assert ds.status.values.tolist() == ["not run"] * 3 and ds.attrs["failed"] == 0
    done = []
    speeds = run_sweep(base, ["operating.speed_kmh=50:90:3"], workers=1, bands=False,
                       progress=lambda finished, total: done.append(finished), cancel=lambda: done[-1] >= 1)
    assert speeds.status.values.tolist() == ["ok", "not run", "not run"]  # one roll group, stopped after a point


@pytest.mark.parametrize("suffix", [".nc", ".zarr"])
def test_netcdf_and_zarr_files_give_the_dataset_back(base, tmp_path, suffix):
    ds = run_sweep(base, ["road.seed=1,2", "operating.speed_kmh=60,90"], workers=1, spectra=True,
                   out=tmp_path / f"s{suffix}")
    back = read_dataset(tmp_path / f"s{suffix}")
    xr.testing.assert_identical(back.drop_attrs(), ds.drop_attrs())
    assert back.attrs["base_design_key"] == ds.attrs["base_design_key"] and back.status.dtype.kind == "U"
    assert not list(Path(tmp_path).glob(".*partial"))


def test_bad_sweep_options_are_refused(base, tmp_path):
    with pytest.raises(TreadexError, match="unknown metric 'loudness'"):
        run_sweep(base, ["road.seed=1"], metrics=["loudness"], workers=1)
    with pytest.raises(TreadexError, match=r"out: unknown format of .*s\.csv"):
        run_sweep(base, ["road.seed=1"], out=tmp_path / "s.csv", workers=1)
    with pytest.raises(TreadexError, match="resume: needs the output file"):
        run_sweep(base, ["road.seed=1"], resume=True, workers=1)


def test_a_local_dask_cluster_gives_what_one_process_gives(base):
    axes = ["road.seed=1,2,3"]
    here = run_sweep(base, axes, workers=1, bands=True)
    there = run_sweep(base, axes, workers=2, engine="cluster", bands=True)
    assert (there.attrs["workers"], there.attrs["engine"]) == (2, "cluster")
    xr.testing.assert_identical(there.drop_attrs(), here.drop_attrs())


def test_a_sweep_on_a_running_scheduler_gives_the_local_dataset(dask_scheduler, tmp_path):
    image = Path(__file__).parents[3] / "patterns" / "library" / "block-tiebar.png"
    tread = TreadDesign.from_image("my block.png", image.read_bytes(), width=0.16, length=0.032, depth_map=True,
                                   tire_size="205/55R16", element_size=2e-3)
    uploaded = Design(tread=tread)  # its bytes are scattered to the workers once, the JSON travels without them
    axes = ["road.seed=1,2", "footprint.width_mm=120,400"]
    here = run_sweep(uploaded, axes, workers=1, spectra=True)
    there = run_sweep(uploaded, axes, scheduler=dask_scheduler, spectra=True, out=tmp_path / "remote.nc")
    assert there.attrs["workers"] == 2
    assert here.status.values[:, 0].tolist() == ["ok", "ok"] and there.attrs["failed"] == 2
    xr.testing.assert_identical(there.drop_attrs(), here.drop_attrs())
    xr.testing.assert_identical(read_dataset(tmp_path / "remote.nc").drop_attrs(), here.drop_attrs())


def test_an_unreachable_scheduler_is_a_clear_error(base, monkeypatch):
    import socket

    from core.sweep import run as engine

    monkeypatch.setattr(engine, "CONNECT_TIMEOUT_S", 2.0)

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    with pytest.raises(TreadexError, match=f"scheduler: cannot reach tcp://127.0.0.1:{port}"):
        run_sweep(base, ["road.seed=1,2"], scheduler=f"tcp://127.0.0.1:{port}")


def test_a_design_travels_without_its_files_bytes_and_is_rebuilt_with_them():
    from core.sweep.run import design_from_light, light_design

    image = Path(__file__).parents[3] / "patterns" / "library" / "block-tiebar.png"
    data = image.read_bytes()
    design = Design(tread=TreadDesign.from_image("b.png", data, width=0.16, length=0.032, depth_map=True,
                                                 tire_size="205/55R16"))
    body, files = light_design(design)
    import json

    text = json.dumps(body)
    assert "base64" not in text and len(design.to_json(indent=None)) - len(text) > len(data)  # the bytes stay out
    assert files == {design.tread.image.sha256: data}
    assert design_from_light(body, files) == design

