"""The tread stage's steps give the library patterns the T and IT that the code before issue 24 gave.

``data/library_before_issue24.npz`` holds T, IT, the element size and the threshold of every library
pattern at 2 mm elements, written once by the pipeline as it was at commit 9de7312, before it became
named steps (decode → segment → grid). IT is compared exactly; T, an area average in float32, within
the float32 round-off of one averaging (:data:`core.tread.grid.ROUND_OFF`), so that the comparison
holds on any CPU while any change of the steps (a pixel more or less of contact moves T by ~1e-3) fails.

photo-summer's entries were rewritten once, in issue 30, when ``ridge`` began to ask that a groove pixel be dark
for its neighbourhood too (Sauvola's level), not only for the whole image: its IT stayed the same, and T moved by
at most 0.06 in 379 of its 79,440 elements (mean error against the summer-4rib truth 0.07800 → 0.07794).
"""

from pathlib import Path

import numpy as np
import pytest

from core.tread.grid import ROUND_OFF
from core.tread.library import analyse_pattern, list_patterns

BEFORE = Path(__file__).parent / "data" / "library_before_issue24.npz"


@pytest.fixture(scope="module")
def before():
    with np.load(BEFORE) as stored:
        return {key: stored[key] for key in stored.files}


def test_the_fixture_holds_every_library_pattern(before):
    assert {key.split("/")[0] for key in before} == set(list_patterns())


@pytest.mark.parametrize("name", list_patterns())
def test_a_library_pattern_is_as_before(before, name):
    result = analyse_pattern(name, element_size=2e-3)
    pattern = result.pattern
    assert pattern.T.shape == before[f"{name}/T"].shape
    np.testing.assert_array_equal(pattern.IT, before[f"{name}/IT"])
    np.testing.assert_allclose(pattern.T, before[f"{name}/T"], rtol=0, atol=ROUND_OFF)
    np.testing.assert_allclose((pattern.dx, pattern.dy), before[f"{name}/element_size"], rtol=1e-12)
    assert result.threshold == pytest.approx(float(before[f"{name}/threshold"]), abs=1e-9)
