"""The memory budget: estimates checked before allocation, settable, and refusals that name the input."""

import pytest

from core.budget import DEFAULT_BUDGET, check_memory, format_bytes, memory_budget
from core.errors import TreadexError


def test_the_budget_is_two_gibibytes_unless_the_environment_sets_it(monkeypatch):
    monkeypatch.delenv("TREADEX_MEMORY_MB", raising=False)
    assert memory_budget() == DEFAULT_BUDGET == 2 * 2**30
    monkeypatch.setenv("TREADEX_MEMORY_MB", "512")
    assert memory_budget() == 512 * 2**20


@pytest.mark.parametrize("text", ["abc", "0", "-5", "nan", "inf"])
def test_a_budget_that_is_not_a_positive_number_is_refused_by_name(monkeypatch, text):
    monkeypatch.setenv("TREADEX_MEMORY_MB", text)
    with pytest.raises(TreadexError, match=rf"^TREADEX_MEMORY_MB: expected a number of MiB > 0, got '{text}'$"):
        memory_budget()


def test_an_estimate_within_the_budget_passes_and_one_above_names_input_count_and_estimate(monkeypatch):
    monkeypatch.setenv("TREADEX_MEMORY_MB", "1")
    assert check_memory("x", 1024, "items", 1024) == 2**20
    with pytest.raises(TreadexError) as refused:
        check_memory("road", 1025, "elements", 1024)
    assert str(refused.value) == "road: 1,025 elements need ≈ 1 MB (budget 1 MB, TREADEX_MEMORY_MB)"
    with pytest.raises(TreadexError):
        check_memory("nan", float("nan"), "elements", 8)


@pytest.mark.parametrize("count, text", [(0, "0 B"), (999, "999 B"), (1500, "1.5 kB"), (6.3e9, "6.3 GB"),
                                         (42e9, "42 GB"), (6.65e19, "6.65e+07 TB")])
def test_byte_counts_read_as_an_engineer_reads_them(count, text):
    assert format_bytes(count) == text


@pytest.mark.parametrize(
    "run, message",
    [
        ("rib", r"^mechanics mesh \(element size 1e-06 m\): [\d,]+ mesh vertices need ≈ [\d.]+ TB"),
        ("static height", r"^mechanics mesh \(element size 0.000254 m\): [\d,]+ mesh vertices need"),
        ("frf steps", r"^steps: 100,000,000 time steps need ≈ 51 GB"),
    ],
)
def test_an_fe_analysis_too_large_is_refused_before_its_mesh_is_built(run, message):
    from core.mechanics.fe_dynamic import tread_frf
    from core.mechanics.fe_static import rib_analysis
    from core.mechanics.section import TreadSection

    with pytest.raises(TreadexError, match=message):
        if run == "rib":
            rib_analysis(TreadSection(), element_size=1e-6)
        elif run == "static height":
            rib_analysis(TreadSection(tread_height=0.9))  # a 0.9 m "tread" at the default mesh
        else:
            tread_frf(TreadSection(), steps=100_000_000)


# --------------------------------------------------------------------------- the tread stage's grids
def test_a_grid_refusal_names_the_input_the_grid_the_estimate_and_what_to_change(monkeypatch):
    from core.budget import check_grid

    monkeypatch.setenv("TREADEX_MEMORY_MB", "1")
    assert check_grid("x", (10, 10), "element grid", 2**20, "use less") == 2**20
    with pytest.raises(TreadexError) as refused:
        check_grid("element_size: 1e-06 m", (1000, 2000), "element grid", 1.5e6, "use a larger element")
    assert str(refused.value) == ("element_size: 1e-06 m would need a 1,000 × 2,000 element grid (≈ 1.5 MB), "
                                  "above the 1 MB budget (TREADEX_MEMORY_MB); use a larger element")
    with pytest.raises(TreadexError, match="would need"):
        check_grid("nan", (1, 1), "grid", float("nan"), "")


def test_an_element_grid_inside_every_plausible_range_but_too_large_in_total_is_refused_by_the_budget(monkeypatch):
    from core.tread.grid import MAX_ELEMENT_SIZE, MIN_ELEMENT_SIZE, element_grid
    from core.tread.image import MAX_IMAGE_WIDTH
    from core.tread.pipeline import MAX_CIRCUMFERENCE

    monkeypatch.delenv("TREADEX_MEMORY_MB", raising=False)
    # the finest plausible element over the largest plausible band: 300,000 x 20,000 elements
    with pytest.raises(TreadexError, match=r"^element_size: 5e-05 m would need a 300,000 × 20,000 element grid over "
                                           r"the 15000 × 1000 mm band \(≈ 310 GB\), above the 2.1 GB budget"):
        element_grid((MAX_CIRCUMFERENCE, MAX_IMAGE_WIDTH), MIN_ELEMENT_SIZE, pixel_cols=6000)
    # a car's band at the finest element too (summer-4rib: 1985 mm x 160 mm)
    with pytest.raises(TreadexError, match=r"39,703 × 3,200 element grid .* \(≈ 6.4 GB\)"):
        element_grid((1.98517, 0.16), MIN_ELEMENT_SIZE, pixel_cols=640)
    assert element_grid((MAX_CIRCUMFERENCE, MAX_IMAGE_WIDTH), MAX_ELEMENT_SIZE, pixel_cols=6000) == (750, 50)


def test_the_tread_pipeline_refuses_an_image_band_or_deskew_beyond_the_budget_before_segmenting(monkeypatch):
    import numpy as np
    from skimage.transform import rotate

    from core.tread.image import image_to_grey
    from core.tread.pipeline import analyse_tread_image, check_pixel_memory, prepare_image

    bars = np.tile(np.repeat([1.0, 0.0, 1.0, 1.0], 25), (1000, 10))  # 1000 x 1000 px of ribs and grooves
    monkeypatch.setenv("TREADEX_MEMORY_MB", "40")  # 41.9 MB: the 48 MB analysis of a megapixel is too much
    with pytest.raises(TreadexError, match=r"^image: bars would need a 1,000 × 1,000 pixel analysis \(≈ 48 MB\)"):
        analyse_tread_image(image_to_grey(bars), width=0.1, source="bars")
    monkeypatch.setenv("TREADEX_MEMORY_MB", "50")  # 52.4 MB: the megapixel passes, turned by 5° it grows by 17 %
    assert check_pixel_memory(bars.shape) == 48e6
    turned = image_to_grey(rotate(bars, 5.0, order=1, mode="edge"))
    with pytest.raises(TreadexError, match=r"^image: image would need a 1,08\d × 1,08\d deskewed pixel analysis"):
        prepare_image(turned, deskew=True)
    # a 30 mm image of 3000 rows laid around a 15 m band: 500 pitches place 1.5 million image rows
    monkeypatch.setenv("TREADEX_MEMORY_MB", "100")
    with pytest.raises(TreadexError, match=r"^band \(15 m around, 500 pitches\): 1,500,750 stretched image rows need"):
        analyse_tread_image(image_to_grey(np.tile(bars[:1, :300], (3000, 1))), width=30e-3, length=30e-3,
                            element_size=20e-3, circumference=15.0)


def test_an_image_is_refused_by_the_budget_from_its_header_before_it_is_decoded(tmp_path, monkeypatch):
    import imageio.v3 as iio
    import numpy as np

    from core.tread.image import check_decode_memory, decode_tread_image

    path = tmp_path / "rgb.png"
    iio.imwrite(path, np.zeros((200, 300, 3), dtype=np.uint8))
    # 60,000 pixels: 3 B decoded, 12 B as float32 channels, 5 B of grey and opacity
    assert check_decode_memory(path) == 60_000 * 20
    monkeypatch.setenv("TREADEX_MEMORY_MB", "1")
    with pytest.raises(TreadexError, match=r"^image: .*rgb.png would need a 200 × 300 decoded image \(≈ 1.2 MB\), "
                                           r"above the 1 MB budget"):
        decode_tread_image(path)
