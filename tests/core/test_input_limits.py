"""Inputs that would build grids beyond memory, or overflow, get one clear error."""

import json

import numpy as np
import pytest

from core._checks import grid_size
from core.contact.footprint import parametric_footprint
from core.errors import TreadexError
from core.road import random_road
from core.rolling.kinematics import rolling_kinematics
from core.tread.pattern import NPZ_FORMAT, TreadPattern


def test_a_grid_is_refused_by_its_estimated_memory_against_the_budget(monkeypatch):
    monkeypatch.setenv("TREADEX_MEMORY_MB", "100")  # 104,857,600 bytes
    grid_size("ok", 1000, 1000, bytes_each=100)  # 1e8 bytes
    refusal = r"^big: 1,100,000 elements need ≈ 110 MB \(budget 105 MB, TREADEX_MEMORY_MB\)$"
    with pytest.raises(TreadexError, match=refusal):
        grid_size("big", 1100, 1000, bytes_each=100)
    with pytest.raises(TreadexError, match="not a finite grid"):
        grid_size("inf", float("inf"), 1)


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda: parametric_footprint(0.15, 0.16, 1e-7), r"^footprint: 2,400,000,000,000 elements need ≈ 384 TB"),
        (lambda: parametric_footprint(7.0, 7.0, 1e-3), r"^footprint: 49,000,000 elements need ≈ 7.8 GB"),
        (lambda: random_road(1e9, 0.2, 5e-4), r"^road: .* elements need ≈ .* TB"),
        (lambda: rolling_kinematics(20.0, 1e-3, 2.0, 150, revolutions=1e9), r"revolutions \(steps x patch rows\)"),
    ],
)
def test_huge_grids_are_refused_before_they_are_allocated(make, message):
    with pytest.raises(TreadexError, match=message):
        make()


def test_a_saved_pattern_is_refused_by_the_budget_from_its_headers_before_it_is_decompressed(tmp_path, monkeypatch):
    from .test_memory_extremes import saved_pattern_claiming

    monkeypatch.delenv("TREADEX_MEMORY_MB", raising=False)
    path = saved_pattern_claiming(tmp_path / "bomb.npz", (100_000, 100_000))
    with pytest.raises(TreadexError, match=r"^tread pattern: .*bomb.npz would need a 100,000 × 100,000 element grid "
                                           r"\(≈ 570 GB\), above the 2.1 GB budget"):
        TreadPattern.from_npz(path)
    small = TreadPattern(T=[[1.0, 0.5]], IT=[[1, 0]], dx=1e-3, dy=1e-3)
    small.to_npz(tmp_path / "small.npz")
    assert TreadPattern.from_npz(tmp_path / "small.npz").shape == (1, 2)


@pytest.mark.parametrize(
    "meta, message",
    [
        ([1, 2], "has format 'list'"),
        ({"format": NPZ_FORMAT, "dy": 1e-3}, "lacks the metadata field 'dx'"),
        ({"format": NPZ_FORMAT, "dx": 1e-3, "dy": 1e-3, "pitch_lengths": "abc"}, "has malformed metadata"),
    ],
)
def test_malformed_tread_files(tmp_path, meta, message):
    path = tmp_path / "bad.npz"
    np.savez(path, T=np.ones((4, 4)), IT=np.ones((4, 4), np.int8), meta=json.dumps(meta))
    with pytest.raises(TreadexError, match=message):
        TreadPattern.from_npz(path)
