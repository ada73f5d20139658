"""The manual runs as written: every example in README.md and docs/*.md, and every relative link.

Examples of a page run in the page's order in one scratch folder per page (a later
example may read what an earlier one wrote). The folder sees the repository's
``patterns/`` and holds ``design.treadex.json``, the app's opening design (``Design()``)
as its *Save project* button writes it.

* ``$ treadex …`` lines (a trailing ``\\`` continues a line) run as the command line
  does, in a subprocess. The lines shown under a command, up to a blank line or the
  end of its code block, are its output: each one that does not start with ``...``
  must be a line of what the command printed (stdout or stderr): the same words, and
  the same numbers to a relative :data:`RTOL` (the CLI prints 4 to 6 significant
  digits, and the last may move with the CPU and the BLAS). A round-off figure is
  printed and shown as its bound (``equilibrium error < 1e-12``). A command whose
  first shown line starts with ``treadex …: error:`` is an example of bad input: it
  must exit with status 2 and print that one line. ``$ treadex serve`` lines are not
  run (they start a server; the browser tests cover it).
* A ```` ```python ```` block runs as a script; one whose first line starts with
  ``>>>`` is a doctest, so the values it shows are checked (ELLIPSIS and
  NORMALIZE_WHITESPACE). The blocks of a page share one namespace, as a reader's
  session would (a later block may use what an earlier one made). TreadexWarnings (a
  run's notes to the engineer) are allowed; any other warning fails the block.
* Every relative link (``[text](path)``, ``![alt](path)``, ``[ref]: path``) names an
  existing file, and a ``#anchor`` names a heading of the page it points to.
"""

import contextlib
import doctest
import io
import math
import os
import re
import shlex
import subprocess
import sys
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
ERROR = re.compile(r"treadex [\w-]+: error:")
FENCE = re.compile(r"^(```+|~~~+)\s*([\w+-]*)")
#: Relative tolerance of a number shown under a command against the one printed.
RTOL = 1e-3
#: A number standing alone (not part of a word like ``band_1``, ``summer-4rib`` or a version ``0.1.0``).
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")


@dataclass
class Example:
    page: Path
    line: int  #: 1-based line of the example in its page
    kind: str  #: "command", "python" or "doctest"
    text: str
    shown: list = field(default_factory=list)  #: output lines shown under a command

    @property
    def status(self):
        return 2 if self.shown and ERROR.match(self.shown[0]) else 0

    @property
    def name(self):
        first = self.text.strip().splitlines()[0] if self.text.strip() else ""
        return f"{self.page.relative_to(ROOT)}:{self.line}:{first[:70]}"


def examples_of(path):
    """The runnable examples of a page, in page order."""
    lines = path.read_text(encoding="utf-8").splitlines()
    found = []
    fence, language, block, block_start = None, "", [], 0
    i = 0
    while i < len(lines):
        line = lines[i]
        opening = FENCE.match(line)
        if fence is None and opening:
            fence, language, block, block_start = opening.group(1), opening.group(2).lower(), [], i + 2
            i += 1
            continue
        if fence is not None and line.strip().startswith(fence) and line.strip().strip(fence[0]) == "":
            if language == "python":
                text = "\n".join(block) + "\n"
                first = next((b for b in block if b.strip()), "")
                kind = "doctest" if first.lstrip().startswith(">>>") else "python"
                found.append(Example(path, block_start, kind, text))
            fence = None
            i += 1
            continue
        if fence is not None and language == "python":
            block.append(line)
            i += 1
            continue
        if line.startswith("$ treadex "):
            start = i + 1
            command = line[2:]
            while command.rstrip().endswith("\\") and i + 1 < len(lines):
                i += 1
                command = command.rstrip()[:-1] + " " + lines[i].strip()
            shown = []
            j = i + 1
            while j < len(lines) and lines[j].strip() and not lines[j].startswith("$ ") and not FENCE.match(lines[j]):
                shown.append(lines[j].rstrip())
                j += 1
            if shlex.split(command, comments=True)[1:2] != ["serve"]:
                found.append(Example(path, start, "command", command, shown))
            i = j
            continue
        i += 1
    return found


EXAMPLES = [example for page in PAGES for example in examples_of(page)]


class Workspace:
    """One scratch folder per page; its examples run once each, in page order."""

    def __init__(self, folder, examples):
        self.folder, self.examples, self.outcomes = folder, examples, {}
        self.namespace = {"__name__": "__main__"}  # the page's Python blocks share it

    def outcome(self, example):
        index = self.examples.index(example)
        for earlier in self.examples[: index + 1]:  # a single selected example still finds what earlier ones wrote
            if id(earlier) not in self.outcomes:
                self.outcomes[id(earlier)] = run(earlier, self.folder, self.namespace)
        return self.outcomes[id(example)]


class Outcome(NamedTuple):
    status: int  #: exit status (0 for a block that ran and showed what it shows)
    stdout: list  #: lines printed (a block's failure report)
    stderr: list = ()


def run(example, folder, namespace):
    """The :class:`Outcome` of one example."""
    if example.kind == "command":
        args = shlex.split(example.text, comments=True)
        done = subprocess.run([sys.executable, "-m", "core", *args[1:]], cwd=folder, capture_output=True, text=True,
                              timeout=600, env=os.environ | {"PYTHONPATH": str(ROOT)})
        return Outcome(done.returncode, done.stdout.splitlines(), done.stderr.splitlines())
    return Outcome(*run_python(example, folder, namespace))


def run_python(example, folder, namespace):
    """(status, lines) of a Python block run in ``folder`` with the page's ``namespace``."""
    from core.errors import TreadexWarning

    output = io.StringIO()
    before = Path.cwd()
    os.chdir(folder)
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(output):
            warnings.simplefilter("error")
            warnings.simplefilter("default", TreadexWarning)  # a run's notes (quasi-static limit, Nyquist, ...)
            if example.kind == "python":
                try:
                    exec(compile(example.text, example.name, "exec"), namespace)
                except Exception:  # reported by this block's test; the page's later examples still run
                    return 1, (output.getvalue() + traceback.format_exc()).splitlines()
                return 0, output.getvalue().splitlines()
            test = doctest.DocTestParser().get_doctest(example.text, namespace, example.name, str(example.page),
                                                       example.line - 1)
            runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
            report = io.StringIO()
            runner.run(test, out=report.write, clear_globs=False)
            namespace.update(test.globs)  # a DocTest works on a copy of the namespace
            return (1 if runner.failures else 0), report.getvalue().splitlines()
    finally:
        os.chdir(before)


@pytest.fixture(scope="module")
def workspaces(tmp_path_factory):
    from core.design import Design

    made = {}

    def of(page):
        if page not in made:
            folder = tmp_path_factory.mktemp(page.stem)
            os.symlink(ROOT / "patterns", folder / "patterns")
            Design().save(folder / "design.treadex.json")
            made[page] = Workspace(folder, [e for e in EXAMPLES if e.page == page])
        return made[page]

    return of


def same_line(shown, printed):
    """Whether a printed line is the one shown: the same words, the same numbers to a relative :data:`RTOL`."""
    words, numbers = NUMBER.split(shown.rstrip()), [float(n) for n in NUMBER.findall(shown)]
    got_words, got_numbers = NUMBER.split(printed.rstrip()), [float(n) for n in NUMBER.findall(printed)]
    return words == got_words and all(math.isclose(a, b, rel_tol=RTOL) for a, b in zip(numbers, got_numbers))


def unprinted(example, outcome):
    """The lines shown under a command that it did not print (``...`` lines stand for anything)."""
    printed = [line.rstrip() for line in [*outcome.stdout, *outcome.stderr]]
    return [line for line in example.shown
            if not line.lstrip().startswith("...") and not any(same_line(line, p) for p in printed)]


@pytest.mark.parametrize("example", [e for e in EXAMPLES if e.kind == "command"], ids=lambda e: e.name)
def test_command_runs_and_prints_what_the_page_shows(example, workspaces):
    outcome = workspaces(example.page).outcome(example)
    assert outcome.status == example.status, "\n".join(outcome.stderr)
    missing = unprinted(example, outcome)
    assert not missing, f"shown but not printed: {missing}\nprinted:\n" + "\n".join([*outcome.stdout, *outcome.stderr])
    if example.status == 2:
        assert len(outcome.stderr) == 1 and same_line(example.shown[0], outcome.stderr[0]), \
            f"bad input gives exactly one line on stderr, the one shown: {outcome.stderr}"


@pytest.mark.parametrize("example", [e for e in EXAMPLES if e.kind != "command"], ids=lambda e: e.name)
def test_python_block_runs(example, workspaces):
    status, lines, _ = workspaces(example.page).outcome(example)
    assert status == 0, "\n".join(lines)


def test_the_parser_reads_commands_outputs_and_blocks(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("\n".join([
        "```console", "$ treadex tread slick \\", "      --element-mm 2", "pattern        slick  (library:slick)",
        "...",
        "$ treadex tread nosuch", "treadex tread: error: SOURCE: 'nosuch' ...", "$ treadex serve --no-show", "```",
        "```python", ">>> 1 + 1", "2", "```", "", "```python", "x = [1](2)", "```", "",
        "    S_W[U](k) in indented code", "", "See [the tread](tread.md#rib-factor-laws), not `[code](x.md)`.",
    ]), encoding="utf-8")
    found = examples_of(page)
    assert [(e.kind, e.line, e.status) for e in found] == [("command", 2, 0), ("command", 6, 2), ("doctest", 11, 0),
                                                          ("python", 16, 0)]
    assert found[0].text == "treadex tread slick  --element-mm 2"
    assert found[0].shown == ["pattern        slick  (library:slick)", "..."]
    assert unprinted(found[0], Outcome(0, ["pattern        slick  (library:slick)"])) == []
    assert unprinted(found[0], Outcome(0, ["pattern        slick  (somewhere else)"])) == found[0].shown[:1]
    assert list(links(page)) == [(21, "tread.md#rib-factor-laws")]  # none inside code


def test_shown_numbers_are_compared_to_a_tolerance_and_words_exactly():
    shown = "summer-4rib: 993 steps of 89.96 µs, line 402.988 Hz (6.118 N), band_1 mean 822.2 N"
    assert same_line(shown, shown)
    assert same_line(shown, "summer-4rib: 993 steps of 89.96 µs, line 402.988 Hz (6.119 N), band_1 mean 822.3 N")
    assert not same_line(shown, "summer-4rib: 993 steps of 89.96 µs, line 402.988 Hz (6.2 N), band_1 mean 822.2 N")
    assert not same_line(shown, "summer-4rib: 993 steps of 89.96 µs, line 402.988 Hz (6.118 N), band_2 mean 822.2 N")
    assert not same_line(shown, "summer-5rib: 993 steps of 89.96 µs, line 402.988 Hz (6.118 N), band_1 mean 822.2 N")
    assert not same_line(shown, shown + " more")
    assert NUMBER.findall(shown) == ["993", "89.96", "402.988", "6.118", "822.2"]
    bound = "total force 4000 N at every step (max equilibrium error < 1e-12)"
    assert same_line(bound, bound)
    assert not same_line(bound, "total force 4000 N at every step (max equilibrium error 5.68e-16)")  # no digits
    assert NUMBER.findall("treadex 0.1.0, rib_1, 4k, 1e-12, -3.5") == ["1e-12", "-3.5"]


#: A relative error or difference at round-off (1e-13 and below) written as digits, not as its bound.
ROUND_OFF_DIGITS = re.compile(
    r"(?:error|difference|residual|agree)[^\n]{0,40}?(?<![<\w.])\d(?:\.\d+)?e-(?:1[3-9]|[2-9]\d)")


def test_the_pages_show_no_round_off_digits():
    found = [f"{page.relative_to(ROOT)}:{number}: {line.strip()}"
             for page in PAGES for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1)
             if ROUND_OFF_DIGITS.search(line)]
    assert found == []
    assert ROUND_OFF_DIGITS.search("(max equilibrium error 3.41e-16)")  # the check finds what it looks for
    assert not ROUND_OFF_DIGITS.search("(max equilibrium error < 1e-12), agree to a relative 1e-9")


def test_every_subcommand_has_an_example():
    from core.cli import build_parser

    parser = build_parser()
    commands = next(a for a in parser._actions if a.dest == "command").choices
    shown = {shlex.split(e.text, comments=True)[1] for e in EXAMPLES if e.kind == "command"}
    assert set(commands) - {"serve"} <= shown, sorted(set(commands) - {"serve"} - shown)


def test_the_manual_has_examples_of_every_kind():
    kinds = {e.kind for e in EXAMPLES}
    assert kinds == {"command", "python", "doctest"}
    assert any(e.status == 2 for e in EXAMPLES)  # bad input is documented too


# --------------------------------------------------------------------------- links
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+[\"'][^)]*[\"'])?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")


def outside_code(text):
    """(line number, line) of the lines outside code blocks (fenced, or indented by 4 after a blank line)."""
    fence, indented, blank = None, False, True
    for number, line in enumerate(text.splitlines(), start=1):
        opening = FENCE.match(line)
        if fence is None and opening:
            fence = opening.group(1)
        elif fence is not None:
            if line.strip().startswith(fence) and line.strip().strip(fence[0]) == "":
                fence = None
        elif line.startswith(("    ", "\t")) and (blank or indented):
            indented = True
        elif line.strip():
            indented = False
            yield number, line
        blank = not line.strip()


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces → hyphens."""
    text = re.sub(r"<[^>]+>", "", heading).replace("`", "").strip().lower()
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link in a heading keeps its text
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    """The anchors of a page's headings (repeats get -1, -2, ... as on GitHub)."""
    seen, found = {}, set()
    for _, line in outside_code(path.read_text(encoding="utf-8")):
        heading = re.match(r"^\s{0,3}#{1,6}\s+(.*?)\s*#*\s*$", line)
        if heading:
            base = slug(heading.group(1))
            count = seen.get(base, 0)
            seen[base] = count + 1
            found.add(base if count == 0 else f"{base}-{count}")
    return found


def links(path):
    """(line number, target) of every link of a page outside code."""
    for number, line in outside_code(path.read_text(encoding="utf-8")):
        line = re.sub(r"(`+).+?\1", "", line)  # a link in a code span is not a link
        for match in LINK.finditer(line):
            yield number, match.group(1)
        reference = REFERENCE.match(line)
        if reference:
            yield number, reference.group(1)


LINKS = [(page, number, target) for page in PAGES for number, target in links(page) if not SCHEME.match(target)]


def test_the_manual_has_links():
    assert any(page.parent == ROOT / "docs" for page, _, _ in LINKS)


@pytest.mark.parametrize("doc, number, target", LINKS, ids=[f"{p.relative_to(ROOT)}:{n}:{t}" for p, n, t in LINKS])
def test_relative_link_points_to_an_existing_file(doc, number, target):
    path, _, anchor = target.partition("#")
    resolved = (doc.parent / path).resolve() if path else doc
    where = f"{doc.relative_to(ROOT)}:{number}"
    assert resolved.exists(), f"{where}: {target} does not exist"
    if anchor and resolved.suffix == ".md":
        assert anchor in anchors(resolved), f"{where}: no heading #{anchor} in {path or doc.name}"


def test_slugs_follow_github():
    assert slug("Eq. 4-8: P = G·T·P_avg + R·IT") == "eq-4-8-p--gtp_avg--rit"
    assert slug("The rolling tire (treadex roll)") == "the-rolling-tire-treadex-roll"
    assert slug("Validation against the paper") == "validation-against-the-paper"


# --------------------------------------------------------------------------- figures
def test_the_spectrum_figure_draws_the_run_and_its_markers():
    import importlib.util

    import numpy as np
    from bokeh.models import Span

    from core.design import Design

    spec = importlib.util.spec_from_file_location("make_figures", ROOT / "docs" / "make_figures.py")
    figures = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(figures)
    simulation = figures.spectrum_simulation(Design().replace("tread.element_size", 2e-3))
    plot = figures.spectrum_figure(simulation)
    run = simulation.run
    spans = sorted(item.location for item in plot.center if isinstance(item, Span))
    pitch = run.pitch_frequency * np.arange(1, 6)  # 5 harmonics below 5 kHz, the limit, no Nyquist (5.6 kHz)
    np.testing.assert_allclose(spans, np.sort([*pitch, run.tread_natural_frequency]))
    (line,) = plot.renderers
    spectrum = run.spectrum("leading")
    np.testing.assert_array_equal(line.data_source.data["x"], spectrum.frequency[1:])
    assert plot.title.text.startswith("summer-4rib, 4 kN, 80 km/h, random road MPD 0.8 mm")
    assert not any("quasi-static" in note for note in simulation.notes)  # Design()'s band is not set: no warning


def _figures_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_figures", ROOT / "docs" / "make_figures.py")
    figures = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(figures)
    return figures


def test_the_campbell_figure_draws_the_sweep_and_its_order_lines():
    import numpy as np
    from bokeh.models import GlyphRenderer, Image, Line

    from core.design import Design
    from core.sweep import campbell

    figures = _figures_module()
    sweep = figures.campbell_sweep(Design().replace("tread.element_size", 2e-3), speeds="40:120:3")
    plot = figures.campbell_figure(sweep, harmonics=2)
    glyphs = [r for r in plot.renderers if isinstance(r, GlyphRenderer)]
    (image,) = [r for r in glyphs if isinstance(r.glyph, Image)]
    diagram = campbell(sweep, harmonics=2)
    np.testing.assert_array_equal(image.data_source.data["image"][0], diagram.level.T)  # rows: frequencies
    lines = [r.data_source.data["y"] for r in glyphs if isinstance(r.glyph, Line)]
    np.testing.assert_allclose(lines, [diagram.orders[1], diagram.orders[2]])
    assert image.glyph.dw == 120 - 40 + 40 and image.glyph.dh == sweep.frequency.values[-1]


def test_the_comparison_figure_draws_both_spectra_and_the_band_changes():
    import numpy as np
    from bokeh.models import VBar

    from core.sweep import compare

    figures = _figures_module()
    a, b = (d.replace("tread.element_size", 2e-3) for d in figures.comparison_designs())
    assert b.tread.pattern == "block-tiebar" and a.tread.pattern == "summer-4rib"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        compared = compare(a, b)
    top, bottom = figures.comparison_figure(compared).children
    spectra = [r.data_source.data["y"] for r in top.renderers]
    np.testing.assert_array_equal(spectra[1], compared.amplitude.sel(design="B", zone="leading").values[1:])
    (bars,) = [r for r in bottom.renderers if isinstance(r.glyph, VBar)]
    difference = compared.band_difference.sel(zone="leading").values
    np.testing.assert_array_equal(bars.data_source.data["top"], difference[np.isfinite(difference)])
