"""Print the finite-strain Fig. 8 and Fig. 9-11 tables of docs/validation.md.

Run from the repository root: ``python docs/make_validation_tables.py [ELEMENT_IN]`` (default 0.04 in,
the mesh of the documented tables). tests/core/mechanics/test_figure_tables.py reruns the tables on a
coarse mesh and holds them to the documented figures.
"""

import sys

from core.mechanics.figure_tables import edge_ratio_table, markdown, rib_factor_table
from core.units import INCH

#: Element size of the documented tables [in].
DOCUMENTED_ELEMENT_IN = 0.04


def main(element_in=DOCUMENTED_ELEMENT_IN):
    size = element_in * INCH
    print(f"Fig. 8, edge-to-centre ratio, {element_in:g} in mesh:\n")
    print(markdown(edge_ratio_table(element_size=size)))
    print(f"\nFig. 9-11, rib factor at s = 0.2 in, d = 0.08 in, 10 % compression, {element_in:g} in mesh:\n")
    print(markdown(rib_factor_table(element_size=size)))


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else DOCUMENTED_ELEMENT_IN)
