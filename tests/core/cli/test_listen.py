"""The ``treadex listen`` command: the WAV it writes (read back here), its JSON, --compare, --pass-by and bad input."""

import json
import math

import numpy as np
import pytest

from core.design import Design
from core.sound import read_wav

from .in_process import run

DESIGN = ["summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--road-kind", "smooth",
          "--fmax", "1500"]


def listen_json(*extra):
    status, out, err = run("listen", *DESIGN, *extra, "--json")
    assert status == 0, err
    return json.loads(out)


def test_the_wav_has_the_rate_length_and_peak_asked_for_and_the_json_says_so(tmp_path):
    out = listen_json("--out", str(tmp_path / "tread.wav"), "--seconds", "1.5", "--rate", "44100",
                      "--peak-dbfs", "-3")
    wav = read_wav(tmp_path / "tread.wav")
    assert wav.rate == 44100 == out["rate_hz"] and wav.samples.size == round(1.5 * 44100)
    assert out["seconds"] == pytest.approx(1.5) and out["source"] == "leading" and wav.bits == 16
    peak = 20 * np.log10(np.abs(wav.samples).max())
    assert abs(peak + 3) < 0.01 and out["peak_dbfs"] == pytest.approx(peak, abs=1e-9)
    assert wav.gain == pytest.approx(out["n_per_fs"], rel=1e-12) and wav.values["gain_unit"] == "N/FS"
    design = Design().replace({"tread.element_size": 4e-3, "road.kind": "smooth"})
    pitch_tone = 66 * design.operating.speed / 1.9851723978033904  # N·V/C of summer-4rib's band
    assert abs(out["pitch_tone_hz"] / pitch_tone - 1) < 0.002
    spectrum = np.abs(np.fft.rfft(wav.samples))
    frequency = np.fft.rfftfreq(wav.samples.size, 1 / wav.rate)
    near = np.abs(frequency - pitch_tone) < 20
    assert spectrum[near].max() > 10 * np.median(spectrum)  # the pitch tone is heard


def test_a_calibrated_gain_and_float_samples(tmp_path):
    first = listen_json("--out", str(tmp_path / "a.wav"), "--seconds", "0.5")
    gain = 4 * first["n_per_fs"]
    out = listen_json("--out", str(tmp_path / "b.wav"), "--seconds", "0.5", "--gain", repr(gain), "--float")
    wav = read_wav(tmp_path / "b.wav")
    assert wav.bits == 32 and out["format"] == "float32" and out["n_per_fs"] == pytest.approx(gain, rel=1e-12)
    assert abs(out["peak_dbfs"] - (first["peak_dbfs"] - 20 * math.log10(4))) < 0.01


def test_compare_writes_a_b_and_abab_at_one_gain(tmp_path):
    other = Design().replace({"tread.element_size": 4e-3, "road.kind": "smooth", "analysis.upper_frequency": 1500.0,
                              "operating.speed": 100 / 3.6})
    other.save(tmp_path / "b.treadex.json")
    out = listen_json("--out", str(tmp_path / "ab.wav"), "--seconds", "1", "--compare",
                      str(tmp_path / "b.treadex.json"))
    a, b, abab = (read_wav(tmp_path / name) for name in ("ab-A.wav", "ab-B.wav", "ab.wav"))
    assert a.gain == b.gain == abab.gain == pytest.approx(out["n_per_fs"])
    assert abs(max(np.abs(a.samples).max(), np.abs(b.samples).max()) - 10 ** (-1 / 20)) < 1e-4  # the loudest at -1
    assert out["pitch_tone_hz_b"] / out["pitch_tone_hz"] == pytest.approx(100 / 80, rel=1e-3)
    assert abs(max(out["peak_dbfs"], out["peak_dbfs_b"]) + 1) < 0.01
    assert abab.samples.size == 4 * 48000  # A, B, A, B: each part the whole 1 s sound (parts are at most 2 s)
    part = abab.samples.size // 4
    np.testing.assert_allclose(abab.samples[part // 2:part // 2 + 100], a.samples[part // 2:part // 2 + 100],
                               atol=1.5 / 32767)
    np.testing.assert_allclose(abab.samples[part + part // 2:part + part // 2 + 100],
                               b.samples[part // 2:part // 2 + 100], atol=1.5 / 32767)


def test_pass_by_reports_the_level_and_the_closest_approach(tmp_path):
    out = listen_json("--out", str(tmp_path / "pass.wav"), "--seconds", "3", "--source", "radiated", "--pass-by",
                      "--distance-m", "7.5")
    lateral = math.hypot(7.5, 1.2)
    assert out["closest_approach_s"] == pytest.approx(1.5 + lateral / 343.2, rel=1e-3)
    assert "gain_pa_per_fs" in out and math.isfinite(out["la_max_db"])
    wav = read_wav(tmp_path / "pass.wav")
    assert wav.samples.size > 3 * 48000  # the sound's delay to the microphone is added


@pytest.mark.parametrize("extra, message", [
    (["--seconds", "601"], "seconds: 601.0 s lies outside the audio budget"),
    (["--rate", "7999"], "rate: 7999 Hz is not a whole number of Hz in 8000-192000"),
    (["--rate", "200000"], "rate: 200000 Hz"),
    (["--pass-by"], "pass-by: the source must be a pressure at 1 m"),
    (["--source", "velocity", "--belt-width-mm", "20"], "source: 'velocity' needs the belt's response"),
    (["--speed-kmh", "0", "--source", "radiated", "--pass-by"], "--speed-kmh"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, extra, message):
    status, out, err = run("listen", *DESIGN, "--out", str(tmp_path / "x.wav"), *extra)
    assert status == 2 and out == ""
    assert message in err and err.count("\n") == 1
