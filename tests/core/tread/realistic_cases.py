"""Coarse photo-like and print-like test images with a known truth, shared by the tread tests."""

import functools

import numpy as np

from patterns.generate import PX_PER_MM, _summer_strip
from patterns.realistic import photo_like, print_like

#: The truth: two pitches of summer-4rib at 4 px/mm (240 x 640 px), 160 mm wide, 60 mm long.
PITCHES = 2
WIDTH, LENGTH = 0.16, 0.06
PIXEL = 1e-3 / PX_PER_MM
#: The circumferential groove centres of summer-4rib, from the band's left edge [m].
GROOVE_CENTRES = (0.040, 0.080, 0.120)


@functools.lru_cache(maxsize=None)
def truth():
    """(contact, sipes) of the truth tread."""
    contact, sipes, _ = _summer_strip(PITCHES)
    return contact, sipes


@functools.lru_cache(maxsize=None)
def image(kind, rotation_deg=0.0, seed=1, margin_px=20):
    """A photo-like (bright contact) or print-like (dark ink) image of the truth."""
    contact, sipes = truth()
    if kind == "photo":
        return photo_like(contact, seed=seed, rotation_deg=rotation_deg, margin_px=margin_px)
    return print_like(contact, seed=seed, rotation_deg=rotation_deg, margin_px=margin_px, dotted=sipes)


#: A photograph lit badly: light falling to a quarter across it, strong vignetting, a dark lower third.
SHADED = {"gradient": 0.75, "vignetting": 0.5, "shadow": 0.6}


@functools.lru_cache(maxsize=None)
def shaded_photo(seed=1):
    """A photo-like image of the truth in :data:`SHADED` light, neither turned nor framed (the truth's size)."""
    contact, _ = truth()
    return photo_like(contact, seed=seed, rotation_deg=0.0, margin_px=0, **SHADED)


def iou(a, b):
    """Intersection over union of two boolean arrays."""
    a, b = np.asarray(a, dtype=bool), np.asarray(b, dtype=bool)
    return float((a & b).sum() / max((a | b).sum(), 1))


def circumferential_groove_centres(contact, pixel_across, share=0.8, narrowest=2e-3):
    """Centres [m] of the runs of at least ``narrowest`` of columns in which ``share`` of the rows are groove."""
    groove = (~np.asarray(contact, dtype=bool)).mean(axis=0) >= share
    edges = np.flatnonzero(np.diff(np.concatenate([[0], groove.astype(np.int8), [0]])))
    starts, stops = edges[::2], edges[1::2]
    return [float((a + b) / 2 * pixel_across) for a, b in zip(starts, stops) if (b - a) * pixel_across >= narrowest]
