# subdivcert — the two commands a user needs are `make reproduce-tables` and `make test`.
# Every target creates .venv and installs the pinned dependencies on first use.
# The Jupyter kernel "subdivcert (.venv)" is installed inside .venv (--sys-prefix), never in your home directory.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
JOBS   ?= 2

KERNEL := subdivcert

.PHONY: all install reproduce-tables test test-fast doctest notebook bench report verify-all ci-certificates clean

all: reproduce-tables

$(STAMP): requirements.txt requirements-dev.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m ipykernel install --sys-prefix --name $(KERNEL) --display-name "subdivcert (.venv)" >/dev/null
	@echo "installed .venv and the Jupyter kernel '$(KERNEL)' inside .venv/share/jupyter (nothing in your home directory)"
	touch $(STAMP)

install: $(STAMP)

reproduce-tables: $(STAMP)
	$(PY) -m subdivcert reproduce --out generated --jobs $(JOBS)

test: $(STAMP)
	$(PY) -m pytest tests
	$(MAKE) --no-print-directory doctest
	$(PY) -m pytest --nbval-lax --nbval-kernel-name $(KERNEL) -p no:cacheprovider notebooks

test-fast: $(STAMP)
	$(PY) -m pytest tests -m "not slow"

# the examples in the docstrings (the Python API's are its documentation)
doctest: $(STAMP)
	$(PY) -m pytest --doctest-modules -p no:cacheprovider src/subdivcert \
	  --ignore=src/subdivcert/__main__.py --ignore=src/subdivcert/checker/__main__.py

# JupyterLab from .venv, on notebooks/, with the project's kernel (installed inside .venv)
notebook: $(STAMP)
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks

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
