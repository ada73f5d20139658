"""One memory budget, checked before a computation allocates: grids, meshes and step counts too large are refused.

A footprint of 7 m × 7 m at 1 mm, an FE mesh at 1 µm or 10⁸ time steps would take
gigabytes and minutes before numpy or the LU factorisation ran out of memory. Each
place that sizes an array from the user's input estimates the bytes first, from the
count it is about to allocate and the bytes each item was measured to take at its
peak (docs/reliability.md), and refuses what exceeds the budget with a message that
names the input, the count and the estimate.

The budget is 2 GiB, or ``TREADEX_MEMORY_MB`` (mebibytes) from the environment.
"""

import os

from .errors import TreadexError

#: The budget when ``TREADEX_MEMORY_MB`` is not set [bytes].
DEFAULT_BUDGET = 2 * 2**30
#: Environment variable that sets the budget [MiB].
BUDGET_VARIABLE = "TREADEX_MEMORY_MB"

#: Peak bytes per element of a parametric footprint (its element moments; measured 129-130 B).
FOOTPRINT_BYTES_PER_ELEMENT = 160
#: Peak bytes per element of a generated road (measured: random 36 B, aggregate 73 B with its oversampling).
ROAD_BYTES_PER_ELEMENT = 96
#: Peak bytes per swept element, (steps + patch rows) × columns, of a roll (measured 100-130 B).
ROLL_BYTES_PER_ELEMENT = 160
#: Peak bytes per mesh vertex of an FE tread analysis, assembly and LU included (measured 29-45 kB).
FE_BYTES_PER_VERTEX = 48_000
#: Bytes per time step of an FE dynamic analysis's drive and output histories.
FE_BYTES_PER_STEP = 8 * 64
#: Peak bytes per element of the tread's element grid: T, IT, the contact fraction and their float32
#: averaging (measured 32-45 B on summer-4rib from 0.5 mm to 0.15 mm elements).
TREAD_BYTES_PER_ELEMENT = 48
#: Peak bytes per element row and image column of the tread's averaging: the rows are averaged first,
#: in float32, and the product is copied to float64 before the columns are (:func:`core.grid.area_average`).
TREAD_BYTES_PER_ROW_PIXEL = 4 + 8
#: Peak bytes per step and belt mode of a belt response: the modal forces, their spectrum, the
#: receptance and the displacement (fitted 34 B on summer-4rib, plate, 4 and 8 kHz cutoffs).
RESPONSE_BYTES_PER_MODAL_SAMPLE = 48
#: Peak bytes per swept row, patch row and lateral mode of the modal forces of a roll, before their
#: circumferential projection (fitted 12 B, as above).
RESPONSE_BYTES_PER_PATCH_SAMPLE = 24
#: Peak bytes per image row placed around the band by a pitch layout: its overlap weights, their indices
#: and the sparse matrix built from them (:func:`core.tread.pitch.pitch_row_weights`).
TREAD_BYTES_PER_BAND_ROW = 160
#: Peak bytes per pixel of a tread image's analysis after decoding: grey, opacity, the segmentation,
#: the groove labels, their distance transform and widths, pixel-level T (measured 21-37 B, 2000-4000 px
#: square images, otsu and auto with deskew, plus the 5 B of the image itself).
TREAD_BYTES_PER_PIXEL = 48


def memory_budget():
    """The memory budget [bytes]: ``TREADEX_MEMORY_MB`` MiB, or :data:`DEFAULT_BUDGET`."""
    text = os.environ.get(BUDGET_VARIABLE)
    if text is None or not text.strip():
        return DEFAULT_BUDGET
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):
        raise TreadexError(f"{BUDGET_VARIABLE}: expected a number of MiB > 0, got {text!r}")
    return int(value * 2**20)


def format_bytes(count):
    """``count`` bytes as the engineer reads them: ``'6 GB'``, ``'180 MB'``, ``'12 kB'``.

    Examples
    --------
    >>> format_bytes(6.3e9), format_bytes(2 * 2**30), format_bytes(512)
    ('6.3 GB', '2.1 GB', '512 B')
    """
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if count >= size:
            value = count / size
            shown = f"{value:.2g}" if value < 10 else f"{value:.0f}" if value < 1e4 else f"{value:.3g}"
            return f"{shown} {unit}"
    return f"{count:.0f} B"


def check_memory(what, count, noun, bytes_each):
    """Refuse ``count`` items of ``bytes_each`` bytes when they exceed the budget.

    Parameters
    ----------
    what : str
        The input the count comes from, as the message names it (``"footprint"``,
        ``"mechanics.element_size: 1e-06 m"``).
    count : float
        How many items the computation is about to allocate [-].
    noun : str
        What the items are (``"elements"``, ``"mesh vertices"``, ``"time steps"``).
    bytes_each : float
        Peak bytes per item [bytes].

    Returns
    -------
    float
        The estimate [bytes].

    Raises
    ------
    TreadexError
        ``"footprint: 49,000,000 elements need ≈ 7.8 GB (budget 2.1 GB, TREADEX_MEMORY_MB)"``.

    Examples
    --------
    >>> check_memory("footprint", 7000 * 7000, "elements", FOOTPRINT_BYTES_PER_ELEMENT)
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: footprint: 49,000,000 elements need ≈ 7.8 GB (budget 2.1 GB, TREADEX_MEMORY_MB)
    """
    need = float(count) * float(bytes_each)
    budget = memory_budget()
    if not need <= budget:  # NaN too
        shown = f"{count:,.0f}" if count < 1e15 else f"{count:.3g}"
        raise TreadexError(f"{what}: {shown} {noun} need ≈ {format_bytes(need)} "
                           f"(budget {format_bytes(budget)}, {BUDGET_VARIABLE})")
    return need


def check_grid(what, shape, noun, need, advice):
    """Refuse a grid of ``shape`` whose estimated peak ``need`` exceeds the budget, saying what to change.

    Parameters
    ----------
    what : str
        The input and its value, as the message names them (``"element_size: 1e-06 m"``).
    shape : tuple of float
        The grid's (rows, cols) [-], as estimated before allocating it.
    noun : str
        What the grid is (``"element grid"``, ``"image"``).
    need : float
        Its estimated peak [bytes].
    advice : str
        What the user can change (``"use a larger element"``).

    Returns
    -------
    float
        ``need`` [bytes].

    Raises
    ------
    TreadexError
        ``"element_size: 1e-05 m would need a 19,852 × 16,000 element grid (≈ 15 GB), above the
        2.1 GB budget (TREADEX_MEMORY_MB); use a larger element"``.

    Examples
    --------
    >>> check_grid("element_size: 1e-05 m", (19_852, 16_000), "element grid", 19_852 * 16_000 * 48.0,
    ...            "use a larger element")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    core.errors.TreadexError: element_size: 1e-05 m would need a 19,852 × 16,000 element grid (≈ 15 GB), above ...
    """
    budget = memory_budget()
    if not float(need) <= budget:  # NaN and inf too
        rows, cols = (f"{n:,.0f}" if n < 1e15 else f"{n:.3g}" for n in shape)
        raise TreadexError(f"{what} would need a {rows} × {cols} {noun} (≈ {format_bytes(need)}), above the "
                           f"{format_bytes(budget)} budget ({BUDGET_VARIABLE}); {advice}")
    return float(need)
