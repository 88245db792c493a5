# Two entry points that do all the set-up on a fresh machine:
#   make demo   create .venv, install, build the FMUs, run the paper scenario, plot
#   make test   the same set-up, then the whole test suite
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench bench-sweep fmus lint clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $(STAMP)

fmus: $(STAMP)
	$(BIN)/auv-fmi build --out fmus

demo: fmus
	$(BIN)/auv-fmi run systems/paper.ssd --out results/paper
	$(BIN)/auv-fmi plot results/paper

# pytest exits 5 when it collected no test; that is a failure here like any non-zero code.
test: fmus
	$(BIN)/ruff check .
	$(BIN)/python -m pytest

# figures, not pass/fail: see docs/performance.md
bench: fmus
	$(BIN)/python benchmarks/bench.py

# auv-fmi sweep on 1 and 2 workers: see docs/sweep.md
bench-sweep: fmus
	$(BIN)/python benchmarks/sweep_scaling.py

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) fmus/*.fmu results .pytest_cache .ruff_cache
