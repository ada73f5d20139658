"""The treadex pattern library: data files shipped with the package."""

from pathlib import Path

#: Folder holding the library's data files.
LIBRARY_DIR = Path(__file__).resolve().parent


def data_path(name):
    """Absolute path of the library file ``name`` (e.g. ``"paper_table1.csv"``)."""
    return LIBRARY_DIR / name
