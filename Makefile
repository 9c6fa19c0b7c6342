# frontwheel: `make` derives, audits and writes the report; `make test` sets up and runs every test.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
PIP    := $(VPY) -m pip --disable-pip-version-check -q

# What the installed package is built from: reinstall when any of it changes.
PKG_INPUTS := pyproject.toml setup.py $(wildcard generated/*) $(wildcard src/frontwheel/*.py) \
              $(wildcard csrc/*.c)

.PHONY: all derive check test bench clean

all: derive
	@echo "audit report: generated/AUDIT.md (machine-readable: generated/audit.json)"

$(VENV)/.created:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade "pip>=23" "setuptools>=64" wheel "numpy>=1.23"
	@touch $@

# Build-time tools only (SymPy pinned exactly, jinja2, mpmath).
$(VENV)/.derive-deps: $(VENV)/.created pyproject.toml
	$(PIP) install "sympy==1.14.0" "jinja2>=3.1" "mpmath>=1.3" "pytest>=7"
	@touch $@

# The package itself, with the C kernels compiled.
$(VENV)/.installed: $(VENV)/.derive-deps $(PKG_INPUTS)
	rm -rf build
	$(PIP) install --no-build-isolation --no-deps --force-reinstall .
	@touch $@

derive: $(VENV)/.derive-deps
	$(VPY) -m derive

check: $(VENV)/.derive-deps
	$(VPY) -m derive --check

test: $(VENV)/.installed
	$(VPY) -m derive --check
	$(VPY) -m pytest

bench: $(VENV)/.installed
	$(PIP) install "symengine>=0.11"
	$(VPY) bench/bench.py

clean:
	rm -rf build *.egg-info src/*.egg-info
