"""The finite-strain Fig. 8 and Fig. 9-11 tables of docs/validation.md are the script's output.

docs/make_validation_tables.py makes them on the 0.04 in mesh; rerunning all 45 solves takes minutes, so
this reruns the tables' corners and their linear columns on the documented mesh and holds them to the
printed figures (two decimals: within 0.005 plus round-off).
"""

import math
import re
from pathlib import Path

import pytest

from core.mechanics.figure_tables import edge_ratio_table, markdown, rib_factor_table
from core.units import INCH

DOC = Path(__file__).resolve().parents[3] / "docs" / "validation.md"
MESH = 0.04 * INCH  # docs/make_validation_tables.py's DOCUMENTED_ELEMENT_IN
PRINTED = 0.0051


def _tables():
    """The Markdown tables of the doc's finite-strain section, as lists of dicts by header."""
    text = DOC.read_text(encoding="utf-8")
    section = text[text.index("### Finite strain and friction"):]
    section = section[:section.index("\n## ")]
    tables, rows = [], None
    for line in section.splitlines():
        if re.match(r"^\|(---\|)+$", line):
            continue
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if rows is None:
                header, rows = cells, []
            else:
                rows.append(dict(zip(header, cells)))
        elif rows is not None:
            tables.append(rows)
            rows = None
    if rows is not None:
        tables.append(rows)
    return tables


@pytest.fixture(scope="module")
def documented():
    tables = _tables()
    assert len(tables) >= 2
    return tables[0], tables[1]


@pytest.fixture(scope="module")
def recomputed():
    edge = edge_ratio_table(element_size=MESH, frictions=(math.inf, 0.0), compressions=(0.1,),
                            undertreads=(0.08 * INCH,))
    rib = rib_factor_table(element_size=MESH, frictions=(math.inf, 0.0), ratios=(0.5,))
    return edge, rib


def test_edge_ratio_table_is_the_script_output(documented, recomputed):
    edge, _ = recomputed
    row = next(r for r in documented[0] if float(r["undertread_in"]) == 0.08 and float(r["compression"]) == 0.1)
    for column in ("mu=inf", "mu=0", "linear grip", "linear slip"):
        assert float(row[column]) == pytest.approx(edge.loc[(0.08, 0.1), column], abs=PRINTED)


def test_rib_factor_table_is_the_script_output(documented, recomputed):
    _, rib = recomputed
    row = next(r for r in documented[1] if float(r["rib_ratio"]) == 0.5)
    for column in ("mu=inf", "mu=0", "linear grip", "linear slip"):
        assert float(row[column]) == pytest.approx(rib.loc[0.5, column], abs=PRINTED)


def test_markdown_prints_the_index_plainly(recomputed):
    text = markdown(recomputed[1])
    assert text.splitlines()[0] == "| rib_ratio | mu=inf | mu=0 | linear grip | linear slip |"
    assert text.splitlines()[2].startswith("| 0.5 | ")
