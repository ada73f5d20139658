"""The public API resolves, and core stays pure (no Panel, HoloViews or Bokeh)."""

import pkgutil
import subprocess
import sys

import core


def test_every_export_resolves():
    for name in core.__all__:
        assert getattr(core, name) is not None, name
    assert "simulate_rolling" in dir(core)


def test_unknown_attribute_raises():
    import pytest

    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        core.nonexistent  # noqa: B018


def test_core_imports_no_ui_library():
    modules = [m.name for m in pkgutil.walk_packages(core.__path__, "core.") if m.name != "core.__main__"]
    code = (
        "import importlib, sys\n"
        f"for name in {modules!r}: importlib.import_module(name)\n"
        "ui = sorted(m for m in sys.modules if m.split('.')[0] in ('panel', 'holoviews', 'bokeh', 'param'))\n"
        "print(','.join(ui))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == ""


def test_command_line_starts_without_heavy_imports():
    code = ("import sys; from core.cli import build_parser; build_parser(); "
            "print(sorted(m for m in ('skimage', 'skfem', 'scipy.signal') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
