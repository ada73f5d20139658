"""The shipped FE rib-factor table (issue 7 point 3) and its use as the "fe" law."""

import dataclasses
import json

import numpy as np
import pytest

from core.errors import TreadexError
from core.mechanics.fe_static import rib_analysis
from core.mechanics.rib_table import TABLE_PATH, compute_rib_factor_grid, rib_factor_table_dict
from core.mechanics.section import TreadSection
from core.tread.rib_factor import FE_TABLE_PATH, TableRibFactorLaw, rib_factor_law
from core.units import INCH


@pytest.fixture(scope="module")
def table():
    return json.loads(TABLE_PATH.read_text(encoding="utf-8"))


def test_table_has_the_agreed_layout(table):
    assert TABLE_PATH == FE_TABLE_PATH
    assert set(table) == {"law", "ratios", "spacings_m", "factors", "provenance"}
    assert table["law"] == "fe"
    factors = np.array(table["factors"])
    assert factors.shape == (len(table["ratios"]), len(table["spacings_m"]))
    provenance = table["provenance"]
    for key in ("geometry", "compound", "mesh_size_m", "treadex_version", "generated_by", "date"):
        assert key in provenance
    assert provenance["treadex_version"] == "0.1.0"


def test_table_follows_the_paper_trends(table):
    factors = np.array(table["factors"])
    assert np.all(np.diff(factors, axis=0) > 0)  # rises with the rib ratio
    assert np.all(np.diff(factors[1:-1], axis=1) < 0)  # falls with the spacing


def test_table_entry_is_reproducible(table):
    provenance = table["provenance"]
    section = TreadSection(
        tread_height=provenance["geometry"]["tread_height_m"],
        block_width=provenance["geometry"]["block_width_m"],
        undertread_depth=provenance["geometry"]["undertread_depth_m"],
        modulus=provenance["compound"]["modulus_pa"],
        poisson_ratio=provenance["compound"]["poisson_ratio"],
        density=provenance["compound"]["density_kg_m3"],
        rib_ratio=table["ratios"][2],
        groove_spacing=table["spacings_m"][1],
    )
    fresh = rib_analysis(section, provenance["mesh_size_m"]).rib_factor
    assert table["factors"][2][1] == pytest.approx(fresh, abs=1e-4)


def test_fe_law_reads_the_shipped_table(table):
    law = rib_factor_law("fe")
    assert isinstance(law, TableRibFactorLaw)
    assert float(law.factor(table["ratios"][2], table["spacings_m"][1])) == pytest.approx(
        table["factors"][2][1]
    )
    assert law.is_monotone()
    # paper rule at 0.2 in: 0.6 below r = 0.5 and 0.95 from it; the linear FE gives less
    assert float(law.factor(0.25, 0.2 * INCH)) < 0.6
    assert float(law.factor(0.75, 0.2 * INCH)) < 0.95


def test_small_grid_round_trips_through_the_law(tmp_path):
    grid = compute_rib_factor_grid(ratios=[0.5], spacings_m=[0.2 * INCH], element_size=0.03 * INCH)
    table = rib_factor_table_dict(grid, generated_by="test", date="2026-01-01")
    path = tmp_path / "fe.json"
    path.write_text(json.dumps(table))
    law = TableRibFactorLaw.from_json(path)
    assert float(law.factor(0.5, 0.2 * INCH)) == pytest.approx(grid.factors[0, 0], abs=1e-4)
    assert table["ratios"] == [0.0, 0.5, 1.0]


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"ratios": [0.0, 0.5]}, "ratios"),
        ({"ratios": [0.5, 0.25]}, "ratios"),
        ({"ratios": [1.0]}, "ratios"),
        ({"spacings_m": [-0.001]}, "spacings_m"),
    ],
)
def test_bad_grid_raises(kwargs, name):
    with pytest.raises(TreadexError, match=name):
        compute_rib_factor_grid(**kwargs)


def test_grid_keeps_the_section_compound():
    section = dataclasses.replace(TreadSection(), poisson_ratio=0.45)
    grid = compute_rib_factor_grid(section, ratios=[0.5], spacings_m=[0.2 * INCH], element_size=0.03 * INCH)
    assert grid.section.poisson_ratio == 0.45


def test_grid_from_the_finite_strain_model():
    from core.mechanics import finite_strain

    coarse = 0.04 * INCH
    grid = compute_rib_factor_grid(ratios=(0.5,), spacings_m=(0.2 * INCH,), element_size=coarse,
                                   model="finite-strain", friction=0.0, compression=0.05)
    case = TreadSection(rib_ratio=0.5, groove_spacing=0.2 * INCH)
    expected = finite_strain.rib_analysis(case, coarse, compression=0.05, friction=0.0).result.rib_factor
    assert grid.factors[0, 0] == pytest.approx(expected, rel=1e-12)
    provenance = rib_factor_table_dict(grid, date="2026-01-01")["provenance"]
    assert "Coulomb friction mu = 0" in provenance["geometry"]["contact"]
    assert "finite strain" in provenance["element"]
    with pytest.raises(TreadexError, match="model"):
        compute_rib_factor_grid(model="nonlinear")
