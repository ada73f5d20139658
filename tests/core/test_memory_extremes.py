"""Every size-like input driven to its extreme is refused at once, before it is allocated.

Each case runs ``treadex`` in a fresh child process and asserts that it is refused
within :data:`WALL_LIMIT` seconds, with exit status 2, one line on stderr and a peak
resident memory (the child's own ``ru_maxrss``, from :func:`os.wait4`) of at most the
memory budget plus :data:`RSS_ALLOWANCE`. An extreme outside its field's plausible range
may be refused by that range (once the design declares it) or by the budget; an extreme
inside every plausible range but too large in total must be refused by the budget itself.
"""

import io
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest

from core.budget import BUDGET_VARIABLE, DEFAULT_BUDGET
from core.tread.pattern import NPZ_FORMAT

#: Seconds within which a refusal must come (a bound on a hung allocation, not a benchmark).
WALL_LIMIT = 5.0
#: Resident memory allowed above the budget [bytes]: the interpreter, numpy, scipy and scikit-image.
RSS_ALLOWANCE = 300 * 2**20
#: Address space the child may map at most [bytes]: a safety net so that a regression fails the
#: test with a MemoryError instead of filling the machine (virtual, so far above the resident bound).
ADDRESS_SPACE = 8 * 2**30

#: A refusal by the memory budget (either wording of core.budget).
BUDGET = r"\(budget [\d.]+ [kMGT]?B, TREADEX_MEMORY_MB\)|budget \(TREADEX_MEMORY_MB\)"
#: A refusal by a declared range, or by the budget.
RANGE_OR_BUDGET = BUDGET + r"|must lie|must be"
#: A refusal of any kind (the extreme breaks another rule first, e.g. an element larger than the image).
ANY = r"."

RUN = ["--load-n", "4000", "--speed-kmh", "80"]

CASES = [
    # the tread: its element grid, the band around the circumference and the pixel size
    pytest.param(["tread", "summer-4rib", "--element-mm", "0.001"], RANGE_OR_BUDGET, id="tread-element-1um"),
    pytest.param(["tread", "summer-4rib", "--element-mm", "0.01"], RANGE_OR_BUDGET, id="tread-element-10um"),
    pytest.param(["tread", "summer-4rib", "--element-mm", "0.05"], BUDGET, id="tread-element-50um-budget"),
    pytest.param(["tread", "summer-4rib", "--circumference-mm", "15000", "--element-mm", "0.1"], BUDGET,
                 id="tread-15m-band-budget"),
    pytest.param(["tread", "summer-4rib", "--circumference-mm", "300000"], RANGE_OR_BUDGET, id="tread-300m-band"),
    pytest.param(["tread", "summer-4rib", "--px-per-mm", "999"], ANY, id="tread-px-per-mm-huge"),
    pytest.param(["tread", "slick", "--px-per-mm", "0.021"], ANY, id="tread-px-per-mm-tiny"),
    pytest.param(["tread", "summer-4rib", "--width-mm", "1e7"], RANGE_OR_BUDGET, id="tread-width-10km"),
    pytest.param(["roll", "--tread", "{saved}", *RUN], BUDGET, id="tread-saved-npz-bomb"),
    # the footprint and the road
    pytest.param(["footprint", "--element-mm", "1e-4"], RANGE_OR_BUDGET, id="footprint-element-0.1um"),
    pytest.param(["footprint", "--length-mm", "7000", "--width-mm", "7000"], RANGE_OR_BUDGET, id="footprint-7m"),
    pytest.param(["road", "--length-m", "1e6", "--width-mm", "200"], RANGE_OR_BUDGET, id="road-1000km"),
    pytest.param(["road", "--length-m", "10", "--element-mm", "0.001"], RANGE_OR_BUDGET, id="road-element-1um"),
    pytest.param(["road", "--kind", "file", "--file", "{profile}", "--file-dx-mm", "100000"], RANGE_OR_BUDGET,
                 id="road-file-spacing-100m"),
    # the run, its contact model and the belt
    pytest.param(["roll", "summer-4rib", *RUN, "--revolutions", "1000"], BUDGET, id="roll-1000-revolutions"),
    pytest.param(["roll", "summer-4rib", *RUN, "--element-mm", "0.01"], RANGE_OR_BUDGET, id="roll-element-10um"),
    pytest.param(["roll", "summer-4rib", *RUN, "--contact", "halfspace", "--contact-element-mm", "0.0001"],
                 RANGE_OR_BUDGET, id="roll-contact-element-0.1um"),
    pytest.param(["response", "summer-4rib", *RUN, "--belt", "plate", "--belt-mode-cutoff", "100000"], BUDGET,
                 id="response-modes-to-100kHz"),
    # the FE tread mechanics
    pytest.param(["tread-static", "--element-size-mm", "0.0001"], RANGE_OR_BUDGET, id="fe-element-0.1um"),
    pytest.param(["tread-frf", "--steps", "100000000"], RANGE_OR_BUDGET, id="fe-1e8-steps"),
]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Input files the cases name: a 1000-sample road profile, and a saved pattern of 1 kB that claims 10¹⁰ elements."""
    folder = tmp_path_factory.mktemp("extremes")
    profile = folder / "profile.csv"
    np.savetxt(profile, np.random.default_rng(0).normal(0.0, 1e-3, (1000, 1)) * 1e3, delimiter=",")
    return {"profile": str(profile), "saved": str(saved_pattern_claiming(folder / "bomb.npz", (100_000, 100_000)))}


def saved_pattern_claiming(path, shape):
    """A ``.npz`` whose T and IT headers declare ``shape`` and which holds no data (what a zip bomb unpacks to)."""
    import zipfile

    with zipfile.ZipFile(path, "w") as archive:
        for name, descr in (("T", "<f8"), ("IT", "|i1")):
            header = io.BytesIO()
            np.lib.format.write_array_header_1_0(header, {"descr": descr, "fortran_order": False, "shape": shape})
            archive.writestr(f"{name}.npy", header.getvalue())
        meta = io.BytesIO()
        np.save(meta, np.array(json.dumps({"format": NPZ_FORMAT, "dx": 1e-3, "dy": 1e-3})))
        archive.writestr("meta.npy", meta.getvalue())
    return path


def refuse(args, budget_mb=None):
    """Run ``treadex args`` in a fresh child: its exit status, wall time [s], peak resident memory [bytes], stderr."""
    environment = {k: v for k, v in os.environ.items() if k != BUDGET_VARIABLE}
    if budget_mb is not None:
        environment[BUDGET_VARIABLE] = str(budget_mb)

    def limit_address_space():
        resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE, ADDRESS_SPACE))

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        child = subprocess.Popen([sys.executable, "-m", "core", *args], stdout=out, stderr=err, env=environment,
                                 preexec_fn=limit_address_space)
        try:
            _, status, usage = os.wait4(child.pid, 0)
        finally:
            child.returncode = child.returncode if child.returncode is not None else -1
        wall = time.perf_counter() - start
        err.seek(0)
        return os.waitstatus_to_exitcode(status), wall, usage.ru_maxrss * 1024, err.read().decode()


def assert_refused_at_once(args, expected, budget=DEFAULT_BUDGET, budget_mb=None):
    code, wall, peak, stderr = refuse(args, budget_mb)
    lines = stderr.strip().splitlines()
    assert code == 2, f"exit {code}: {stderr[-2000:]}"
    assert len(lines) == 1, stderr[-2000:]
    assert lines[0].startswith(f"treadex {args[0]}: error: "), lines[0]
    assert "too large to compute with" not in lines[0] and "Unable to allocate" not in lines[0], (
        f"refused only when numpy ran out of memory: {lines[0]}")
    assert re.search(expected, lines[0]), lines[0]
    assert peak <= budget + RSS_ALLOWANCE, f"peak {peak / 2**20:.0f} MiB: {lines[0]}"
    assert wall < WALL_LIMIT, f"{wall:.1f} s: {lines[0]}"
    return lines[0]


@pytest.mark.parametrize("args, expected", CASES)
def test_an_extreme_is_refused_at_once_within_the_memory_budget(files, args, expected):
    assert_refused_at_once([a.format(**files) for a in args], expected)


def test_the_headline_case_names_the_element_its_grid_and_the_budget():
    line = assert_refused_at_once(["tread", "summer-4rib", "--element-mm", "0.001"], RANGE_OR_BUDGET)
    if "budget" in line:  # until the design declares the element's plausible range
        assert re.fullmatch(r"treadex tread: error: element_size: 1e-06 m would need a [\d,]+ × 160,000 element grid "
                            r"over the 1985.\d+ × 160 mm band \(≈ [\d.]+ TB\), above the 2.1 GB budget "
                            r"\(TREADEX_MEMORY_MB\); use a larger element", line), line


def test_a_lowered_budget_refuses_the_default_tread_by_the_budget_itself():
    # 1985 x 160 elements of 1 mm need about 19 MB; under a 10 MiB budget the grid is refused, not the input
    budget_mb = 10
    line = assert_refused_at_once(["tread", "summer-4rib"], BUDGET, budget_mb=budget_mb)
    assert "element grid" in line and "10 MB budget" in line
