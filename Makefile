# Taga's walker on ODE. `make` builds build/taga; `make test` installs what is missing, builds
# and runs every test; `make report` runs the whole pipeline. See README.md.

SHELL := /bin/bash
# gcc unless CC is given (make's own default, `cc`, would win over `CC ?= gcc`)
ifeq ($(origin CC),default)
CC := gcc
endif
BUILD ?= build
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python

# Debian packages the build, the tests and the report need (the compiler and make too, for a
# bare machine: there, `apt-get install make` first, see README "Set-up").
APT_PACKAGES := gcc libc6-dev make pkg-config libode-dev libyaml-dev libjansson-dev libsundials-dev libssl-dev \
                poppler-utils libpango-1.0-0 libpangoft2-1.0-0 fonts-dejavu-core python3-venv util-linux
PKGS := ode yaml-0.1 jansson libcrypto
# What only the tests need: headless Chromium, in which tests/test_player.py plays the report's
# animations (installed by `make test`, as `make deps` installs the above).
TEST_APT := chromium
SUNDIALS_LIBS := -lsundials_cvode -lsundials_nvecserial -lsundials_sunlinsoldense -lsundials_sunmatrixdense

SRC := $(wildcard c/*.c)
HDR := $(wildcard include/*.h)
LIB_SRC := $(filter-out c/main.c,$(SRC))
TEST_SRC := $(wildcard tests/c/*.c)

# Evaluated when a recipe runs, after `deps` has installed the packages.
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
PKG_LIBS = $(shell pkg-config --libs $(PKGS)) $(SUNDIALS_LIBS) -lm
# The version: VERSION, the hash of the sources and that of the build's identity (BUILD_ID: the
# compiler and its version, the flags, ODE's and SUNDIALS' versions), so that a state or a cached
# summary of one build (an OPT="-O2 -ffast-math" one: its traces differ from 1e-9 on) is not taken
# for another's. `taga --version` shows the identity itself, summary.json has it as "build".
VERSION = $(shell cat VERSION)+$(shell cat $(SRC) $(HDR) | sha256sum | cut -c1-12).$(shell sha256sum < $(BUILD_ID) | cut -c1-8)
ODE_VERSION = $(shell pkg-config --modversion ode)
SUNDIALS_VERSION = $(shell sed -n 's/^#define SUNDIALS_VERSION "\(.*\)"/\1/p' /usr/include/sundials/sundials_config.h)

WARN := -Wall -Wextra -Werror
OPT ?= -O2
SAN :=
# more pytest options for `make test` and `make test-fast` (e.g. PYTEST_ARGS=--durations=10)
PYTEST_ARGS ?=
# CFLAGS: more compiler flags, after the project's own (make CFLAGS=-g); part of the build's identity
CFLAGS ?=
CFLAGS_ALL = -std=c11 $(OPT) $(WARN) $(SAN) -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Iinclude $(PKG_CFLAGS) $(CFLAGS) -MMD -MP
# $(call argq,TEXT): TEXT quoted for the shell; $(call cq,TEXT): as a C string literal, quoted.
argq = '$(subst ','\'',$(1))'
cq = $(call argq,"$(subst ",\",$(subst \,\\,$(1)))")
# The make variables that reach a shell, refused (exit 2, before anything runs) when they hold a
# character the shell reads, and quoted with argq where they are used: paths, numbers, a list
# of options. (CC, OPT, SAN, CFLAGS and PYTEST_ARGS are words for the compiler and pytest, given
# to the shell as they are, as make's own CFLAGS is.)
ARG_PATHS := BUILD PYTHON MODEL RUN CALIBRATION CAL_APPLY KEEP REF
ARG_NUMBERS := EVERY LAST FROM AT AFTER FUZZ_S FUZZ_SEED TEST_JOBS
argcheck = $(shell sh pipeline/checkargs.sh $(1) $(foreach v,$(2),$(if $($(v)),$(call argq,$(v)=$($(v))))))
ARGS_ERROR := $(call argcheck,paths,$(ARG_PATHS))$(call argcheck,numbers,$(ARG_NUMBERS))$(call argcheck,words,CAL_ARGS)
$(if $(ARGS_ERROR),$(error $(ARGS_ERROR)))
BUILD_ID := $(BUILD)/build-id
BUILD_TEXT = $(shell $(CC) --version 2>/dev/null | head -n 1); $(filter-out -MMD -MP,$(CFLAGS_ALL)); \
             ODE $(ODE_VERSION); SUNDIALS $(SUNDIALS_VERSION)

OBJ := $(SRC:c/%.c=$(BUILD)/obj/%.o)
LIB_OBJ := $(LIB_SRC:c/%.c=$(BUILD)/obj/%.o)
TEST_OBJ := $(TEST_SRC:tests/c/%.c=$(BUILD)/obj/tests/%.o)
DEPS_STAMP := $(BUILD)/.deps-system

.PHONY: lock functions lint all build deps deps-system deps-python test test-fast test-c asan fuzz clean help calibrate stick gait bench report regress unlock bench-report \
        params-doc

all: build

help:
	@echo "make, make all, make build   build build/taga (make build-id-check, run by it: rewrites BUILD/build-id when"
	@echo "                the build's identity changes: CC, OPT, SAN, CFLAGS, a library's version)"
	@echo "make help       this list"
	@echo "make [BUILD=DIR] [CC=gcc] [OPT=-O2] [CFLAGS=...]   build DIR/taga (default build/); every target takes BUILD;"
	@echo "                CFLAGS: more compiler flags, after the project's own"
	@echo "make test [TEST_JOBS=2] [PYTEST_ARGS=...]   install what is missing, build, run the C unit tests and"
	@echo "                pytest (on TEST_JOBS workers)"
	@echo "make test-fast [PYTEST_ARGS=...]   the C unit tests and pytest -m 'not slow' (the edit-compile-test loop)"
	@echo "make test-c     the C unit tests alone (build/test_units)"
	@echo "make lint       gcc -fanalyzer on c/ (findings are errors), no call cycle between its modules, ruff on the Python,"
	@echo "                its imports layered and without cycles (lint-imports, pyproject.toml), mypy on pipeline/"
	@echo "                and report/, and params/REFERENCE.md against the binary's output"
	@echo "make params-doc  write params/REFERENCE.md, every parameter key, from the reader's own tables"
	@echo "make asan       the same under AddressSanitizer and UndefinedBehaviorSanitizer"
	@echo "make fuzz [FUZZ_S=60] [FUZZ_SEED=1]   libFuzzer on the parameter reader, then on state files, for FUZZ_S"
	@echo "                seconds each (tests/fuzz)"
	@echo "make deps [PYTHON=python3]   install missing Debian packages and the Python environment (.venv)"
	@echo "make deps-system   the Debian packages alone;  make deps-python   the Python environment alone (.venv)"
	@echo "make lock      remake requirements.lock (the runtime set, pinned) from requirements.txt"
	@echo "make calibrate  CMA-ES calibration of the 1995 walker (CALIBRATION=params/archive/calibration/taga1995-human-5.free.yaml,"
	@echo "                CAL_ARGS='--until GEN' ends the search at a generation; see --help of pipeline.taga.calibration.calibrate;"
	@echo "                the best of the folder searched (--out DIR in CAL_ARGS) is DIR/best.yaml, and goes to"
	@echo "                CAL_APPLY=FILE when given)"
	@echo "make stick RUN=DIR [EVERY=0.09]   stick figure of a run (DIR/stick.png)"
	@echo "make gait RUN=DIR [LAST=N] [FROM=T]   gait card of a run against human walking (DIR/gait.json, DIR/gait.png)"
	@echo "make functions MODEL=FILE [AT=10] [AFTER=30]   function checks: knockouts from steady walking and the"
	@echo "                controllers' shares of stance extensor torque and positive work (runs/functions/)"
	@echo "make bench [REF=OLD_TAGA] [BENCH='simulator costs tests']   speed of each model, what the tests once"
	@echo "                asserted about cost, the test suite's time (bench/RESULTS.md); REF: side by side with another build"
	@echo "make bench-report [CORES=N] [KEEP=DIR]   wall time of make report from empty (bench/RESULTS.md)"
	@echo "make report [CORES=N] [QUICK=1] [RESULTS=DIR] [MODEL=FILE]   the pipeline and the report (DIR/report/);"
	@echo "                MODEL: the walker every experiment runs on (default: the walker params/walker.yaml names)"
	@echo "make regress [UPDATE=1]   every experiment's numbers and every claim's verdict against pipeline/regress/baseline.yaml"
	@echo "make unlock [QUICK=1] [RESULTS=DIR]   remove Snakemake's lock after a hard kill"
	@echo "make clean      remove build/"

build: $(BUILD)/taga

# ---- set-up -----------------------------------------------------------------------------
deps: deps-system deps-python

# $(call apt_install,WHO,PACKAGES): install the Debian packages that are missing, showing their
# names and then apt's own output (with sudo when not root).
define apt_install
	@missing=""; for p in $(2); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make $(1): installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y $$missing \
	    || { echo "make $(1): apt-get failed; install by hand:$$missing" >&2; exit 1; }; \
	fi
endef

deps-system: $(DEPS_STAMP)

$(DEPS_STAMP): Makefile
	$(call apt_install,deps,$(APT_PACKAGES))
	@mkdir -p $(BUILD) && touch $@

deps-python: $(VENV)/.installed

# The runtime's packages, the tests' and the Slurm executor's, each file pinned, the runtime's
# whole set locked (requirements.lock, as constraints); then this checkout as the package
# taga-walker (pyproject.toml), editable, so that `import pipeline.taga` and `import report`
# need no sys.path edit anywhere. In setuptools' compat mode: the checkout's path in a .pth
# file; the default mode's import finder cost about 15 ms of CPU at every start of Python in the
# venv (measured 2026-12-22), and the tests and the pipeline start hundreds.
REQUIREMENTS := requirements.txt requirements-test.txt requirements-cluster.txt
$(VENV)/.installed: $(REQUIREMENTS) requirements.lock pyproject.toml | $(DEPS_STAMP)
	@[ -x $(PY) ] || { echo "make deps: creating $(VENV) ($(PYTHON) -m venv)"; $(PYTHON) -m venv $(VENV); }
	@echo "make deps: installing Python packages into $(VENV) ($(REQUIREMENTS), constrained by requirements.lock):" \
	  $$(sed -e 's/#.*//' $(REQUIREMENTS) | tr -s ' \n' ' ')
	@$(PY) -m pip install --disable-pip-version-check -c requirements.lock $(addprefix -r ,$(REQUIREMENTS))
	@echo "make deps: installing this checkout into $(VENV) (pip install -e ., pyproject.toml)"
	@$(PY) -m pip install --disable-pip-version-check --quiet --no-deps -e . --config-settings editable_mode=compat
	@touch $@

# requirements.lock remade: requirements.txt installed into a fresh venv, and what it holds then.
lock:
	@rm -rf $(BUILD)/lock-venv && $(PYTHON) -m venv $(BUILD)/lock-venv
	$(BUILD)/lock-venv/bin/pip install --disable-pip-version-check --quiet -r requirements.txt
	@{ sed -n '1,/^# `make lock`/p' requirements.lock; \
	   $(BUILD)/lock-venv/bin/pip freeze --all | grep -v -E '^(pip|setuptools)=='; } > requirements.lock.part && \
	  mv requirements.lock.part requirements.lock && rm -rf $(BUILD)/lock-venv && echo "make lock: requirements.lock"

# ---- build ------------------------------------------------------------------------------
# The build's identity, rewritten only when it changes (CC, OPT, SAN, a library's version): every
# object depends on it, so that another OPT in the same BUILD rebuilds all, not a mix of both.
$(BUILD_ID): build-id-check | $(DEPS_STAMP)
	@mkdir -p $(dir $@)
	@printf '%s\n' $(call argq,$(BUILD_TEXT)) | cmp -s - $@ 2>/dev/null || printf '%s\n' $(call argq,$(BUILD_TEXT)) > $@

.PHONY: build-id-check
build-id-check:

$(BUILD)/obj/%.o: c/%.c $(BUILD_ID) | $(DEPS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -c $< -o $@

$(BUILD)/obj/main.o: c/main.c $(SRC) $(HDR) VERSION $(BUILD_ID) | $(DEPS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -DTAGA_VERSION='"$(VERSION)"' -DTAGA_ODE_VERSION='"$(ODE_VERSION)"' \
	  -DTAGA_SUNDIALS_VERSION='"$(SUNDIALS_VERSION)"' -DTAGA_BUILD=$(call cq,$(shell cat $(BUILD_ID))) -c $< -o $@

$(BUILD)/obj/tests/%.o: tests/c/%.c $(BUILD_ID) | $(DEPS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -Itests/c -c $< -o $@

$(BUILD)/taga: $(OBJ)
	$(CC) $(SAN) $^ -o $@ $(PKG_LIBS)

$(BUILD)/test_units: $(LIB_OBJ) $(TEST_OBJ)
	$(CC) $(SAN) $^ -o $@ $(PKG_LIBS)

-include $(OBJ:.o=.d) $(TEST_OBJ:.o=.d)

# ---- tests ------------------------------------------------------------------------------
# pytest on TEST_JOBS workers (pytest-xdist), a test file per worker at a time: a file's module
# fixtures are made once (tests/conftest.py); TEST_JOBS=0 runs it in this process.
TEST_JOBS ?= 2
test: deps build $(BUILD)/test_units
	$(call apt_install,test,$(TEST_APT))
	$(BUILD)/test_units
	TAGA_BIN=$(call argq,$(abspath $(BUILD)/taga)) $(PY) -m pytest -q -n $(TEST_JOBS) --dist loadfile --no-loadscope-reorder \
	  $(PYTEST_ARGS) tests

# The edit-compile-test loop: the C unit tests (TAGA_UNITS_FAST=1: a sixth of fmt_g9's 6 million
# random values, 0.7 s of its 4), the parser and hardening tests, the pipeline's
# logic and short runs of each walker; pytest without the tests marked slow (the pipeline, the
# CMA-ES searches, the snapshot splits, the long walks, the figures and the players in chromium,
# the README's examples run as written), so it needs no chromium.
test-fast: deps build $(BUILD)/test_units
	TAGA_UNITS_FAST=1 $(BUILD)/test_units
	TAGA_BIN=$(call argq,$(abspath $(BUILD)/taga)) $(PY) -m pytest -q -m "not slow" $(PYTEST_ARGS) tests

test-c: $(BUILD)/test_units
	$(BUILD)/test_units

# The simulator's sources under gcc's static analyzer (-fanalyzer, every finding an error), the
# module graph without cycles (tests/lint/cycles.py, from the symbols of the objects), ruff on the
# Python (ruff.toml), the Python's imports against pyproject.toml's contracts (import-linter:
# its layers import only downwards, no circle among the modules of a package), and mypy on
# pipeline/ and report/ (pyproject.toml, [tool.mypy]).
PY_SOURCES := pipeline report tests bench
lint: deps
	$(MAKE) BUILD=build/lint OPT="-O1 -fanalyzer" build/lint/taga
	$(PY) tests/lint/cycles.py build/lint/obj
	@build/lint/taga params-reference | diff -u $(PARAMS_DOC) - > build/lint/params-doc.diff || \
	  { cat build/lint/params-doc.diff; echo "make lint: $(PARAMS_DOC) is not what the reader's tables give: make params-doc" >&2; exit 1; }
	$(VENV)/bin/ruff check $(PY_SOURCES)
	$(VENV)/bin/lint-imports --no-cache
	$(VENV)/bin/mypy

# The parameter-file reference, written by the binary from the reader's own tables (c/paramsdoc.c);
# `make lint` fails when the checked-in file differs from what the binary prints.
PARAMS_DOC := params/REFERENCE.md
params-doc: build
	$(BUILD)/taga params-reference > $(PARAMS_DOC).part && mv $(PARAMS_DOC).part $(PARAMS_DOC)

asan: deps
	$(MAKE) BUILD=build/asan OPT="-O1 -g" SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
	  build/asan/taga build/asan/test_units
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 build/asan/test_units
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 TAGA_BIN=$(abspath build/asan/taga) TAGA_SANITIZED=1 \
	  $(PY) -m pytest -q tests

# ---- fuzzing ------------------------------------------------------------------------------
# libFuzzer (Debian's clang) under ASan and UBSan on two targets, each for FUZZ_S seconds:
# fuzz_params, the YAML tree builder, --set parsing and the parameter binding, then the model
# built in ODE (tests/fuzz/fuzz_params.c), seeded with every file in params/; and fuzz_state,
# the loading of a state file, re-sealed after each change as anyone who can write one can
# (tests/fuzz/fuzz_state.c), seeded with states the target writes of its own run. The library
# objects are built with clang into build/fuzz. The inputs in tests/fuzz/regress/ and
# tests/fuzz/regress-state/ (crashes found and fixed) are replayed first; a new crash stops the
# run and is left as build/fuzz/crash-* (once fixed, copy it to the target's regress folder).
FUZZ_S ?= 60
# The fuzzer's random seed: fixed, so that CI's run on a clean clone (an empty corpus) is a
# prefix of the same sequence as a longer run here; FUZZ_SEED=0 draws one.
FUZZ_SEED ?= 1
FUZZ_APT := clang libclang-rt-dev
FUZZ_BUILD := build/fuzz
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
            LSAN_OPTIONS=suppressions=$(abspath tests/fuzz/lsan.supp)
FUZZ_OPTS = -max_total_time=$(FUZZ_S) -seed=$(FUZZ_SEED) -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
            -artifact_prefix=$(FUZZ_BUILD)/
fuzz: deps
	$(call apt_install,fuzz,$(FUZZ_APT))
	$(MAKE) BUILD=$(FUZZ_BUILD) CC=clang OPT="-O1 -g" SAN="$(FUZZ_SAN) -fsanitize=fuzzer-no-link" \
	  $(FUZZ_BUILD)/fuzz_params $(FUZZ_BUILD)/fuzz_state
	@rm -rf $(FUZZ_BUILD)/seeds $(FUZZ_BUILD)/state-seeds && mkdir -p $(FUZZ_BUILD)/seeds $(FUZZ_BUILD)/corpus \
	  $(FUZZ_BUILD)/state-seeds $(FUZZ_BUILD)/state-corpus
	@find params -type f | while read -r f; do cp "$$f" "$(FUZZ_BUILD)/seeds/$$(echo "$$f" | tr / _)"; done
	$(FUZZ_ENV) $(FUZZ_BUILD)/fuzz_params tests/fuzz/regress/*
	$(FUZZ_ENV) $(FUZZ_BUILD)/fuzz_params $(FUZZ_OPTS) -max_len=65536 $(FUZZ_BUILD)/corpus $(FUZZ_BUILD)/seeds
	$(FUZZ_ENV) TAGA_FUZZ_STATE_SEEDS=$(FUZZ_BUILD)/state-seeds $(FUZZ_BUILD)/fuzz_state tests/fuzz/regress-state/*
	$(FUZZ_ENV) $(FUZZ_BUILD)/fuzz_state $(FUZZ_OPTS) -max_len=262144 $(FUZZ_BUILD)/state-corpus $(FUZZ_BUILD)/state-seeds

$(BUILD)/fuzz_params: $(LIB_OBJ) tests/fuzz/fuzz_params.c | $(DEPS_STAMP)
	$(CC) $(CFLAGS_ALL) -fsanitize=fuzzer $(LIB_OBJ) tests/fuzz/fuzz_params.c -o $@ $(PKG_LIBS)

$(BUILD)/fuzz_state: $(LIB_OBJ) tests/fuzz/fuzz_state.c | $(DEPS_STAMP)
	$(CC) $(CFLAGS_ALL) -fsanitize=fuzzer $(LIB_OBJ) tests/fuzz/fuzz_state.c -o $@ $(PKG_LIBS)

# The simulator of this BUILD, for the pipeline and the calibration (pipeline/taga/client/runner.py).
TAGA_ENV = TAGA_BIN=$(call argq,$(abspath $(BUILD)/taga))
# An exclusive lock on a results folder for the recipe's whole life (flock(1) of util-linux,
# on fd 9, which every process the recipe starts inherits): a second `make report`, `regress`
# or `calibrate` on the same folder stops at once instead of running the same jobs.
# (Snakemake's own lock cannot do it: any Snakemake of the checkout that finishes removes
# .snakemake/locks.) $(1) is the folder.
LOCK = mkdir -p "$(1)" && exec 9>"$(1)/.lock" && flock -n 9 || { echo "make $@: $(1) is in use by another make report, regress or calibrate (it holds $(1)/.lock); wait for it to end, or use another folder" >&2; exit 1; }
# Before Snakemake: remove the summaries that fail their check (pipeline/taga/run/validate.py), so they are rerun.
PURGE = $(TAGA_ENV) $(PY) -m pipeline.taga.run.validate purge --results $(call argq,$(RESULTS)) --quick $(QUICK) \
        $(if $(MODEL),--model $(call argq,$(MODEL)))
# What the purge removed (and earlier purges, until made again: $(RESULTS)/.purged) is forced, so
# that Snakemake makes it and what depends on it again: alone it does not remake a missing file
# that no job it must run needs ("Nothing to be done"). After Snakemake, what exists is dropped.
FORCE = $$(test -s $(call argq,$(RESULTS)/.purged) && echo --forcerun $$(cat $(call argq,$(RESULTS)/.purged)))
SETTLED = $(PY) -m pipeline.taga.run.validate settled --results $(call argq,$(RESULTS)) --quick $(QUICK)

# ---- calibration, figures, benchmarks --------------------------------------------------
CALIBRATION ?= params/archive/calibration/taga1995-human-5.free.yaml
CAL_ARGS ?=
CAL_APPLY ?=
# The search (its best in DIR/best.yaml, DIR the --out of CAL_ARGS, else the default), then, when
# CAL_APPLY is given, --apply of the same folder to that file. A shipped walker is self-contained:
# `build/taga resolve` of the best, as params/models/taga1995-human-card.yaml was made.
calibrate: deps build
	@out=results/calibration/$$(basename $(call argq,$(CALIBRATION)) | cut -d. -f1); set -- $(CAL_ARGS); \
	while [ $$# -gt 0 ]; do case "$$1" in --out) out="$$2"; shift;; --out=*) out="$${1#--out=}";; esac; shift; done; \
	$(call LOCK,$$out); \
	echo "$(PY) -m pipeline.taga.calibration.calibrate $(CALIBRATION) $(CAL_ARGS)"; \
	$(TAGA_ENV) $(PY) -m pipeline.taga.calibration.calibrate $(call argq,$(CALIBRATION)) $(CAL_ARGS) && \
	if [ -n $(call argq,$(CAL_APPLY)) ]; then \
	echo "$(PY) -m pipeline.taga.calibration.calibrate $(CALIBRATION) --out $$out --apply $(CAL_APPLY)" && \
	$(TAGA_ENV) $(PY) -m pipeline.taga.calibration.calibrate $(call argq,$(CALIBRATION)) --out "$$out" --apply $(call argq,$(CAL_APPLY)); fi

EVERY ?= 0.09
stick: deps
	@[ -n "$(RUN)" ] || { echo "usage: make stick RUN=DIR [EVERY=0.09]" >&2; exit 2; }
	$(PY) -m report.stick $(call argq,$(RUN)) --every $(call argq,$(EVERY))

gait: deps
	@[ -n "$(RUN)" ] || { echo "usage: make gait RUN=DIR [LAST=N] [FROM=T]" >&2; exit 2; }
	$(PY) -m pipeline.taga.analysis.gait $(call argq,$(RUN)) $(if $(LAST),--last $(call argq,$(LAST))) \
	  $(if $(FROM),--from $(call argq,$(FROM)))

functions: deps build
	@[ -n "$(MODEL)" ] || { echo "usage: make functions MODEL=params/models/X.yaml [AT=10] [AFTER=30]" >&2; exit 2; }
	$(TAGA_ENV) $(PY) -m pipeline.taga.analysis.functions $(call argq,$(MODEL)) $(if $(AT),--at $(call argq,$(AT))) \
	  $(if $(AFTER),--after $(call argq,$(AFTER))) --taga $(call argq,$(abspath $(BUILD)/taga))

# BENCH: which sections of bench/RESULTS.md to measure (the simulator's speed, what the tests once
# asserted about cost, the test suite's own time); `make bench BENCH=tests` for one.
BENCH ?= simulator costs tests
bench: deps build
	$(if $(filter simulator,$(BENCH)),$(PY) bench/bench.py $(if $(REF),--ref $(call argq,$(REF))))
	$(if $(filter costs,$(BENCH)),$(PY) bench/bench.py --costs)
	$(if $(filter tests,$(BENCH)),$(PY) bench/bench.py --tests)

bench-report: deps build
	$(PY) bench/bench.py --report --quick --cores $(CORES) $(if $(KEEP),--results $(call argq,$(KEEP)))

# ---- pipeline, report, regression -----------------------------------------------------
CORES ?= 2
QUICK ?= 0
RESULTS ?= results
SNAKEMAKE = $(VENV)/bin/snakemake -s pipeline/Snakefile
# Snakemake's "N of M steps" with a total that only grows and the time left (pipeline/taga/progress.py)
PROGRESS = $(PY) -m pipeline.taga.progress --
# RESULTS and CORES checked as make reads this file, before anything runs (the build, the lock's
# mkdir, Snakemake): RESULTS=/ wrote the pipeline's folders into the root, CORES=0 hung Snakemake
# past SIGTERM. pipeline/checkargs.sh says what is wrong and what is allowed.
# RESULTS is refused outside A-Z a-z 0-9 . _ / + - and in a system or source folder (and quoted
# where used); QUICK is 0 or 1.
ifneq ($(filter report regress unlock,$(MAKECMDGOALS)),)
RESULTS_ERROR := $(shell sh pipeline/checkargs.sh results $(call argq,$(RESULTS)))
$(if $(RESULTS_ERROR),$(error $(RESULTS_ERROR)))
QUICK_ERROR := $(shell sh pipeline/checkargs.sh quick $(call argq,$(QUICK)))
$(if $(QUICK_ERROR),$(error $(QUICK_ERROR)))
endif
ifneq ($(filter report regress bench-report,$(MAKECMDGOALS)),)
CORES_ERROR := $(shell sh pipeline/checkargs.sh cores $(call argq,$(CORES)))
$(if $(CORES_ERROR),$(error $(CORES_ERROR)))
endif

# --max-jobs-per-timespan: Snakemake (9.27) re-examines its waiting jobs once per timespan for
# every job that has finished while others waited, so with its default (100/1s) its own CPU
# grows with jobs x minutes (about 45 CPU-s of a full report, bench/RESULTS.md); 5 s makes that
# a fifth, and its exit waits up to 5 s more. Local runs never come near 1000 jobs per 5 s.
SNAKE_OPTS = --cores $(CORES) --rerun-incomplete --rerun-triggers params input code --quiet rules \
             --max-jobs-per-timespan 1000/5s \
             --config quick=$(QUICK) results=$(call argq,$(RESULTS)) $(if $(MODEL),model=$(call argq,$(MODEL)))

report: deps build
	@$(call LOCK,$(RESULTS)); \
	$(PURGE) && echo "$(SNAKEMAKE) $(SNAKE_OPTS) $(FORCE)" && $(TAGA_ENV) $(PROGRESS) $(SNAKEMAKE) $(SNAKE_OPTS) $(FORCE) && \
	$(SETTLED) && echo "make report: $(RESULTS)/report/index.html and $(RESULTS)/report/report.pdf"

regress: deps build
	@$(call LOCK,$(RESULTS)); start=$$(date +%s); \
	$(PURGE) && echo "$(SNAKEMAKE) $(RESULTS)/regress/measures.json $(SNAKE_OPTS) $(FORCE)" && \
	{ $(TAGA_ENV) $(PROGRESS) $(SNAKEMAKE) $(call argq,$(RESULTS)/regress/measures.json) $(SNAKE_OPTS) $(FORCE) || \
	  { echo "regress: DRIFT: the pipeline stopped before its measures (its first error above; e.g. the walker no longer reaches its converged cycle)" >&2; \
	    if [ -s $(call argq,$(RESULTS)/cycle/cycle.log) ]; then sed 's/^/regress: /' $(call argq,$(RESULTS)/cycle/cycle.log) >&2; fi; exit 1; }; } && $(SETTLED) && \
	$(PY) -m pipeline.taga.regress compare --measures $(call argq,$(RESULTS)/regress/measures.json) \
	  --runs $(call argq,$(RESULTS)/runs) --since $$start \
	  --baseline pipeline/regress/baseline$(if $(filter 1,$(QUICK)),-quick).yaml $(if $(filter 1,$(UPDATE)),--update)

# After a hard kill (SIGKILL, power loss) Snakemake leaves its lock behind; this removes it.
unlock: deps
	$(SNAKEMAKE) --unlock --config quick=$(QUICK) results=$(call argq,$(RESULTS))

clean:
	rm -rf $(BUILD)
