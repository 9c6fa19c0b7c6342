# frontwheel: `make` derives, audits and writes the report; `make test` sets up and runs every test.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
PIP    := $(VPY) -m pip --disable-pip-version-check -q

# What the installed package is built from: reinstall when any of it changes.
PKG_INPUTS := pyproject.toml setup.py $(wildcard generated/*) $(wildcard src/frontwheel/*.py src/frontwheel/io/*.py) \
              $(wildcard src/frontwheel/data/chrono/*) \
              $(wildcard csrc/*.c)

.PHONY: all derive figures check test test-dispatch bench clean FORCE

all: derive figures
	@echo "audit report: generated/AUDIT.md (machine-readable: generated/audit.json); figures: docs/*.png"

$(VENV)/.created:
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --upgrade "pip>=23" "setuptools>=77" wheel "numpy>=1.23"
	@touch $@

# Build-time and test tools only (SymPy pinned exactly, jinja2, mpmath; matplotlib pinned exactly for the
# figures, so that docs/*.png are byte-identical between runs and machines; dask, an optional extra, for its tests;
# MuJoCo pinned exactly, the independent engine of reference/ the motion is checked against; SciPy, the integrator
# of tests/test_eom.py's development checks of the motion).
$(VENV)/.derive-deps: $(VENV)/.created pyproject.toml
	$(PIP) install "sympy==1.14.0" "jinja2>=3.1" "mpmath>=1.3" "pytest>=7" "matplotlib==3.10.8" "dask[array]>=2024.1" \
	    "mujoco==3.14.0" "scipy>=1.9"
	@touch $@

# The C build's extra flags (FRONTWHEEL_CFLAGS, e.g. -DFW_NO_CLONES -march=x86-64-v3, read by setup.py): the
# package is rebuilt when they change.
$(VENV)/.cflags: FORCE | $(VENV)/.created
	@printf '%s\n' '$(FRONTWHEEL_CFLAGS)' | cmp -s - $@ || printf '%s\n' '$(FRONTWHEEL_CFLAGS)' > $@

# The package itself, with the C kernels compiled.
$(VENV)/.installed: $(VENV)/.derive-deps $(VENV)/.cflags $(PKG_INPUTS)
	rm -rf build
	$(PIP) install --no-build-isolation --no-deps --force-reinstall .
	@touch $@

derive: $(VENV)/.derive-deps
	$(VPY) -m derive

# The paper's Figs. 6-10, 12, 13 redrawn on the Chrono Sedan, from the installed kernels.
figures: $(VENV)/.installed
	$(VPY) docs/figures.py

check: $(VENV)/.derive-deps
	$(VPY) -m derive --check

# Freshness is one of the tests (tests/test_generated.py, on the session's one derivation): a stale
# generated/ fails it with "run `make derive`".
test: $(VENV)/.installed
	$(VPY) -m pytest

# The suite at each of NumPy's SIMD levels this CPU has, and against each of the C runtime's targets built alone.
test-dispatch: $(VENV)/.installed
	.ci/dispatch

bench: $(VENV)/.installed
	$(PIP) install "symengine>=0.11" "scipy>=1.9"
	$(VPY) bench/bench.py

clean:
	rm -rf build *.egg-info src/*.egg-info
