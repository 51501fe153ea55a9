# make run   -- create .venv if missing, install, run the baseline job (writes out/baseline/)
# make test  -- create .venv if missing, install, run the whole test suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run test venv clean

venv: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/hamsas modes configs/baseline.yaml
	$(BIN)/hamsas transmissibility configs/baseline.yaml
	$(BIN)/hamsas noise configs/baseline.yaml

# PYTHONDONTWRITEBYTECODE emptied: with it set (as in some containers) nothing is cached, so
# each xdist worker rewrote every test module's asserts again and each hamsas subprocess
# recompiled the package: the two workers' start-up took 13-14 s of CPU, 7.5-8 s with the
# caches (__pycache__/, ignored by git).
# Each test file's CPU (its own and its subprocesses'; on a shared machine wall time
# counts the other jobs): add --cpu-report (tests/cpu_report.py).
# OPENBLAS_NUM_THREADS=1: the two pytest workers take the two cores; BLAS threads of their
# own (hamsas limits them only around its solves) oversubscribed them, and every hamsas
# subprocess started a thread pool it did not use.
test: $(STAMP)
	$(BIN)/ruff check .
	OPENBLAS_NUM_THREADS=1 PYTHONDONTWRITEBYTECODE= MPLBACKEND=Agg $(BIN)/python -m pytest -n 2 --dist worksteal --durations=15

clean:
	rm -rf out $(VENV) *.egg-info
