# hzd: every target installs what it needs first, so each is one command on a fresh machine.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: install test demo bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(BIN)/lint-imports
	$(BIN)/python -m pytest -n 2

demo: $(STAMP)
	$(BIN)/hzd run configs/default.yaml

bench: $(STAMP)
	$(BIN)/python bench/bench_pipeline.py
	$(BIN)/python bench/bench_robots.py
	$(BIN)/python bench/bench_sweep.py

clean:
	rm -rf out .pytest_cache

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
