# `make test` builds everything from nothing: venv, packages, Debian's chromium, then the suite.
VENV   := .venv
PYTHON := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: test serve notebook venv chromium

# The linter first (ruff, configured in pyproject.toml); then the suite without a browser on both cores (a file's
# tests stay on one worker: its fixtures are shared), then the browser tests that only look, on both cores too (each
# worker serves its own app), and last those marked `timing` alone: a second worker's load would be theirs too.
test: venv chromium
	$(PYTHON) -m ruff check .
	$(PYTHON) -m pytest -n 2 --dist loadfile --ignore=tests/dashboard/browser
	$(PYTHON) -m pytest -n 2 --dist loadfile -m "not timing" tests/dashboard/browser
	$(PYTHON) -m pytest -m timing tests/dashboard/browser

# The designer's app on http://127.0.0.1:5006 (opens a browser where there is one).
serve: venv
	$(VENV)/bin/treadex serve --port 5006

# JupyterLab on http://127.0.0.1:8888 on the example notebooks (docs/notebook.md), in this venv's kernel.
notebook: venv
	$(PYTHON) -m pip install --quiet -c constraints.txt -e '.[notebook]'
	$(PYTHON) -m jupyter lab --ip 127.0.0.1 --notebook-dir docs/notebooks $$([ "$$(id -u)" = 0 ] && echo --allow-root)

venv: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	test -x $(PYTHON) || python3 -m venv $(VENV)
	$(PYTHON) -m pip install --quiet --upgrade pip
	$(PYTHON) -m pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

# Browser tests drive Debian's chromium; never `playwright install` (downloads fail here).
chromium:
	@test -x /usr/bin/chromium || { \
	  if [ "$$(id -u)" != 0 ]; then echo "chromium missing: run as root or apt-get install chromium" >&2; exit 1; fi; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium; }
