"""The audio players without a browser: made on request, at one gain, the design's own signal, failures kept aloud."""

import numpy as np
import pytest

from core.design import Design
from core.sound import ListeningRequest, listen, read_wav
from dashboard.state import AppState
from dashboard.views.listening import RATE, compare_player, pitch_player, spectra_players

COARSE = {"tread.element_size": 4e-3, "road.kind": "smooth", "analysis.upper_frequency": 1500.0}


@pytest.fixture
def state():
    messages = []
    state = AppState(notify=messages.append, design=Design().replace(COARSE))
    state.messages = messages
    return state


def test_nothing_is_rendered_until_asked_and_then_the_wav_is_the_designs_signal(state):
    player = spectra_players(state).this
    assert player.audio["this design"].object is None and player.job is None  # not on building, nor on an edit
    state.edit({"operating.speed": 25.0})
    assert player.job is None
    player.param.update(source="trailing", seconds=1.0)
    assert player.render() is True  # no server: the job runs to its end here
    wav = read_wav(player.audio["this design"].object)
    expected = listen(state.design, ListeningRequest(source="trailing", seconds=1.0, rate=RATE)).samples
    assert wav.rate == RATE and wav.samples.size == expected.size
    assert np.max(np.abs(wav.signal - expected)) <= 0.5 * wav.gain / 32767 * (1 + 1e-9)
    assert abs(20 * np.log10(np.abs(wav.samples).max()) + 1) < 0.01
    assert "pitch tone" in player.status.object and not player.bar.visible and not player.button.disabled


def test_the_pass_by_player_draws_its_level_history(state):
    player = spectra_players(state).passing
    player.seconds = 3.0
    assert player.render() is True
    passing = player.result.passes[0]
    assert player.level.object is not None and "L_A,max" in player.status.object
    wav = read_wav(player.audio["pass-by"].object)
    assert wav.samples.size == passing.pressure.size and wav.values["gain_unit"] == "Pa/FS"


def test_before_and_after_and_a_and_b_share_one_gain(state):
    compare = compare_player(state)
    assert compare.render() is False and "Pin a baseline" in compare.status.object
    state.pin_baseline()
    state.edit({"operating.speed": 30.0})
    compare.seconds = 1.0
    assert compare.render() is True
    a, b = (read_wav(compare.audio[label].object) for label in ("A", "B"))
    assert a.gain == b.gain
    assert abs(20 * np.log10(max(np.abs(a.samples).max(), np.abs(b.samples).max())) + 1) < 0.01

    class View:  # what the Pitches tab gives its player: the state and the simulation before the sequence
        before = None

    view = View()
    view.state = state
    pitches = pitch_player(view)
    assert pitches.render() is False and "Apply an optimised sequence" in pitches.status.object


def test_a_belt_that_cannot_be_solved_is_a_notification_and_the_last_sound_stays(state):
    player = spectra_players(state).this
    player.param.update(source="velocity", seconds=0.5)
    assert player.render() is True
    kept = player.audio["this design"].object
    state.edit({"belt.width": 0.02})
    assert player.render() is True
    assert player.audio["this design"].object is kept
    assert any("needs the belt's response, which cannot be solved" in m for m in state.messages)
