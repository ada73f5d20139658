"""Ink prints: dotted sipes closed along their direction, isolated holes left to the area cleanup."""

import numpy as np

from core.tread.print_cleanup import close_dotted_lines
from core.tread.segmentation import segment

PX = (0.25e-3, 0.25e-3)


def dotted_sipe(contact, row, cols, dot=2, gap=2, width=2):
    """A sipe of ``width`` rows printed as dots of ``dot`` px every ``dot + gap`` px; returns its full extent."""
    sipe = np.zeros(contact.shape, dtype=bool)
    sipe[row : row + width, cols[0] : cols[1]] = True
    for start in range(cols[0], cols[1], dot + gap):
        contact[row : row + width, start : start + dot] = False
    return sipe


def test_a_dotted_sipe_becomes_one_sipe():
    contact = np.ones((60, 120), dtype=bool)
    sipe = dotted_sipe(contact, 20, (10, 88))
    closed = close_dotted_lines(contact, PX)
    assert not closed[sipe].any()  # the whole sipe is groove
    assert closed[~sipe].sum() >= (~sipe).sum() - 4  # almost nothing else changed


def test_a_diagonal_dotted_sipe_is_closed_too():
    contact = np.ones((80, 80), dtype=bool)
    for k in range(10, 70, 4):
        contact[k : k + 2, k : k + 2] = False
    closed = close_dotted_lines(contact, PX)
    diagonal = np.array([closed[k, k] for k in range(10, 68)])
    assert not diagonal.any()


def test_isolated_holes_are_not_joined():
    contact = np.ones((60, 60), dtype=bool)
    for r, c in ((10, 10), (10, 15), (40, 12), (25, 45)):  # no three in a line within 1.5 mm
        contact[r : r + 2, c : c + 2] = False
    assert np.array_equal(close_dotted_lines(contact, PX), contact)


def test_the_print_cleanup_keeps_dotted_sipes_and_drops_holes():
    grey = np.ones((60, 120), dtype=np.float32)  # inverted print: bright ink is contact
    contact = np.ones(grey.shape, dtype=bool)
    sipe = dotted_sipe(contact, 20, (10, 88))
    contact[45, 30] = contact[50, 100] = False  # ink holes
    grey[~contact] = 0.1
    grey[:, 110:] = 0.1  # a groove, so there is structure to find
    as_print = segment(grey, "otsu", cleanup_px=4, pixel_size=PX, dotted=True).contact
    as_image = segment(grey, "otsu", cleanup_px=4, pixel_size=PX, dotted=False).contact
    assert not as_print[sipe].any() and as_print[45, 30] and as_print[50, 100]
    assert as_image[sipe].all()  # without the print cleanup the dots are removed as holes
