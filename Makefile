# subdivcert — the two commands a user needs are `make reproduce-tables` and `make test`.
# Every target creates .venv and installs the pinned dependencies on first use.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
JOBS   ?= 2

.PHONY: all install reproduce-tables test test-fast bench report verify-all ci-certificates clean

all: reproduce-tables

$(STAMP): requirements.txt requirements-dev.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m ipykernel install --user --name subdivcert-venv --display-name "subdivcert (.venv)" >/dev/null 2>&1 || true
	touch $(STAMP)

install: $(STAMP)

reproduce-tables: $(STAMP)
	$(PY) -m subdivcert reproduce --out generated --jobs $(JOBS)

test: $(STAMP)
	$(PY) -m pytest tests
	$(PY) -m pytest --nbval-lax -p no:cacheprovider notebooks

test-fast: $(STAMP)
	$(PY) -m pytest tests -m "not slow"

bench: $(STAMP)
	$(PY) benchmarks/run.py

report: $(STAMP)
	$(PY) -m subdivcert.report build/report.pdf

verify-all: $(STAMP)
	$(PY) -m subdivcert check --all generated

# regenerate into a temporary folder, re-prove, diff against generated/ (docs/ci.md);
# e.g. make ci-certificates CI_ARGS="--only core"
ci-certificates: $(STAMP)
	scripts/ci-certificates.sh --python $(PY) --jobs $(JOBS) $(CI_ARGS)

clean:
	rm -rf build .pytest_cache
