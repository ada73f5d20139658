"""The WAV reproduces the record's line spectrum; rate, length, peak and gain as asked; crossfades; bad input.

Every expected figure is computed here from the signals: the record's own rectangular
DFT, the WAV read back, and the belt's receptance summed over its modes.
"""

import math

import numpy as np
import pytest
import scipy.signal

from core.errors import TreadexError
from core.sound import ListeningRequest, listen, read_wav, shared_gain, write_wav
from core.sound.synthesis import record_design


def _record_lines(history, time_step, top):
    """One-sided amplitudes 2|X_k|/N of a rectangular DFT, and their frequencies, below ``top`` (no DC)."""
    spectrum = np.abs(np.fft.rfft(history)) * 2 / history.size
    frequency = np.fft.rfftfreq(history.size, time_step)
    keep = (frequency > 0) & (frequency < top)
    return frequency[keep], spectrum[keep]


def _flattop_spectrum(samples, rate):
    window = scipy.signal.get_window("flattop", samples.size)
    return np.fft.rfftfreq(samples.size, 1 / rate), np.abs(np.fft.rfft(samples * window)) * 2 / window.sum()


def _write_and_read(tmp_path, sound, request, float32=False, name="sound.wav"):
    gain = shared_gain([sound], request)
    path = write_wav(tmp_path / name, sound.samples / gain, sound.rate, float32=float32,
                     values={"gain": repr(gain), "gain_unit": f"{sound.unit}/FS"})
    return read_wav(path)


@pytest.fixture(scope="module")
def leading_wav(smooth_design, tmp_path_factory):
    request = ListeningRequest(source="leading", seconds=2.0, rate=48000, peak_dbfs=-1.0)
    sound = listen(smooth_design, request)
    return _write_and_read(tmp_path_factory.mktemp("wav"), sound, request), sound


def test_the_ten_strongest_lines_of_the_record_are_in_the_wav(smooth_design, smooth_record, leading_wav):
    wav, _ = leading_wav
    history = smooth_record.result.zone_force["leading"]
    frequency, amplitude = _record_lines(history, smooth_record.kinematics.time_step,
                                         smooth_design.analysis.upper_frequency)
    strongest = np.argsort(amplitude)[::-1][:10]
    heard_frequency, heard = _flattop_spectrum(wav.samples, wav.rate)
    resolution = heard_frequency[1]
    found = []
    for k in strongest:
        near = np.nonzero(np.abs(heard_frequency - frequency[k]) <= 6 * resolution)[0]
        best = near[np.argmax(heard[near])]
        assert abs(heard_frequency[best] - frequency[k]) <= resolution  # within one bin
        found.append((heard_frequency[best], heard[best]))
    record_db = 20 * np.log10(amplitude[strongest] / amplitude[strongest[0]])
    heard_db = 20 * np.log10(np.array([a for _, a in found]) / found[0][1])
    np.testing.assert_allclose(heard_db, record_db, atol=0.5)
    pattern, operating = smooth_record.pattern, smooth_design.operating
    pitch_tone = pattern.pitch_count * operating.speed / pattern.circumferential_length  # N·V/C
    assert min(abs(f / pitch_tone - 1) for f, _ in found) < 0.002


def test_rate_length_and_peak_are_as_asked(smooth_design, leading_wav, tmp_path):
    wav, _ = leading_wav
    assert wav.rate == 48000 and wav.samples.size == 96000 and wav.bits == 16
    assert abs(20 * np.log10(np.max(np.abs(wav.samples))) - (-1.0)) < 0.01  # 16-bit steps: < 0.001 dB here
    request = ListeningRequest(seconds=1.25, rate=44100, peak_dbfs=-6.0)
    sound = listen(smooth_design, request)
    floating = _write_and_read(tmp_path, sound, request, float32=True)
    assert floating.rate == 44100 and floating.samples.size == 55125 and floating.bits == 32
    assert abs(20 * np.log10(np.max(np.abs(floating.samples))) + 6.0) < 1e-5


def test_a_calibrated_gain_is_in_the_file_and_gives_the_signal_back(smooth_design, leading_wav, tmp_path):
    _, sound = leading_wav
    request = ListeningRequest(seconds=2.0, gain=2 * sound.peak)
    wav = _write_and_read(tmp_path, listen(smooth_design, request), request)
    assert wav.gain == pytest.approx(2 * sound.peak, rel=1e-15)
    assert wav.values["gain_unit"] == "N/FS"
    assert np.max(np.abs(wav.signal - sound.samples)) <= 0.5 * wav.gain / 32767 * (1 + 1e-9)
    assert abs(20 * np.log10(np.max(np.abs(wav.samples))) + 20 * math.log10(2)) < 0.01
    with pytest.raises(TreadexError, match="^gain: .* clips the leading sound"):
        shared_gain([sound], ListeningRequest(gain=0.5 * sound.peak))


def _lines_over_whole_periods(signal, period):
    """The complex lines of a periodic signal over whole periods: c_k = 2·X[k·q]/(q·M) at the k-th revolution order."""
    q = signal.size // period
    spectrum = np.fft.rfft(signal[: q * period]) * 2 / (q * period)
    return spectrum[::q]


def test_leading_to_velocity_is_the_belt_receptance_at_the_lines(smooth_design, smooth_record, tmp_path):
    from core.response.forcing import rolled_modal_forces
    from core.response.receptance import modal_receptance
    from core.response.response import patch_points

    rate, seconds = 48000, 1.0
    leading = _write_and_read(tmp_path, listen(smooth_design, ListeningRequest(source="leading", seconds=seconds,
                                                                               rate=rate)),
                              ListeningRequest(), float32=True, name="leading.wav")
    velocity = _write_and_read(tmp_path, listen(smooth_design, ListeningRequest(source="velocity", seconds=seconds,
                                                                                rate=rate)),
                               ListeningRequest(), float32=True, name="velocity.wav")
    operating, pattern = smooth_design.operating, smooth_record.pattern
    period = round(pattern.circumferential_length / operating.speed * rate)  # one revolution in samples
    heard_force = _lines_over_whole_periods(leading.signal, period)
    heard_velocity = _lines_over_whole_periods(velocity.signal, period)
    # the oracle: the record's modal forces, each mode's receptance and shape at the point, summed
    response = smooth_record.response
    modes, result = response.modes, smooth_record.result
    steps = result.kinematics.steps
    forces = np.fft.rfft(rolled_modal_forces(result, modes), axis=0) * 2 / steps
    top = min(smooth_design.belt.upper_frequency, smooth_design.analysis.upper_frequency)
    frequency = np.fft.rfftfreq(steps, result.kinematics.time_step)
    record_force = np.fft.rfft(result.zone_force["leading"]) * 2 / steps
    orders = [k for k in np.argsort(np.abs(record_force[1:]))[::-1] + 1 if frequency[k] < top][:10]
    assert len(orders) == 10
    shape = modes.shapes(*patch_points(result)["centre"])[0]
    for k in orders:
        receptance = modal_receptance(modes, frequency[k])[0]
        expected = 2j * np.pi * frequency[k] * np.sum(receptance * forces[k] * shape) / record_force[k]
        ratio = heard_velocity[k] / heard_force[k]
        assert abs(20 * np.log10(abs(ratio) / abs(expected))) < 0.5


def test_a_weighting_weights_each_line_by_iec_61672(smooth_design):
    from core.spectra import a_weighting

    plain = listen(smooth_design, ListeningRequest(seconds=0.5))
    weighted = listen(smooth_design, ListeningRequest(seconds=0.5, a_weighting=True))
    period = plain.period_samples
    a, b = _lines_over_whole_periods(plain.samples, period), _lines_over_whole_periods(weighted.samples, period)
    k = np.nonzero(np.abs(a) > 1e-6 * np.abs(a).max())[0]
    k = k[k > 0]
    frequency = k * plain.rate / period
    np.testing.assert_allclose(20 * np.log10(np.abs(b[k]) / np.abs(a[k])), a_weighting(frequency), atol=1e-6)


def test_a_band_limit_keeps_only_the_lines_below_it(smooth_design):
    sound = listen(smooth_design, ListeningRequest(seconds=0.5, band=800.0))
    lines = _lines_over_whole_periods(sound.samples, sound.period_samples)
    frequency = np.arange(lines.size) * sound.rate / sound.period_samples
    assert np.abs(lines[frequency > 800.0]).max() < 1e-9 * np.abs(lines).max()
    assert np.abs(lines[(frequency > 600) & (frequency <= 800.0)]).max() > 1e-3 * np.abs(lines).max()


def test_a_smooth_road_repeats_each_revolution_sample_for_sample(smooth_design):
    sound = listen(smooth_design, ListeningRequest(seconds=0.5, roads=4))
    m = sound.period_samples
    np.testing.assert_array_equal(sound.samples[m:2 * m], sound.samples[:m])


def test_roads_of_their_own_seed_take_turns_through_raised_cosine_crossfades(random_design):
    rate, fade = 48000, 0.01
    turns = listen(random_design, ListeningRequest(seconds=0.4, rate=rate, roads=2, crossfade=fade))
    first = listen(record_design(random_design, 0), ListeningRequest(seconds=0.4, rate=rate, roads=1))
    second = listen(record_design(random_design, 1), ListeningRequest(seconds=0.4, rate=rate, roads=1))
    assert not np.allclose(first.samples, second.samples)  # another seed, another road
    m, half = turns.period_samples, int(fade * rate) // 2
    np.testing.assert_allclose(turns.samples[half:m - half], first.samples[half:m - half], rtol=0, atol=1e-12)
    np.testing.assert_allclose(turns.samples[m + half:2 * m - half], second.samples[m + half:2 * m - half],
                               rtol=0, atol=1e-12)
    across = slice(m - half, m + half)
    difference = second.samples[across] - first.samples[across]
    usable = np.abs(difference) > 0.05 * np.abs(difference).max()
    weight = (turns.samples[across] - first.samples[across])[usable] / difference[usable]
    assert np.all((weight > -1e-9) & (weight < 1 + 1e-9)) and np.all(np.diff(weight) > -1e-9)
    assert weight[0] < 0.05 and weight[-1] > 0.95
    expected = 0.5 * (1 - np.cos(np.pi * (np.arange(2 * half)[usable] + 0.5) / (2 * half)))
    np.testing.assert_allclose(weight, expected, atol=1e-9)


def test_the_total_force_is_silent_and_refuses_a_peak(smooth_design):
    sound = listen(smooth_design, ListeningRequest(source="total", seconds=0.2))
    assert sound.peak < 1e-9 * smooth_design.operating.load
    with pytest.raises(TreadexError, match="^source: the total signal is silent"):
        shared_gain([sound], ListeningRequest(source="total"))


@pytest.mark.parametrize("changes, message", [
    ({"seconds": 600.5}, "^seconds: 600.5 s lies outside the audio budget"),
    ({"rate": 7999}, "^rate: 7999 Hz is not a whole number of Hz in 8000-192000"),
    ({"rate": 192001}, "^rate: 192001 Hz"),
    ({"source": "spindle"}, "^source: 'spindle' is not one of"),
    ({"peak_dbfs": -1.0, "gain": 1.0}, "^peak_dbfs: give a peak in dBFS or a calibrated gain, not both"),
    ({"gain": 0.0}, "^gain: must be > 0"),
])
def test_a_bad_request_is_one_line(changes, message):
    with pytest.raises(TreadexError, match=message) as caught:
        ListeningRequest(**changes)
    assert "\n" not in str(caught.value)


def test_a_source_that_needs_an_unsolvable_belt_is_one_line(smooth_design):
    narrow = smooth_design.replace({"belt.width": 0.02})  # narrower than the loaded patch
    with pytest.raises(TreadexError, match="^source: 'velocity' needs the belt's response, which cannot be solved "
                                           r"\(belt.width: 20 mm is narrower") as caught:
        listen(narrow, ListeningRequest(source="velocity", seconds=0.1))
    assert "\n" not in str(caught.value)


def test_a_record_of_part_of_a_revolution_is_refused(smooth_design):
    import warnings

    from core import simulate
    from core.sound import record_lines

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        partial = simulate(smooth_design.replace({"operating.revolutions": 1.5}), warn=False)
    with pytest.raises(TreadexError, match="^operating: a record to synthesise must be whole revolutions, got 1.5"):
        record_lines(partial, "leading")


def test_render_files_writes_each_design_at_one_gain(smooth_design):
    from core.sound import PassBySettings, render_files

    faster = smooth_design.replace({"operating.speed": 30.0})
    request = ListeningRequest(seconds=0.5, rate=8000)
    rendered = render_files([smooth_design, faster], request, ["A", "B"])
    a, b = (read_wav(data) for data in rendered.files)
    assert a.gain == b.gain == rendered.gain and a.fields["INAM"] == "A" and b.fields["INAM"] == "B"
    peaks = [np.abs(w.samples).max() for w in (a, b)]
    assert abs(20 * np.log10(max(peaks)) + 1) < 0.01 and min(peaks) < max(peaks)
    np.testing.assert_allclose(b.signal, rendered.sounds[1].samples, atol=0.5 * rendered.gain / 32767 * (1 + 1e-9))
    with pytest.raises(TreadexError, match="^pass-by: the source must be a pressure at 1 m"):
        render_files([smooth_design], request, passing=PassBySettings())
