# Two commands set everything up: `make report` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: report test test-all lint bench full clean

# Reinstall only when the project metadata or the pinned versions change.
$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP)

report: $(STAMP)
	$(BIN)/lqbench run configs/quick.yaml --report-dir reports/quick --jobs 2

# Lint and the fast tests. pytest exits 5 when it collects nothing: not a failure here.
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/python -m pytest -q -m "not slow" || test $$? -eq 5

# Every test: `test`, then those marked slow (training, long sweeps). `make test test-all`
# runs each test once.
test-all: test
	$(BIN)/python -m pytest -q -m slow || test $$? -eq 5

lint: $(STAMP)
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

bench: $(STAMP)
	$(BIN)/lqbench bench

# The whole benchmark (hours; resumes where it stopped) -> reports/full/, and its summary
# into README.md
full: $(STAMP)
	$(BIN)/lqbench run configs/full.yaml --report-dir reports/full --readme README.md --jobs 2

clean:
	rm -rf $(VENV) runs
