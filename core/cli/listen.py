"""``treadex listen``: hear the tread, the excitation of a design as a WAV file (and a pass-by, an A/B comparison)."""

import argparse
import math
import sys
import warnings
from pathlib import Path

from ..errors import TreadexError
from ._common import DesignHelpFormatter, add_json_option, bounded_float, emit_json, positive
from ._design_args import add_belt_options, add_design_options, belt_from_args, design_from_args, load_project

EPILOG = """examples:
  treadex listen summer-4rib --load-n 4000 --speed-kmh 80 --out tread.wav
  treadex listen --project design.treadex.json --out tread.wav --seconds 10 --a-weighting --json
  treadex listen --project design.treadex.json --source radiated --pass-by --out passby.wav --json
  treadex listen --project a.treadex.json --compare b.treadex.json --out ab.wav --peak-dbfs -3

Each record is one revolution of the design at its speed (the run length options do
not apply), on the road of its seed; with a seeded road (random, aggregate) --roads
revolutions of seeds seed, seed+1, … take turns, joined by raised-cosine crossfades.
The sound holds the record's lines up to the lower of the audio Nyquist and the
design's upper frequency (the response's for velocity and radiated), exactly.

The level is a peak in dBFS (default -1) or a calibrated gain (the source's unit per
full scale: Pa, N or m/s), written in the file's LIST/INFO comment (gain=…). With
--compare, --out is the A/B/A/B sequence and A and B are written beside it (-A.wav,
-B.wav), all three at one gain. --pass-by moves the radiated pressure at 1 m past a
microphone (ISO 362-1: 7.5 m from the lane, 1.2 m high): a free-field point source.
"""


def register(subparsers):
    parser = subparsers.add_parser(
        "listen",
        help="hear the tread: a zone force, the belt's velocity or the radiated pressure as a WAV file",
        description="Render a design's excitation as sound: the line spectrum of a revolution, synthesised exactly "
        "at an audio rate, optionally A-weighted, moved past a microphone, or compared with another design.",
        epilog=EPILOG,
        formatter_class=DesignHelpFormatter,
        conflict_handler="resolve",  # --distance-m is the microphone's here, not a run length
    )
    add_design_options(parser)
    add_belt_options(parser.add_argument_group("belt (for --source velocity and radiated, as in `treadex response`)"))
    sound = parser.add_argument_group("sound")
    sound.add_argument("--out", required=True, metavar="tread.wav", help="the WAV file to write")
    sound.add_argument("--seconds", type=positive, default=5.0, help="length of the sound [s] (default 5, at most 600)")
    sound.add_argument("--source", dest="sound_source", default="leading",
                       choices=("leading", "trailing", "total", "velocity", "radiated"),
                       help="leading, trailing or total zone force (N; the total is constant: silent), the belt's "
                       "radial velocity at --point (m/s), or the radiated-power proxy's pressure at 1 m (Pa) "
                       "(default leading)")
    sound.add_argument("--point", choices=("leading", "centre", "trailing"), default="centre",
                       help="the velocity's output point (default centre)")
    sound.add_argument("--rate", type=_number, default=48000, help="sampling rate [Hz] (default 48000; 8000-192000)")
    sound.add_argument("--a-weighting", action="store_true", help="A-weight every line (IEC 61672-1)")
    sound.add_argument("--band-hz", type=positive, default=None, help="keep only the lines up to this frequency [Hz]")
    sound.add_argument("--roads", type=_number, default=4,
                       help="revolutions of their own road seed taking turns (default 4; 1 with an unseeded road)")
    level = sound.add_mutually_exclusive_group()
    level.add_argument("--peak-dbfs", type=bounded_float(-120.0, 0.0, " dBFS"), default=None,
                       help="normalise the peak to this level (default -1 dBFS)")
    level.add_argument("--gain", type=positive, default=None, metavar="PA_PER_FS",
                       help="a calibrated gain instead: the source's unit per full scale (Pa, N or m/s)")
    sound.add_argument("--float", action="store_true", help="32-bit float samples (default 16-bit PCM)")
    sound.add_argument("--compare", metavar="B.treadex.json",
                       help="another design: write A, B and an A/B/A/B sequence at one gain")
    passing = parser.add_argument_group("pass-by (ISO 362-1 geometry; needs --source radiated)")
    passing.add_argument("--pass-by", action="store_true",
                         help="move the sound past a microphone at the design's speed")
    passing.add_argument("--distance-m", dest="microphone_distance", type=positive, default=7.5,
                         help="with --pass-by: the microphone's distance from the lane's centre line [m] (default 7.5)")
    passing.add_argument("--height-m", type=float, default=1.2, help="the microphone's height [m] (default 1.2)")
    passing.add_argument("--reflection", type=bounded_float(-1.0, 1.0), default=None,
                         help="the road's reflection factor of an image source (default: none, free field)")
    add_json_option(parser.add_argument_group("output"))
    parser.set_defaults(run=run, distance_m=None)


def _number(text):
    """argparse type: a number, a whole one as an int (so that a message shows 7000, not 7000.0)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    return int(value) if value.is_integer() else value


def _request(args):
    from ..sound import ListeningRequest

    return ListeningRequest(source=args.sound_source, seconds=args.seconds, rate=args.rate,
                            a_weighting=args.a_weighting, band=args.band_hz, peak_dbfs=args.peak_dbfs,
                            gain=args.gain, roads=args.roads, point=args.point)


def _beside(out, tag):
    return out.with_name(f"{out.stem}-{tag}{out.suffix}")


def run(args):
    from ..sound import PassBySettings, ab_sequence, gain_key, read_wav, render_files, wav_bytes

    out = Path(args.out)
    if out.suffix.lower() != ".wav":
        raise TreadexError(f"out: {args.out!r} is not a .wav file")
    request = _request(args)
    design = belt_from_args(args, design_from_args(args))
    designs = [design] if args.compare is None else [design, belt_from_args(args, load_project(args.compare,
                                                                                               "--compare"))]
    passing = (PassBySettings(args.microphone_distance, args.height_m, args.reflection) if args.pass_by else None)
    titles = [f"treadex: {request.source}"] if args.compare is None else ["A", "B"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a listener hears the design's notes in `treadex roll`
        rendered = render_files(designs, request, titles, passing, args.float)
    sounds, passes, gain = rendered.sounds, rendered.passes or None, rendered.gain
    first = sounds[0]
    if args.compare is None:
        files = {"sound": out}
        out.write_bytes(rendered.files[0])
    else:
        files = {"a": _beside(out, "A"), "b": _beside(out, "B"), "abab": out}
        a, b = (x / gain for x in rendered.signals)
        contents = [*rendered.files, wav_bytes(ab_sequence(a, b, request.rate), request.rate, args.float, "A/B/A/B",
                                               rendered.gain_values | {"source": request.source})]
        for path, data in zip(files.values(), contents):
            path.write_bytes(data)
    written = read_wav(next(iter(files.values()))).samples  # the peak of the file as written (16-bit steps)
    peak = float(abs(written).max()) if written.size else 0.0
    report = {
        "out": {name: str(path) for name, path in files.items()},
        "rate_hz": request.rate,
        "seconds": written.size / request.rate,
        "source": first.source,
        gain_key(first.unit): gain,
        "pitch_tone_hz": first.pitch_tone,
        "peak_dbfs": 20 * math.log10(peak) if peak > 0 else None,
        "a_weighting": request.a_weighting,
        "speed_m_s": first.speed,
        "format": "float32" if args.float else "pcm16",
    }
    if args.compare is not None:
        b = read_wav(files["b"]).samples
        report["pitch_tone_hz_b"] = sounds[1].pitch_tone
        report["peak_dbfs_b"] = 20 * math.log10(float(abs(b).max())) if b.size and abs(b).max() > 0 else None
    if passes is not None:
        report["la_max_db"] = passes[0].la_max
        report["closest_approach_s"] = passes[0].closest_approach
        if args.compare is not None:
            report["la_max_db_b"] = passes[1].la_max
    if args.json:
        emit_json(report)
        return 0
    unit = first.unit
    level = "silent" if report["peak_dbfs"] is None else f"peak {report['peak_dbfs']:.2f} dBFS"
    sys.stdout.write(f"wrote {', '.join(str(p) for p in files.values())}: {report['seconds']:.4g} s at "
                     f"{request.rate} Hz ({report['format']}), {first.source} ({unit}), {level}, {gain:.4g} {unit} "
                     f"per full scale; pitch tone {first.pitch_tone:.6g} Hz\n")
    if passes is not None:
        sys.stdout.write(f"pass-by at {design.operating.speed * 3.6:.4g} km/h, {args.microphone_distance:g} m: "
                         f"L_A,max {passes[0].la_max:.1f} dB at {passes[0].closest_approach:.3f} s\n")
    return 0

