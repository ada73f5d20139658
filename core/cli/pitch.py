"""``treadex pitch analyse|optimise``: a pitch sequence's order and modulation spectra, and a better one found."""

import argparse
import math
import re
import sys
import warnings

from ..errors import TreadexError
from ._common import add_json_option, bounded_float, bounded_int, emit_json

EPILOG_ANALYSE = """examples:
  treadex pitch analyse SMLLMS --ratios S=0.8,M=1,L=1.2
  treadex pitch analyse --project design.treadex.json --orders 40:120 --json

c_h = |(1/N) sum_j exp(-2 pi i h s_j / C)| is the order-h coefficient of a unit impulse at
every pitch start s_j; the tonal peak is its maximum over orders ceil(N/2)..4N (--orders).
The modulation spectrum is that of the accumulated arc-length deviation, in pitches
(docs/pitch.md).
"""

EPILOG_OPTIMISE = """examples:
  treadex pitch optimise --counts S=16,M=32,L=16 --max-run 4 --forbid SL --restarts 4 --json
  treadex pitch optimise --project design.treadex.json --max-run 4 --out better.treadex.json

The same --seed gives the same sequence (unless --time-limit stops the search). Counts that
allow at most 2,500,000 sequences (N <= 16 or so) are searched exhaustively: the global optimum.
"""


def _letters_and_numbers(text, name, kind):
    """``S=16,M=32`` -> {"S": 16, "M": 32}; ``kind`` converts each value."""
    out = {}
    for part in filter(None, (p.strip() for p in str(text).split(","))):
        match = re.fullmatch(r"([A-Za-z])\s*=\s*(\S+)", part)
        if match is None:
            raise argparse.ArgumentTypeError(f"expected letters and {name} like S=16,M=32, got {text!r}")
        letter = match[1].upper()
        if letter in out:
            raise argparse.ArgumentTypeError(f"{letter} is given twice in {text!r}")
        out[letter] = kind(match[2], letter, text)
    if not out:
        raise argparse.ArgumentTypeError(f"expected letters and {name} like S=16,M=32, got {text!r}")
    return out


def _count(value, letter, text):
    if not re.fullmatch(r"\d+", value):
        raise argparse.ArgumentTypeError(f"the count of {letter} must be a whole number >= 0, got {value!r}")
    return int(value)


def _ratio(value, letter, text):
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the ratio of {letter} must be a number, got {value!r}") from None
    if not math.isfinite(number) or not 0.1 <= number <= 10:
        raise argparse.ArgumentTypeError(f"the ratio of {letter} must lie in [0.1, 10], got {value}")
    return number


def counts_type(text):
    """argparse type of ``--counts S=16,M=32,L=16``."""
    return _letters_and_numbers(text, "counts", _count)


def ratios_type(text):
    """argparse type of ``--ratios S=0.8,M=1,L=1.2``."""
    return _letters_and_numbers(text, "ratios", _ratio)


def orders_type(text):
    """argparse type of ``--orders LO:HI``."""
    match = re.fullmatch(r"\s*(\d+)\s*:\s*(\d+)\s*", str(text))
    if match is None:
        raise argparse.ArgumentTypeError(f"expected LO:HI, two whole orders, got {text!r}")
    return int(match[1]), int(match[2])


def _pair(text):
    letters = str(text).strip().upper()
    if not re.fullmatch(r"[A-Z]{2}", letters):
        raise argparse.ArgumentTypeError(f"expected two pitch letters like SL, got {text!r}")
    return letters


def register(subparsers):
    parser = subparsers.add_parser(
        "pitch", help="analyse a pitch sequence, or find a better one under the mould's rules",
        description="Order spectrum, tonal peak and modulation of a pitch sequence (analyse), or the sequence "
        "with the lowest tonal peak under counts, run and neighbour rules (optimise).")
    actions = parser.add_subparsers(dest="pitch_command", required=True, metavar="ACTION")
    analyse = actions.add_parser("analyse", help="order and modulation spectra of one sequence",
                                 epilog=EPILOG_ANALYSE, formatter_class=argparse.RawDescriptionHelpFormatter)
    analyse.add_argument("sequence", nargs="?", metavar="SEQ", help="pitch letters, e.g. SMLLMS")
    analyse.add_argument("--project", metavar="FILE.treadex.json", help="analyse the sequence of this design")
    analyse.add_argument("--ratios", type=ratios_type, help="length ratio per letter (default S=0.8,M=1,L=1.2)")
    analyse.add_argument("--orders", type=orders_type, help="orders of the tonal peak, LO:HI (default N/2:4N)")
    add_json_option(analyse)
    analyse.set_defaults(run=run_analyse)

    optimise = actions.add_parser("optimise", help="the sequence with the lowest tonal peak under the rules",
                                  epilog=EPILOG_OPTIMISE, formatter_class=argparse.RawDescriptionHelpFormatter)
    optimise.add_argument("--counts", type=counts_type, help="pitches per size, e.g. S=16,M=32,L=16")
    optimise.add_argument("--project", metavar="FILE.treadex.json",
                          help="the design whose sequence is improved (its counts and ratios unless given)")
    optimise.add_argument("--out", metavar="FILE.treadex.json",
                          help="with --project: write the design with the new sequence, and roll both")
    optimise.add_argument("--ratios", type=ratios_type, help="length ratio per letter (default S=0.8,M=1,L=1.2)")
    optimise.add_argument("--max-run", type=bounded_int(1, 10_000), help="longest run of equal pitches")
    optimise.add_argument("--min-run", type=bounded_int(1, 10_000), default=1, help="shortest run (default 1)")
    optimise.add_argument("--forbid", type=_pair, action="append", default=[], metavar="AB",
                          help="sizes that may not be neighbours, e.g. SL (repeatable)")
    optimise.add_argument("--orders", type=orders_type, help="orders of the tonal peak, LO:HI (default N/2:4N)")
    optimise.add_argument("--modulation-weight", type=bounded_float(0, 1000), default=0.0,
                          help="weight of the modulation peak in the objective (default 0)")
    optimise.add_argument("--seed", type=bounded_int(0, 2**31 - 1), default=1, help="seed (default 1)")
    optimise.add_argument("--restarts", type=bounded_int(1, 1000), default=4, help="independent searches (default 4)")
    optimise.add_argument("--iterations", type=bounded_int(1, 10_000_000), default=3000,
                          help="tabu iterations per restart (default 3000)")
    optimise.add_argument("--time-limit", type=bounded_float(0.1, 86_400, " s"),
                          help="wall time per restart [s] (the result then depends on the machine)")
    engine = optimise.add_mutually_exclusive_group()
    engine.add_argument("--workers", type=bounded_int(1, 256), help="processes of the local Dask cluster "
                        "(default one per core; 1: in this process)")
    engine.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786")
    add_json_option(optimise)
    optimise.set_defaults(run=run_optimise)


def _design(path):
    from ..design import Design

    return Design.load(path)


def run_analyse(args):
    from ..tread.pitch_design import analyse

    if (args.sequence is None) == (args.project is None):
        raise TreadexError("pitch analyse: give a sequence SEQ or --project FILE, not both")
    if args.project is not None:
        from ..pitch import design_sequence, rules_of

        design = _design(args.project)
        sequence, ratios = design_sequence(design), args.ratios or rules_of(design).ratios
    else:
        sequence, ratios = args.sequence, args.ratios
    result = analyse(sequence, ratios, args.orders)
    summary = result.summary()
    if args.json:
        emit_json(summary)
        return 0
    out = sys.stdout
    out.write(f"sequence         {result.sequence}\n")
    out.write(f"n_pitches        {result.n_pitches}   counts {_words(result.counts)}   "
              f"ratios {_words(result.ratios)}\n")
    out.write(f"tonal peak       {result.tonal_peak:.4f} at order {result.tonal_peak_order} "
              f"(orders {result.orders[0]}..{result.orders[1]}; a constant pitch gives 1 at order N)\n")
    if result.modulation.size:
        out.write(f"modulation peak  {result.modulation_peak:.4f} pitches at order {result.modulation_peak_order}\n")
    out.write(f"runs             longest {result.max_run}, shortest {result.min_run}\n")
    out.write(f"neighbours       {_words(result.neighbours)}\n")
    top = sorted(range(result.amplitudes.size), key=lambda i: -result.amplitudes[i])[:5]
    largest = ", ".join(f"{result.orders[0] + i}: {result.amplitudes[i]:.3f}" for i in top)
    out.write("largest orders   " + largest + "\n")
    return 0


def _words(mapping):
    return ",".join(f"{k}={v:g}" for k, v in mapping.items())


def run_optimise(args):
    from ..tread.pitch_constraints import PitchRules
    from ..tread.pitch_search import optimise

    design = None
    if args.project is not None:
        from ..pitch import rules_of

        design = _design(args.project)
        own = rules_of(design)
        counts, ratios = args.counts or own.counts, args.ratios or own.ratios
    elif args.counts is None:
        raise TreadexError("pitch optimise: give --counts (e.g. S=16,M=32,L=16) or --project FILE")
    else:
        counts, ratios = args.counts, args.ratios
    if args.out is not None and design is None:
        raise TreadexError("pitch optimise: --out writes the design of --project; give --project FILE")
    rules = PitchRules(counts=counts, ratios=ratios, max_run=args.max_run, min_run=args.min_run,
                       forbid=tuple(args.forbid))
    result = optimise(rules, orders=args.orders, modulation_weight=args.modulation_weight, seed=args.seed,
                      restarts=args.restarts, iterations=args.iterations, time_limit=args.time_limit,
                      workers=args.workers, scheduler=args.scheduler)
    summary = {**result.summary(), "rules": rules.describe()}
    if args.out is not None:
        from ..pitch import apply_sequence
        from ..simulation import compare_sequences

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the runs' notes, printed below
            comparison = compare_sequences(design, result.sequence, args.orders)
        path = apply_sequence(design, result.sequence).save(args.out)
        summary |= {"out": str(path), "compared": comparison.summary()}
        for note in comparison.notes:
            print(f"treadex pitch: warning: {note}", file=sys.stderr)
    if args.json:
        emit_json(summary)
        return 0
    out = sys.stdout
    how = "every sequence tried (the global optimum)" if result.exact else \
        f"tabu search, best of {result.restarts} restarts"
    out.write(f"sequence         {result.sequence}\n")
    out.write(f"rules            {rules.describe()}\n")
    out.write(f"tonal peak       {result.tonal_peak:.4f}   modulation peak {result.modulation_peak:.4f}   "
              f"objective {result.objective:.4f}\n")
    out.write(f"search           {how}: {result.evaluations:,} sequences evaluated in {result.wall_s:.1f} s\n")
    if args.out is not None:
        for name, figures in summary["compared"].items():
            rolled = "no line in those orders" if figures["rolled_peak_n"] is None else \
                (f"strongest line {figures['rolled_peak_n']:.3g} N at order {figures['rolled_peak_order']:.0f} "
                 f"({figures['rolled_peak_hz']:.1f} Hz)")
            out.write(f"{name:<7}          tonal peak {figures['tonal_peak']:.4f}; rolled leading-zone force: "
                      f"{rolled}\n")
        out.write(f"wrote {summary['out']}\n")
    return 0
