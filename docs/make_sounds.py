"""Render the manual's two example sounds (docs/sound.md), each a 16-bit mono WAV under 1 MB.

    .venv/bin/python docs/make_sounds.py

``sound-leading.wav``: the app's opening design (``Design()``: summer-4rib at 1 mm, 4 kN,
80 km/h, a random road) as its leading-edge zone force, 5 s at 44.1 kHz, four road seeds
taking turns, peak at -1 dBFS. ``sound-passby.wav``: the same design's radiated-power
proxy at 1 m moved past the ISO 362-1 microphone (7.5 m, 1.2 m), 6 s of driving. Both go
through the one path, :func:`core.sound.listen`, as ``treadex listen`` does.
"""

import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from core import Design  # noqa: E402
from core.sound import ListeningRequest, listen, pass_by, shared_gain, write_wav  # noqa: E402

RATE = 44100


def main():
    warnings.simplefilter("ignore")  # the design's notes are the manual's other pages' business
    design = Design()
    request = ListeningRequest(source="leading", seconds=5.0, rate=RATE)
    sound = listen(design, request)
    gain = shared_gain([sound], request)
    write_wav(ROOT / "docs" / "sound-leading.wav", sound.samples / gain, RATE, title="summer-4rib, leading zone force",
              values={"gain": repr(gain), "gain_unit": "N/FS", "source": "leading", "design_key": design.key})
    request = ListeningRequest(source="radiated", seconds=6.0, rate=RATE)
    passing = pass_by(listen(design, request).samples, RATE, design.operating.speed)
    peak = float(abs(passing.pressure).max())
    gain = peak / 10 ** (-1 / 20)
    write_wav(ROOT / "docs" / "sound-passby.wav", passing.pressure / gain, RATE, title="summer-4rib, pass-by",
              values={"gain": repr(gain), "gain_unit": "Pa/FS", "source": "radiated", "pass_by": "yes",
                      "la_max_db": f"{passing.la_max:.1f}", "design_key": design.key})
    for name in ("sound-leading.wav", "sound-passby.wav"):
        size = (ROOT / "docs" / name).stat().st_size
        print(f"docs/{name}: {size / 1e6:.2f} MB")
    print(f"pass-by L_A,max {passing.la_max:.1f} dB at {passing.closest_approach:.3f} s")


if __name__ == "__main__":
    main()
