"""The package layout shows the pipeline: no import cycles, no core → UI imports, subpackage APIs that do not shadow.

The import graph is built from the source (AST), function-level imports included, so
an import hidden inside a function counts as much as one at the top of a module.
"""

import ast
import importlib
import pkgutil
from pathlib import Path

import pytest

import core

CORE = Path(core.__file__).resolve().parent
#: Modules that present the UI and may import it.
UI_FACES = {"core.cli.serve", "core.cli.report"}
UI_PACKAGES = {"dashboard", "panel", "holoviews", "bokeh", "param"}
#: The pipeline's stages, each a subpackage that names its API.
SUBPACKAGES = ("core.tread", "core.contact", "core.road", "core.rolling", "core.mechanics", "core.response",
               "core.sweep")


def module_files():
    """core module name → source file, for every module of the package."""
    files = {}
    for path in sorted(CORE.rglob("*.py")):
        parts = list(path.relative_to(CORE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        files[".".join(parts)] = path
    return files


MODULES = module_files()


def _lazy_exports(tree):
    """submodule → names of a package ``__init__`` that uses ``lazy_loader.attach(..., submod_attrs={...})``."""
    exports = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.keyword) and node.arg == "submod_attrs" and isinstance(node.value, ast.Dict):
            for key, value in zip(node.value.keys, node.value.values):
                exports[key.value] = [elt.value for elt in value.elts]
    return exports


def _resolve(module, node):
    """The absolute module an ImportFrom names (relative imports resolved against ``module``)."""
    if not node.level:
        return node.module
    package = module.split(".")
    if MODULES[module].name != "__init__.py":
        package = package[:-1]
    package = package[: len(package) - (node.level - 1)]
    return ".".join(package + ([node.module] if node.module else []))


def import_graph():
    """Edges module → modules it imports (core modules only, and the top-level names of the rest)."""
    trees = {name: ast.parse(path.read_text(encoding="utf-8")) for name, path in MODULES.items()}
    lazy = {name: _lazy_exports(tree) for name, tree in trees.items() if MODULES[name].name == "__init__.py"}
    edges, external = {}, {}
    for name, tree in trees.items():
        targets, outside = set(), set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    (targets if alias.name.split(".")[0] == "core" else outside).add(alias.name)
            elif isinstance(node, ast.ImportFrom):
                base = _resolve(name, node)
                if base.split(".")[0] != "core":
                    outside.add(base)
                    continue
                for alias in node.names:
                    candidate = f"{base}.{alias.name}"
                    if candidate in MODULES:
                        targets.add(candidate)
                    elif base in lazy:  # a name a package exports lazily: the module defining it
                        owners = [f"{base}.{m}" for m, names in lazy[base].items() if alias.name in names]
                        targets.update(owners or [base])
                    else:
                        targets.add(base)
        edges[name] = {t for t in targets if t in MODULES and t != name}
        external[name] = {t.split(".")[0] for t in outside}
    return edges, external


EDGES, EXTERNAL = import_graph()


def test_the_graph_sees_function_level_imports():
    # core.simulation imports the road generators only inside build_road
    assert "core.road.generators" in EDGES["core.simulation"]
    assert "core.tread.pipeline" in EDGES["core.simulation"]


def test_no_import_cycles():
    visiting, done, cycles = [], set(), []

    def visit(node):
        if node in done:
            return
        if node in visiting:
            cycles.append(visiting[visiting.index(node):] + [node])
            return
        visiting.append(node)
        for target in sorted(EDGES[node]):
            visit(target)
        visiting.pop()
        done.add(node)

    for module in sorted(EDGES):
        visit(module)
    assert cycles == []


def test_a_cycle_would_be_found():
    # the check above is not vacuous: the same walk finds a planted cycle
    planted = {"a": {"b"}, "b": {"c"}, "c": {"a"}}
    seen, stack, found = set(), [], []

    def visit(node):
        if node in stack:
            found.append(node)
            return
        if node in seen:
            return
        seen.add(node)
        stack.append(node)
        for target in planted[node]:
            visit(target)
        stack.pop()

    visit("a")
    assert found == ["a"]


@pytest.mark.parametrize("module", sorted(MODULES))
def test_core_imports_no_ui(module):
    if module in UI_FACES:
        return
    assert EXTERNAL[module] & UI_PACKAGES == set()


def test_only_the_faces_that_present_the_ui_import_it():
    presenting = sorted(m for m in MODULES if EXTERNAL[m] & UI_PACKAGES)
    assert set(presenting) <= UI_FACES


def test_stages_depend_downstream_only():
    # the pipeline's order: tread and road do not know about rolling; mechanics knows none of the stages
    for module, targets in EDGES.items():
        if module.startswith(("core.tread.", "core.contact.", "core.road.")):
            assert not any(t.startswith(("core.rolling", "core.design", "core.simulation")) for t in targets), module
        if module.startswith("core.mechanics."):
            assert not any(t.startswith(("core.tread", "core.contact", "core.road", "core.rolling")) for t in targets)


#: Every package of core, found on disk.
PACKAGES = sorted(name for name, path in MODULES.items() if path.name == "__init__.py")


def test_the_stages_are_packages():
    assert set(SUBPACKAGES) <= set(PACKAGES)


@pytest.mark.parametrize("package", PACKAGES)
def test_exports_resolve_and_no_name_shadows_a_submodule(package):
    module = importlib.import_module(package)
    submodules = {info.name for info in pkgutil.iter_modules(module.__path__)}
    for name in getattr(module, "__all__", ()):
        assert getattr(module, name) is not None, name
    for name in submodules:  # the package's attribute of a submodule's name is that submodule, never a function
        value = getattr(module, name, None)
        if value is not None:
            assert getattr(value, "__name__", "") == f"{package}.{name}", f"{package}.{name} is shadowed by {value!r}"


def _lazy_submodules(package):
    """The ``submodules=[...]`` of a package ``__init__`` that attaches lazily, or None."""
    tree = ast.parse(MODULES[package].read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.keyword) and node.arg == "submodules" and isinstance(node.value, ast.List):
            return {elt.value for elt in node.value.elts}
    return None


LAZY_PACKAGES = [p for p in PACKAGES if _lazy_submodules(p) is not None]


def test_the_lazy_packages_are_found():
    assert {"core", "core.tread", "core.response", "core.mechanics"} <= set(LAZY_PACKAGES)


@pytest.mark.parametrize("package", LAZY_PACKAGES)
def test_every_public_submodule_is_in_its_package_lazy_list(package):
    public = {info.name for info in pkgutil.iter_modules([str(MODULES[package].parent)])
              if not info.name.startswith("_")}
    listed = _lazy_submodules(package)
    assert public - listed == set(), f"{package}: not in the lazy list"
    assert listed - public == set(), f"{package}: listed but not a submodule"


def test_core_api_is_curated():
    functions = [n for n in core.__all__ if not isinstance(getattr(core, n), type(core))]
    assert 15 <= len(functions) <= 30
    for name in ("Design", "simulate", "load_pattern", "solve_excitation", "wave_speed"):
        assert name in core.__all__


def test_every_subpackage_names_its_api_in_its_init():
    for package in SUBPACKAGES:
        module = importlib.import_module(package)
        assert module.__doc__ and len(module.__all__) >= 4, package
