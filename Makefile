# flexjac: every target works on a fresh clone with only Python, pip and gcc.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
MODEL  ?=
OUT    ?= out

.PHONY: install regenerate check-generated test bench demo lint mutation clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

# Re-derive everything in SymPy and rewrite generated/ (CasADi, C, manifest).
# MODEL=path/to/model.toml derives the model augmented with the effects it names.
regenerate: $(STAMP)
	$(PY) -m derive $(if $(MODEL),--model $(MODEL))

# Fails when generated/ is stale against derive/ (hash of the derivation sources).
check-generated: $(STAMP)
	$(PY) -m derive --check

test: $(STAMP)
	$(PY) -m derive --check
	$(PY) -m pytest -q

bench: $(STAMP)
	$(PY) -m flexjac.bench --out bench/results.json

lint: $(STAMP)
	$(VENV)/bin/ruff check src derive tests bench tools

# The project's own mutation check (tools/mutation.py): too slow for CI.
mutation: $(STAMP)
	$(PY) tools/mutation.py --json $(OUT)/mutation.json

demo: $(STAMP)
	$(PY) -m flexjac.demo --out $(OUT)

clean:
	rm -rf $(OUT) build *.egg-info
