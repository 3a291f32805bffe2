# Two commands: `make lab` opens the course, `make test` runs every test.
# Both create .venv and install exactly the lock (requirements/lock.txt, every file checked against its
# hash), then the package itself without dependencies; they are quick when everything is already
# installed (the stamp file tracks the lock and pyproject.toml).  `make lock` refreshes the lock.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
LOCK   := requirements/lock.txt

.PHONY: setup lock lab lab-here test newest release bench clean

setup: $(STAMP)

$(STAMP): $(LOCK) pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -c 'import sys; sys.exit(not (3, 11) <= sys.version_info[:2] <= (3, 13))' || \
		{ echo "PYTHON=$(PYTHON) is $$($(PYTHON) -V 2>&1); the course supports Python 3.11 to 3.13:" \
		       "run e.g. make $(MAKECMDGOALS) PYTHON=python3.12" >&2; exit 1; }
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --require-hashes --only-binary :all: -r $(LOCK)
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	@touch $(STAMP)

# The newest versions pyproject.toml allows, for every supported Python (3.11-3.13), with hashes;
# one version of each package for all of them where one fits (--fork-strategy fewest).
# The build backend (requirements/build.in) is locked too.
lock:
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet 'uv>=0.5'
	$(BIN)/uv pip compile pyproject.toml requirements/build.in --extra test --universal --python-version 3.11 \
		--fork-strategy fewest --generate-hashes --upgrade --no-python-downloads \
		--custom-compile-command 'make lock' -o $(LOCK)

# `make lab`: the course as a student needs it.  The server's root is the repository, so the lectures'
# links to ../exercises/ and ../solutions/ open; the first page is the welcome notebook; the settings
# defaults in jupyter/overrides.json switch off JupyterLab's news prompt and update check (read from the
# repository: nothing is written to the home folder).  nbgrader is the instructors' tool (`rlfd-teach release`
# and `grade` use it from Python), so its menus (formgrader, course list, create assignment) are hidden from
# students: jupyter/page_config.json disables its lab extension and NBGRADER_OFF its server extensions.
# tests/browser starts its server with these options.
NBGRADER_OFF := $(foreach part,formgrader validate_assignment assignment_list course_list,\
                  --ServerApp.jpserver_extensions=nbgrader.server_extensions.$(part)=False)
LAB_OPTIONS := '--ServerApp.root_dir=$(CURDIR)' --LabApp.default_url=/lab/tree/notebooks/00_welcome.ipynb \
               '--LabApp.app_settings_dir=$(CURDIR)/jupyter' $(NBGRADER_OFF)
# JupyterLab refuses to run as root unless told to (containers, CI machines).
ALLOW_ROOT := $(if $(filter 0,$(shell id -u)),--allow-root,)
lab: setup
	$(BIN)/jupyter lab $(LAB_OPTIONS) $(ALLOW_ROOT)

# The same course server from an environment of your own (conda: README), with its `jupyter` on PATH.
lab-here:
	jupyter lab $(LAB_OPTIONS) $(ALLOW_ROOT)

# Every test: unit, theory, reproduction (reduced scale), notebooks (nbval), grading, browser.
# --dist loadscope keeps each notebook's cells on one worker (one kernel per notebook).  Three workers for two
# cores: about a quarter of the suite's time is waiting, not computing (the grader's timeouts and sandboxes, the
# browser's round trips, Dask's killed workers), and a third worker computes meanwhile.
# nbval runs each notebook once, in the kernel rlfd-perturbed (tests/numeric_perturbation.py, written by
# conftest.py): this interpreter with numpy's highest SIMD targets off, an older OpenBLAS core and numba for a
# generic CPU, so every stored output is also proved to hold on other CPUs.
NBVAL := --nbval --nbval-kernel-name rlfd-perturbed --nbval-sanitize-with tests/nbval_sanitize.cfg
EVERY_TEST := -m pytest -n 3 --dist loadscope --durations=40 $(NBVAL) tests notebooks solutions
# The venv's bin first on PATH: tools the tests start by name (nbgrader runs `alembic`) are the locked ones.
test: setup
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/python $(EVERY_TEST)

# Every test against the newest versions pyproject.toml allows, without the lock, in a venv of its own
# (CI's weekly `newest` job).  It prints the versions it installed first.
NEWEST := .venv-newest
newest:
	rm -rf $(NEWEST)
	$(PYTHON) -m venv $(NEWEST)
	$(NEWEST)/bin/python -m pip install --quiet --upgrade pip
	$(NEWEST)/bin/python -m pip install --quiet --upgrade --upgrade-strategy eager -e '.[test]'
	$(NEWEST)/bin/python -m pip freeze --exclude-editable
	$(NEWEST)/bin/python $(EVERY_TEST)

release: setup
	$(BIN)/rlfd-teach release

bench: setup
	$(BIN)/rlfd-teach bench

clean:
	rm -rf $(VENV) $(NEWEST) .pytest_cache
