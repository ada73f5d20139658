"""``treadex pitch analyse|optimise``: the figures the issue names, the rules kept, a design improved and written."""

import json

import pytest

from core.design import Design
from core.tread.pitch_design import analyse

from .in_process import run


def test_analyse_prints_the_named_figures():
    status, out, _ = run("pitch", "analyse", "SMLLMS", "--ratios", "S=0.8,M=1,L=1.2", "--json")
    assert status == 0
    figures = json.loads(out)
    for key in ("n_pitches", "counts", "tonal_peak", "tonal_peak_order", "modulation_peak", "max_run", "orders",
                "amplitudes"):
        assert key in figures
    expected = analyse("SMLLMS")
    assert figures["tonal_peak"] == pytest.approx(expected.tonal_peak) and figures["orders"][0] == 3
    assert len(figures["amplitudes"]) == len(figures["orders"]) == 22


def test_analyse_reads_the_sequence_of_a_project(tmp_path):
    from core.design import TreadDesign

    path = Design().replace("tread", TreadDesign(pattern="variable-pitch")).save(tmp_path / "v.treadex.json")
    status, out, _ = run("pitch", "analyse", "--project", path, "--orders", "40:80", "--json")
    figures = json.loads(out)
    assert status == 0 and figures["n_pitches"] == 66 and figures["orders"] == list(range(40, 81))


def test_optimise_keeps_the_rules_and_gives_the_same_sequence_for_a_seed():
    argv = ("pitch", "optimise", "--counts", "S=16,M=32,L=16", "--max-run", "4", "--forbid", "SL", "--restarts", "1",
            "--iterations", "40", "--workers", "1", "--seed", "4", "--json")
    status, out, _ = run(*argv)
    assert status == 0
    figures = json.loads(out)
    for key in ("sequence", "tonal_peak", "modulation_peak", "objective", "evaluations", "wall_s"):
        assert key in figures
    sequence = figures["sequence"]
    result = analyse(sequence)
    assert result.counts == {"S": 16, "M": 32, "L": 16} and result.max_run <= 4
    assert "SL" not in result.neighbours and "LS" not in result.neighbours
    assert figures["tonal_peak"] == pytest.approx(result.tonal_peak)
    assert json.loads(run(*argv)[1])["sequence"] == sequence


def test_optimise_improves_a_project_and_writes_it(tmp_path):
    from core.design import TreadDesign

    base = Design().replace({"tread": TreadDesign(pattern="variable-pitch", element_size=4e-3), "road.kind": "smooth"})
    path = base.save(tmp_path / "v.treadex.json")
    status, out, err = run("pitch", "optimise", "--project", path, "--max-run", "4", "--restarts", "1",
                           "--iterations", "60", "--workers", "1", "--out", tmp_path / "better.treadex.json", "--json")
    assert status == 0, err
    figures = json.loads(out)
    written = Design.load(tmp_path / "better.treadex.json")
    assert written.tread.pitch_sequence == figures["sequence"] != base.tread.resolved().pitch_sequence
    assert written.replace("tread.pitch_sequence", base.tread.resolved().pitch_sequence).key == base.replace(
        "tread.pitch_sequence", base.tread.resolved().pitch_sequence).key  # nothing else changed
    compared = figures["compared"]
    assert compared["after"]["tonal_peak"] < compared["before"]["tonal_peak"]
    assert compared["after"]["rolled_peak_n"] < compared["before"]["rolled_peak_n"]


@pytest.mark.parametrize("argv, message", [
    (["optimise", "--counts", "S=20,M=2,L=2", "--max-run", "2", "--forbid", "SL"],
     "need at least 10 pitches between the runs that may neighbour S (M), but there are 2"),
    (["optimise"], "give --counts"),
    (["optimise", "--counts", "S=3,M=3", "--out", "x.json"], "--out writes the design of --project"),
    (["optimise", "--counts", "S=3,S=2"], "S is given twice"),
    (["optimise", "--counts", "S=3,M=3", "--forbid", "SLX"], "two pitch letters"),
    (["analyse"], "give a sequence SEQ or --project"),
    (["analyse", "SMQ"], "unknown pitch letter"),
    (["analyse", "SML", "--ratios", "S=0"], "[0.1, 10]"),
])
def test_bad_input_exits_2_with_one_line(argv, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    status, out, err = run("pitch", *argv)
    lines = [line for line in err.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and message in lines[0], err
