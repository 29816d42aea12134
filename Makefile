PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test docs lint bench clean

$(BIN)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $@

demo: $(BIN)/.installed
	$(BIN)/semplan demo

test: $(BIN)/.installed
	$(BIN)/ruff check src tests benchmarks docs/hooks
	$(BIN)/mypy
	$(BIN)/pytest -q
	$(MAKE) docs

# the site, built strictly (a broken link, a missing API object or a bad page fails), into site/
docs: $(BIN)/.installed
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

bench: $(BIN)/.installed
	$(BIN)/python benchmarks/bench_lisp.py
	$(BIN)/python benchmarks/bench_interpret.py
	$(BIN)/python benchmarks/bench_projection.py
	$(BIN)/python benchmarks/bench_floor.py
	$(BIN)/python benchmarks/bench_corunning.py
	$(BIN)/python benchmarks/bench_speedup.py
	$(BIN)/python benchmarks/bench_cups.py
	$(BIN)/python benchmarks/bench_pipeline.py
	$(BIN)/python benchmarks/bench_language.py
	$(BIN)/python benchmarks/bench_reach.py
	$(BIN)/python benchmarks/bench_optimize.py

clean:
	rm -rf $(VENV) build site src/*.egg-info
