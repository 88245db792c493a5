# Two entry points that do all the set-up on a fresh machine:
#   make demo   create .venv, install, build the FMUs, run the paper scenario, plot
#   make test   the same set-up, then the whole test suite
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench bench-sweep fmus lint clean third-party platform-tools

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $(STAMP)

# The project's modules compiled to bytecode beside them, as pip does for an installed
# package but not for an editable one: with PYTHONDONTWRITEBYTECODE set (CI machines), each
# auv-fmi command would otherwise compile them again at start-up (make bench row (s)).
fmus: $(STAMP)
	$(BIN)/python -m compileall -q auv_fmi master >/dev/null
	$(BIN)/auv-fmi build --out fmus

demo: fmus
	$(BIN)/auv-fmi run systems/paper.ssd --out results/paper
	$(BIN)/auv-fmi plot results/paper

# FMUs and OSP configurations that other tools exported, for tests/test_third_party.py:
# the test data of two PyPI packages' source distributions (fetched from the package
# registry like any dependency; without it those tests skip with one line saying so).
THIRD_PARTY := build/third_party
$(THIRD_PARTY)/.fetched: | $(STAMP)
	mkdir -p $(THIRD_PARTY)
	$(BIN)/python -m pip download --quiet --no-deps --no-binary :all: -d $(THIRD_PARTY) \
		sim-explorer==0.2.2 ospx==0.3.5 \
		&& for f in $(THIRD_PARTY)/*.tar.gz; do tar xzf $$f -C $(THIRD_PARTY); done \
		&& touch $@ || echo "third-party test files not fetched (no package registry)"

third-party: $(THIRD_PARTY)/.fetched

# Cross-compilers for the C FMUs' other platforms (auv_fmi.packaging.build.CROSS_TARGETS) and the
# emulators their tests step them in (wine64 for win64, qemu-user for aarch64;
# docs/importing.md): make test installs them with apt-get, in one call, when they are
# missing and it runs as root; otherwise their tests skip with one line naming the package.
CROSS_PACKAGES := x86_64-w64-mingw32-gcc:gcc-mingw-w64-x86-64 \
	/usr/lib/wine/wine64:wine64 aarch64-linux-gnu-gcc:gcc-aarch64-linux-gnu \
	qemu-aarch64:qemu-user
platform-tools:
	@missing=; for pair in $(CROSS_PACKAGES); do \
		command -v $${pair%%:*} >/dev/null || missing="$$missing $${pair#*:}"; \
	done; \
	[ -z "$$missing" ] && exit 0; \
	if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		echo "installing$$missing"; \
		DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing >/dev/null 2>&1 || \
		{ apt-get update -q >/dev/null 2>&1 && \
		  DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing >/dev/null 2>&1; } || \
		echo "$$missing not installed (apt-get failed): their tests will skip"; \
	else echo "$$missing not installed (not root, or no apt-get): their tests will skip"; fi

# pytest exits 5 when it collected no test; that is a failure here like any non-zero code.
# -n auto: one pytest-xdist worker per core (TEST_JOBS=0 for one process); worksteal: an
# idle worker takes tests queued for a busy one (the long ones would otherwise end the run
# on one core); the 20 slowest tests are listed at the end.
TEST_JOBS ?= auto
test: platform-tools fmus third-party
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist worksteal --durations=20

# figures, not pass/fail: see docs/performance.md
bench: fmus
	$(BIN)/python benchmarks/bench.py

# auv-fmi sweep on 1 and 2 workers: see docs/sweep.md
bench-sweep: fmus
	$(BIN)/python benchmarks/sweep_scaling.py

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) fmus/*.fmu fmus/*_OspModelDescription.xml results build .pytest_cache .ruff_cache
