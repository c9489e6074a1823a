# flexjac: every target works on a fresh clone with only Python, pip and gcc.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
MODEL  ?=
OUT    ?= out
# What the compiled core is built from: a change rebuilds it (make install).  The files are
# csrc/extensions.json's (its bindings, their headers, its model folders), listed by its reader.
CORE   := setup.py pyproject.toml $(shell $(PYTHON) src/flexjac/csrc/extensions.py)
FAST_TESTS := tests/runtime/test_artifact.py tests/planar/test_inversion.py \
              tests/planar/test_jacobian.py tests/planar/test_limits.py \
              tests/planar/test_appendix.py tests/planar/test_rays.py tests/planar/test_control.py

.PHONY: install regenerate check-generated test test-fast test-wheel test-sanitize bench demo lint mutation mutation-sample coverage validate clean

install: $(STAMP)

# The editable install builds the compiled core (setup.py) in place; build dependencies come
# from the venv (--no-build-isolation), so nothing is fetched twice.
$(STAMP): $(CORE)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip 'setuptools>=77' 'numpy>=2.0'
	$(PY) -m pip install --quiet --no-build-isolation -e '.[dev]'
	@touch $(STAMP)

# Re-derive everything in SymPy and rewrite generated/ (C, decisions, CasADi, golden vectors,
# manifests), then rebuild the compiled core from it.
# MODEL=path/to/model.toml derives that model with its fitted effects folded in.
regenerate: $(STAMP)
	$(PY) -m derive $(if $(MODEL),--model $(MODEL))
	$(if $(MODEL),,$(MAKE) install)

# Fails when generated/ is stale against derive/ (hash of the derivation sources).
check-generated: $(STAMP)
	$(PY) -m derive --check

# The suite on both cores (pytest-xdist); a file's tests stay on one worker, so module fixtures
# are built once.  `make test PYTEST_JOBS=0` runs it in one process.
PYTEST_JOBS ?= 2
test: $(STAMP)
	$(PY) -m derive --check
	$(MAKE) lint
	$(PY) -m pytest -q $(if $(filter-out 0,$(PYTEST_JOBS)),-n $(PYTEST_JOBS) --dist loadfile)
	$(MAKE) test-wheel

# Under a minute: the derivation's facts, the artifact, the runtime's core promises.
test-fast: $(STAMP)
	$(PY) -m pytest -q $(FAST_TESTS)

# The wheel a user gets: built, installed into a fresh venv outside the tree, smoke-tested
# from another folder with no environment variable set (tests/support/wheel_smoke.py).
test-wheel: $(STAMP)
	$(PY) tests/support/wheel_smoke.py

# The fuzz test with every library built under ASan and UBSan (tests/support/fuzz_api.py).
SAN_PRELOAD = $(shell gcc -print-file-name=libasan.so) $(shell gcc -print-file-name=libubsan.so)
test-sanitize: $(STAMP)
	FLEXJAC_SANITIZE=1 FLEXJAC_CACHE_DIR=$(CURDIR)/build/sanitize-cache \
	LD_PRELOAD="$(SAN_PRELOAD)" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 $(PY) -m pytest -q tests/runtime/test_fuzz.py

bench: $(STAMP)
	$(PY) -m benchmarks --out bench/results.json

# ruff, and the import boundaries of pyproject.toml's [tool.importlinter] (docs/architecture.md)
lint: $(STAMP)
	$(VENV)/bin/ruff check src derive tests tools benchmarks
	cd src && ../$(VENV)/bin/lint-imports --config ../pyproject.toml --no-cache

# The project's own mutation check (tools/mutation.py): too slow for CI.
mutation: $(STAMP)
	$(PY) tools/mutation.py --json $(OUT)/mutation.json

# Branch coverage of src/flexjac and derive/ over what `make test` runs (docs/testing.md): the
# derivation's check, then the suite on both cores; coverage's subprocess patch measures the
# xdist workers and every Python child the tests start, each writing its own data file under
# build/coverage (COVERAGE_FILE, absolute: children run in other folders), combined at the end.
# Prints the uncovered branches per module; the html report goes to $(OUT)/coverage.  A failing
# test still gets its report (and fails the target).  Slow: ~4x `make test` on shared cores.
COV      := $(VENV)/bin/coverage
COV_DATA := $(CURDIR)/build/coverage/data
coverage: $(STAMP)
	rm -rf build/coverage $(OUT)/coverage && mkdir -p build/coverage
	COVERAGE_FILE=$(COV_DATA) $(COV) run -m derive --check
	COVERAGE_FILE=$(COV_DATA) $(COV) run -m pytest -q \
		$(if $(filter-out 0,$(PYTEST_JOBS)),-n $(PYTEST_JOBS) --dist loadfile); \
	status=$$?; \
	COVERAGE_FILE=$(COV_DATA) $(COV) combine --quiet && \
	COVERAGE_FILE=$(COV_DATA) $(COV) report --show-missing --skip-covered && \
	COVERAGE_FILE=$(COV_DATA) $(COV) json --quiet -o build/coverage/coverage.json && \
	$(PY) -c 'import json; t = json.load(open("build/coverage/coverage.json"))["totals"]; \
		print("branches covered: %d of %d = %.1f %%" % (t["covered_branches"], t["num_branches"], \
		t["percent_branches_covered"]))' && \
	COVERAGE_FILE=$(COV_DATA) $(COV) html --quiet -d $(OUT)/coverage && \
	echo "html report: $(OUT)/coverage/index.html" && exit $$status

# A seeded sample of cosmic-ray's mutants of src/flexjac/, each against the tests that run its
# line (tools/mutation_sample/, docs/testing.md): a coverage map of the suite, then the sample;
# over 40 min on a shared 2-core machine, not in CI.  MAP=out/mutation-sample/covmap.json
# reuses the map of an earlier run of the same source.
SEED ?= 28
SIZE ?= 300
MAP  ?=
mutation-sample: $(STAMP)
	$(PY) tools/mutation_sample/run.py --seed $(SEED) --size $(SIZE) $(if $(MAP),--map $(MAP)) \
	  --json $(OUT)/mutation-sample.json

# The outside check of the 3-D model and truth simulator against PyElastica (docs/validation.md):
# slow (~15 min on 2 cores), not in the test suite.
validate: $(STAMP)
	$(PY) -m pip install --quiet --no-build-isolation -e '.[validate]'
	$(PY) tools/validate_3d.py --out $(OUT)/validate

demo: $(STAMP)
	$(PY) -m flexjac.demo --out $(OUT)

clean:
	rm -rf $(OUT) build dist *.egg-info src/flexjac/*.so
