"""The views only render what a stage returned: no process pool, no search and no cache in dashboard/views/.

The imports are read from the source with ``ast`` (function-level ones included), so
neither a string nor an import hidden in a function can fool the check.
"""

import ast
from pathlib import Path

import pytest

import dashboard.views

VIEWS = sorted(Path(dashboard.views.__file__).resolve().parent.glob("*.py"))
#: Modules whose use in a view would be a computation of its own (a pool, a process, a cluster, a cache).
FORBIDDEN_MODULES = ("concurrent.futures", "multiprocessing", "dask", "core.cache")
#: Names whose import would mean the view runs a search itself.
FORBIDDEN_NAMES = {"tabu_search", "exhaustive_search", "optimise", "ThreadPoolExecutor", "ProcessPoolExecutor"}


def imports(source):
    """``(module, name)`` of every import in ``source`` (``name`` None for ``import module``)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(alias.name, None) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            found += [(node.module, alias.name) for alias in node.names]
    return found


def forbidden(source):
    """The imports of ``source`` that a view may not make."""
    out = []
    for module, name in imports(source):
        full = module if name is None else f"{module}.{name}"
        if any(full == m or full.startswith(m + ".") or module == m or module.startswith(m + ".")
               for m in FORBIDDEN_MODULES) or name in FORBIDDEN_NAMES:
            out.append(full)
    return out


@pytest.mark.parametrize("path", VIEWS, ids=lambda path: path.name)
def test_a_view_imports_no_pool_no_process_no_cluster_and_no_search(path):
    assert forbidden(path.read_text(encoding="utf-8")) == []


def test_the_check_finds_an_import_hidden_in_a_function_and_ignores_a_string():
    source = '''
import concurrent.futures as cf
from multiprocessing import get_context
"import dask"

def solve():
    from dask.distributed import Client
    from core.tread.pitch_search import tabu_search
    from concurrent import futures
'''
    assert forbidden(source) == ["concurrent.futures", "multiprocessing.get_context", "dask.distributed.Client",
                                 "core.tread.pitch_search.tabu_search", "concurrent.futures"]


def test_every_view_module_is_checked():
    names = {path.stem for path in VIEWS}
    assert {"mechanics", "pitch", "contact", "response", "sweep", "solving"} <= names
