# One-command set-up: every target creates .venv at the repository root if needed.
PY ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-dev

.PHONY: setup demo test test-slow lint format bench bench-all scene-pictures clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e ".[dev,rl]"
	touch $(STAMP)

setup: $(STAMP)

## main job: optimise the step-ladder balance key pose; writes out/balance/*
demo: $(STAMP)
	$(BIN)/brlv-balance --out out/balance

## the test suite, one worker per core (pytest-xdist; files kept whole on one worker, so the
## plans a test file's fixtures cache are computed once); `.venv/bin/pytest -q` runs it serially
test: $(STAMP)
	$(BIN)/pytest -q -n auto --dist loadfile

## the slow tests: the long fuzz run of the env (1,000 random actions per id; ~15 min) and
## Talos' whole car entry planned with the connect check and executed in PyBullet (~6 min),
## Talos' 2-step step ladder (0.35 m, 1.0 x) planned and executed in PyBullet (~5 min)
test-slow: $(STAMP)
	BRLV_FUZZ_STEPS=1000 $(BIN)/pytest -q tests/test_env.py -k random_actions
	BRLV_SLOW=1 $(BIN)/pytest -q tests/test_car_entry_execution.py tests/test_step_ladder_execution.py

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: $(STAMP)
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

## speed benchmarks (print tables): the ladder balance; bench-all adds IK and execution
bench: $(STAMP)
	$(BIN)/python bench/bench_optimizer.py

bench-all: bench
	$(BIN)/python bench/bench_ik.py
	$(BIN)/python bench/bench_execution.py

## pictures of every scene with Talos in its start state (docs/img/scene_*.png)
scene-pictures: $(STAMP)
	$(BIN)/python -m scenes.pictures --out docs/img

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache *.egg-info
