"""Every numeric option of every command, given what a user can type wrong: exit 0 or 2 with one line, never a
traceback.

The matrix gives each option the values a probe tries first (NaN, ±inf, 0, −1,
1e±300, a word); the property test draws any float or short text for any option.
The commands run in this process (``core.cli.main``): a value that is accepted runs
the command on a coarse base (4 mm elements), so nothing here is slow.
"""

import argparse
import contextlib
import io

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from core.cli import build_parser, main
from patterns import data_path

BAD = ["nan", "inf", "-inf", "0", "-1", "1e300", "1e-300", "abc"]


def _tread_image(folder):
    import imageio.v3 as iio
    import numpy as np

    image = np.full((60, 200), 255, np.uint8)
    image[:, 50:60] = 0
    path = folder / "t.png"
    iio.imwrite(path, image)
    return path


#: The arguments each command needs besides the option tried ({image}: a small tread image).
BASES = {
    "design": ["summer-4rib", "--out", "d.treadex.json"],
    "roll": ["summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--json"],
    "tread": ["{image}", "--width-mm", "160"],
    "footprint": [],
    "road": [],
    "rib-factor": ["--ratio", "0.5"],
    "tread-frf": ["--steps", "32"],
    "tread-static": [],
    "wave-speed": [],
    "pressures": [str(data_path("paper_table1.csv")), "--load", "100", "--area", "0.01"],
    "pitch analyse": ["SMLLMS"],
    "pitch optimise": ["--counts", "S=3,M=4,L=3"],  # few enough to search exhaustively: no cluster starts
    "sweep": ["summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--vary", "road.seed=1",
              "--json"],  # one point: it runs in this process
    "response": ["summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--json"],
    "listen": ["summer-4rib", "--element-mm", "4", "--load-n", "4000", "--speed-kmh", "80", "--seconds", "0.2",
               "--out", "t.wav", "--json"],
}
#: ``report`` shares its design options with ``design`` and ``roll`` (and writes a 3 MB page when it runs).
SHARED = {"report": "roll"}
#: ``sweep`` and ``response`` add their own options to those of ``roll``, and ``listen`` to those of ``roll`` and
#: ``response`` (the belt's): only their own are tried.
EXTENDS = {"sweep": ("roll",), "response": ("roll",), "listen": ("roll", "response")}


def _commands(parser, prefix=""):
    """(command words, parser) of every command, nested ones (``pitch analyse``) included."""
    subparsers = next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)), None)
    if subparsers is None:
        yield prefix.strip(), parser
        return
    for name, child in subparsers.choices.items():
        yield from _commands(child, f"{prefix} {name}")


def numeric_options():
    """(command, option) for every option of every command that takes one number."""
    found = []
    parsers = dict(_commands(build_parser()))
    for command, parser in parsers.items():
        if command == "serve" or command in SHARED:
            continue
        inherited = {o for parent in EXTENDS.get(command, ()) for a in parsers[parent]._actions
                     for o in a.option_strings}
        for action in parser._actions:
            if action.option_strings and action.type is not None and action.nargs is None \
                    and getattr(action.type, "__name__", "") not in ("str", "lower") \
                    and action.option_strings[-1] not in inherited:
                found.append((command, action.option_strings[-1]))
    return found


OPTIONS = numeric_options()


def test_the_matrix_covers_every_command_and_enough_cases():
    commands = {command for command, _ in OPTIONS}
    assert commands == set(BASES)
    assert len(OPTIONS) * len(BAD) >= 1000


def run(argv):
    """(exit status, stderr lines) of ``treadex argv`` run in this process."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            status = main(argv)
        except SystemExit as stop:  # argparse's own refusals
            status = stop.code
    return status, [line for line in err.getvalue().splitlines() if line.strip()]


def check(command, option, value, folder):
    base = [str(_tread_image(folder)) if word == "{image}" else word for word in BASES[command]]
    status, lines = run([*command.split(), *base, option, value])
    assert status in (0, 2), (status, lines)
    errors = [line for line in lines if ": warning: " not in line]
    if status == 2:
        assert len(errors) == 1, lines
        assert errors[0].startswith((f"treadex {command}: error: ", f"treadex {command.split()[0]}: error: ",
                                     "treadex: error: ")), lines
    else:
        assert errors == [], lines
    assert not any("Traceback" in line for line in lines)


@pytest.mark.parametrize("value", BAD)
@pytest.mark.parametrize("command, option", OPTIONS, ids=[f"{c} {o}" for c, o in OPTIONS])
def test_a_bad_number_exits_0_or_2_with_one_line(command, option, value, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    check(command, option, value, tmp_path)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(where=st.sampled_from(OPTIONS),
       value=st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                       st.integers(min_value=-10**400, max_value=10**400).map(str),
                       st.text(alphabet="0123456789.eE+-xn ", max_size=8)))
def test_any_typed_value_exits_0_or_2_with_one_line(where, value, tmp_path_factory):
    folder = tmp_path_factory.mktemp("typed")
    with contextlib.chdir(folder):
        check(*where, value, folder)
