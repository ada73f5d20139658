"""Display units of the app: a label and the SI size of one display unit per quantity.

The table is core's (:data:`core.units.DISPLAY`), the one the design's field
declarations, the command line and the reports read too: contact pressures of some
10⁵ Pa read as a few hundred kPa, moduli in MPa and beddings in N/mm³.
"""

from core.units import display_unit

SYSTEMS = ("SI", "US")


def label(system, quantity):
    """Display label of ``quantity`` in ``system`` ("SI" or "US")."""
    return display_unit(quantity, system)[0]


def factor(system, quantity):
    """SI size of one display unit of ``quantity``: ``si = display * factor``."""
    return display_unit(quantity, system)[1]


def to_si(system, quantity, value):
    """Display value → SI value (``None`` stays ``None``)."""
    return None if value is None else value * factor(system, quantity)


def from_si(system, quantity, value):
    """SI value → display value (``None`` stays ``None``)."""
    return None if value is None else value / factor(system, quantity)
