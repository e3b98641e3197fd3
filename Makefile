# hevptm — the two entry points.  Both create .venv on first use.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
DEMO_OUT ?= results/demo

# the test suite runs on this many processes (pytest-xdist; one file per process at a time, so that a
# module's shared fixture, e.g. one real SUMO study, is computed once)
TEST_WORKERS ?= 2
TEX_PACKAGES := texlive-latex-base texlive-latex-recommended

.PHONY: demo test venv tex clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $@

venv: $(VENV)/.installed

demo: $(VENV)/.installed
	$(BIN)/hevptm demo --out $(DEMO_OUT)

# pdflatex for the test that compiles the LaTeX export (`make tex test`): installed from Debian's
# packages when missing and make runs as root (about 3.5 min of wall time, 45 s of CPU, on a 2-core
# machine at load 8-12, too much for `make test` alone); without pdflatex that test is reported as
# skipped
tex:
	@if ! command -v pdflatex >/dev/null 2>&1 && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "installing pdflatex ($(TEX_PACKAGES)) for the LaTeX export test"; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get install -y -qq --no-install-recommends $(TEX_PACKAGES) >/dev/null 2>&1 || \
	  { apt-get update -qq >/dev/null 2>&1 && \
	    apt-get install -y -qq --no-install-recommends $(TEX_PACKAGES) >/dev/null 2>&1; } || \
	  echo "could not install pdflatex: the LaTeX compile test will be skipped"; \
	fi

test: $(VENV)/.installed
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) --dist loadfile

clean:
	rm -rf $(VENV) results .pytest_cache
