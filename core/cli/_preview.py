"""Colour-mapped PNG previews of element arrays (numpy colour map, imageio writer)."""

import numpy as np

# viridis at 0, 0.25, 0.5, 0.75, 1 (matplotlib's published anchor colours)
_ANCHORS = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]], dtype=float)


def colour_map(values, low, high, blank=None):
    """RGB uint8 image of ``values`` scaled from ``low`` to ``high``; ``blank`` elements white."""
    t = np.clip((np.asarray(values, dtype=float) - low) / ((high - low) or 1.0), 0.0, 1.0)
    stops = np.linspace(0.0, 1.0, len(_ANCHORS))
    rgb = np.stack([np.interp(t, stops, _ANCHORS[:, c]) for c in range(3)], axis=-1)
    if blank is not None:
        rgb[np.asarray(blank, dtype=bool)] = 255.0
    return np.round(rgb).astype(np.uint8)


def write_preview(path, values, low, high, blank=None, min_pixels=300):
    """Write the colour-mapped array as PNG, enlarged by whole pixels so its short side is ≥ min_pixels."""
    import imageio.v3 as iio

    image = colour_map(values, low, high, blank)
    scale = max(1, int(np.ceil(min_pixels / max(1, min(image.shape[:2])))))
    image = np.repeat(np.repeat(image, scale, axis=0), scale, axis=1)
    iio.imwrite(path, image, extension=".png")
    return image.shape
