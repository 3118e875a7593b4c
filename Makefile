# hzd: every target installs what it needs first, so each is one command on a fresh machine.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# Exact versions of every package the tests ran with (docs/environment.md); `make lock` refreshes it.
LOCK   := requirements.lock
LOCK_VENV := .venv-lock

.PHONY: install lock test test-long demo bench clean

$(STAMP): pyproject.toml $(LOCK)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet -c $(LOCK) pip
	$(BIN)/pip install --quiet -c $(LOCK) -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

# The newest versions pyproject.toml allows, resolved in a fresh venv and frozen; run `make test` after.
lock:
	rm -rf $(LOCK_VENV)
	$(PYTHON) -m venv $(LOCK_VENV)
	$(LOCK_VENV)/bin/pip install --quiet --upgrade pip
	$(LOCK_VENV)/bin/pip install --quiet -e '.[test]'
	{ echo "# Made by 'make lock' with $$($(LOCK_VENV)/bin/python --version) on $$(uname -sm): pip freeze of a fresh venv."; \
	  $(LOCK_VENV)/bin/pip freeze --all --exclude-editable; } > $(LOCK).tmp
	mv $(LOCK).tmp $(LOCK)
	rm -rf $(LOCK_VENV)

# make test-long: the gait designs from scratch that take a minute or more (tests marked long).
test: $(STAMP)
	$(BIN)/lint-imports
	$(BIN)/python -m pytest -n 2 --dist loadgroup -m "not long"

test-long: $(STAMP)
	$(BIN)/python -m pytest -m long

demo: $(STAMP)
	$(BIN)/hzd run configs/default.yaml

bench: $(STAMP)
	$(BIN)/python bench/bench_pipeline.py
	$(BIN)/python bench/bench_robots.py
	$(BIN)/python bench/bench_sweep.py

clean:
	rm -rf out .pytest_cache $(LOCK_VENV)

.PHONY: reproduce-ames2011 reproduce-jiang2012 reproduce-zhao2016 reproduce-fast
reproduce-ames2011: $(STAMP)
	$(BIN)/hzd reproduce ames2011 -o out/reproduce/ames2011

reproduce-jiang2012: $(STAMP)
	$(BIN)/hzd reproduce jiang2012 -o out/reproduce/jiang2012

reproduce-zhao2016: $(STAMP)
	$(BIN)/hzd reproduce zhao2016 -o out/reproduce/zhao2016

reproduce-fast: $(STAMP)
	$(BIN)/hzd reproduce ames2011 --fast
	$(BIN)/hzd reproduce jiang2012 --fast
	$(BIN)/hzd reproduce zhao2016 --fast
