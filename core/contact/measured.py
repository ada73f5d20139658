"""G from a measured footprint: a pressure map (CSV grid or grey image) resampled to the element grid.

The map covers a physical length (along its rows, the rolling direction; map
row 0 = leading edge, as for every patch array) and width. It is area-averaged
onto the element grid (:func:`core.grid.resample`), centred on the
map; values at or below ``threshold`` count as no contact. The contact fraction
of an element is the area share of map cells above the threshold in it, and G
is normalised to mean 1 over the elements with a fraction > 0.

Images are decoded with imageio; colour is reduced to grey with the ITU-R
BT.601 luma weights, alpha is dropped and integers are scaled by their dtype's
maximum to [0, 1]. ``invert=True`` reads dark as high pressure (pressure-film
scans). Grey levels are taken as proportional to pressure: calibrate the film
first if its response is not linear.
"""

from pathlib import Path

import numpy as np

from .. import _checks
from ..budget import FOOTPRINT_BYTES_PER_ELEMENT
from ..errors import TreadexError
from ..grid import centred_offset, resample
from .footprint import Footprint, normalise

_IMAGE_SUFFIXES = (".png", ".tif", ".tiff", ".jpg", ".jpeg", ".bmp", ".gif")


def read_pressure_grid(path):
    """A pressure map from a header-less numeric CSV grid [file units].

    Raises TreadexError for a ragged or non-numeric file or a NaN.
    """
    return _checks.read_csv_grid(path)


def read_pressure_image(path, invert=False):
    """A grey pressure map in [0, 1] from an image file (imageio).

    Parameters
    ----------
    path : str or Path
        Image file.
    invert : bool, default False
        Dark means high pressure (e.g. a pressure-film scan).

    Returns
    -------
    numpy.ndarray
        Grey levels [-], 2-D.
    """
    import imageio.v3 as iio

    from ..tread.image import check_decoded_size, check_pixel_limit

    check_pixel_limit(check_decoded_size(path), source=str(path))  # before decoding: decompression bombs
    try:
        image = np.asarray(iio.imread(path))
    except (OSError, ValueError, RuntimeError) as exc:
        if isinstance(exc, FileNotFoundError):
            raise
        raise TreadexError(f"{path}: cannot decode image: {str(exc).splitlines()[0]}") from None
    if image.ndim == 3 and image.shape[-1] in (3, 4):
        scale = np.iinfo(image.dtype).max if image.dtype.kind in "ui" else 1.0
        image = image[..., :3].astype(float) / scale @ np.array([0.299, 0.587, 0.114])
    elif image.ndim == 2:
        scale = np.iinfo(image.dtype).max if image.dtype.kind in "ui" else 1.0
        image = image.astype(float) / scale
    else:
        raise TreadexError(f"{path}: expected a grey or RGB(A) image, got array shape {image.shape}")
    image = _checks.as_finite_array(str(path), image)
    return 1.0 - image if invert else image


def footprint_from_map(values, length, width, element_size, element_width=None, threshold=0.0, parameters=None):
    """G on the element grid from a pressure map of known physical size.

    Parameters
    ----------
    values : array_like
        Pressure map [any unit, ≥ 0], rows along the rolling direction (row 0 = leading edge).
    length : float
        Physical length covered by the map rows [m].
    width : float
        Physical width covered by the map columns [m].
    element_size : float
        Element length dx [m].
    element_width : float, optional
        Element width dy [m], default dx.
    threshold : float, default 0
        Values at or below are no contact [map unit].
    parameters : dict, optional
        Recorded in the Footprint.

    Returns
    -------
    Footprint

    Examples
    --------
    >>> fp = footprint_from_map([[0, 1, 0], [1, 2, 1], [0, 1, 0]], 0.03, 0.03, 0.01)
    >>> fp.G.round(3).tolist()
    [[0.0, 0.833, 0.0], [0.833, 1.667, 0.833], [0.0, 0.833, 0.0]]
    """
    values = _checks.as_finite_array("map", values)
    if values.ndim != 2:
        raise TreadexError(f"map: must be a 2-D grid, got shape {values.shape}")
    _checks.non_negative("map", values)
    length = _checks.positive_scalar("length", length, "m")
    width = _checks.positive_scalar("width", width, "m")
    dx = _checks.positive_scalar("element_size", element_size, "m")
    dy = dx if element_width is None else _checks.positive_scalar("element_width", element_width, "m")
    if length < dx or width < dy:
        raise TreadexError(
            f"map: {length * 1e3:g} x {width * 1e3:g} mm is smaller than one element ({dx * 1e3:g} x {dy * 1e3:g} mm)"
        )
    _checks.grid_size("footprint", length / dx, width / dy, FOOTPRINT_BYTES_PER_ELEMENT)
    rows, cols = int(np.ceil(length / dx - 1e-9)), int(np.ceil(width / dy - 1e-9))
    source_dx, source_dy = length / values.shape[0], width / values.shape[1]
    offset = (centred_offset(length, rows * dx), centred_offset(width, cols * dy))
    contact = values > threshold
    pressure = resample(np.where(contact, values, 0.0), source_dx, source_dy, dx, dy, (rows, cols), offset)
    fraction = np.clip(resample(contact.astype(float), source_dx, source_dy, dx, dy, (rows, cols), offset), 0, 1)
    fraction[fraction < 1e-12] = 0.0
    G = normalise(pressure, fraction > 0)
    record = dict(parameters or {}) | dict(
        model="measured", length=length, width=width, map_shape=tuple(values.shape), threshold=threshold
    )
    return Footprint(G=G, fraction=fraction, dx=dx, dy=dy, parameters=record)


def load_measured_footprint(path, length, width, element_size, element_width=None, invert=False, threshold=0.0):
    """Read a pressure map (CSV grid or image) and resample it to G (see :func:`footprint_from_map`).

    Parameters
    ----------
    path : str or Path
        ``.csv`` grid, or an image (png, tif, jpg, bmp, gif).
    length, width : float
        Physical size covered by the map [m].
    element_size : float
        Element length [m].
    element_width : float, optional
        Element width [m].
    invert : bool, default False
        Images only: dark means high pressure.
    threshold : float, default 0
        Map values at or below are no contact.

    Returns
    -------
    Footprint
    """
    path = Path(path)
    if not path.is_file():
        raise TreadexError(f"{path}: file not found")
    suffix = path.suffix.lower()
    if suffix == ".csv":
        values = read_pressure_grid(path)
    elif suffix in _IMAGE_SUFFIXES:
        values = read_pressure_image(path, invert)
    else:
        raise TreadexError(f"{path}: unknown pressure map type {suffix!r} (expected .csv or an image)")
    return footprint_from_map(
        values, length, width, element_size, element_width, threshold, dict(file=str(path), invert=invert)
    )
