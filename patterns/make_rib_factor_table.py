"""Regenerate ``core/data/rib_factor_fe.json``, the ``"fe"`` rib-factor law.

Run from the repository root (about 10 s)::

    .venv/bin/python patterns/make_rib_factor_table.py

``--model finite-strain [--friction MU] [--compression PCT] [--out PATH]`` builds it from the finite-strain
model with a rigid road and Coulomb friction instead (minutes).
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from core.mechanics.rib_table import TABLE_PATH, compute_rib_factor_grid, write_rib_factor_table  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", choices=("linear", "finite-strain"), default="linear")
    parser.add_argument("--friction", type=float, default=float("inf"), help="Coulomb μ (inf: no slip)")
    parser.add_argument("--compression", type=float, default=10.0, help="road displacement [%% of the tread height]")
    parser.add_argument("--out", type=Path, default=TABLE_PATH)
    args = parser.parse_args(argv)
    grid = compute_rib_factor_grid(model=args.model, friction=args.friction, compression=args.compression / 100)
    table = write_rib_factor_table(args.out, grid, generated_by="patterns/make_rib_factor_table.py")
    print(f"wrote {args.out}: {len(table['ratios'])} ratios x {len(table['spacings_m'])} spacings")
    return 0


if __name__ == "__main__":
    sys.exit(main())
