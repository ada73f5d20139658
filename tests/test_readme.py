"""Every `$ treadex ...` line in the README runs as written."""

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = re.findall(r"^\$ (treadex .+)$", (ROOT / "README.md").read_text(), flags=re.M)


def test_readme_has_examples():
    assert any(c.startswith("treadex pressures") for c in COMMANDS)
    assert any(c.startswith("treadex wave-speed") for c in COMMANDS)


@pytest.mark.parametrize("command", COMMANDS)
def test_readme_command_runs(command, tmp_path):
    # Run in a scratch folder (outputs land there) that sees the repo's pattern library.
    os.symlink(ROOT / "patterns", tmp_path / "patterns")
    args = shlex.split(command)
    done = subprocess.run(
        [sys.executable, "-m", "core", *args[1:]], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr


SNIPPETS = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)


@pytest.mark.parametrize("snippet", SNIPPETS)
def test_readme_python_snippet_runs(snippet, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    exec(compile(snippet, "README.md", "exec"), {})
