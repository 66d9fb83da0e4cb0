# throw-basket workspace. `make demo` and `make test` work from a fresh clone:
# both bootstrap first (.venv + pinned dependencies + colcon build; fast when done).
#
#   make bootstrap   scripts/bootstrap.sh
#   make build       colcon build
#   make test        bootstrap, ruff (lint + format check), colcon test (pytest, verbose),
#                    colcon test-result; fails on a lint error, a failing test, on zero tests,
#                    on the unittest fallback
#   make demo        bootstrap, then throws through the four ROS nodes (throw_bringup demo: Task 3,
#                    unseen objects, 6 throws, video)   DEMO_ARGS="--task 2 --throws 5 --objects seen"
#   make demo-sim    bootstrap, then analytic throws in the env alone (throw_demo, filmstrip PNG)
#   make results-stack  bootstrap, then the full-stack (U-R) evaluation: 300 throws through the nodes,
#                    resumable (~80 min), then docs/results.md   STACK_EVAL_ARGS=...
#   make bench       bootstrap, then python -m throw_sim.bench       BENCH_ARGS=...
#   make results     bootstrap, then docs/results.md from the shipped models (evaluates, ~10 min)
#   make train       retrain every model, then BC and the results page (scripts/train_all.sh, ~2.5 h)
#   make lock        rewrite requirements/constraints.txt from .venv
#   make clean       remove build/ install/ log/ (not .venv)

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
# one shell per recipe, so that `. ./env.sh` holds for the lines after it
.ONESHELL:
MAKEFLAGS += --no-print-directory
.DEFAULT_GOAL := help

ENV := . ./env.sh
COLCON_BUILD_ARGS ?= --symlink-install
# pytest arguments; each is passed to colcon with a leading space (colcon's rule for
# arguments that look like options)
PYTEST_ARGS ?= -v -rfEs
DEMO_ARGS ?=
SIM_DEMO_ARGS ?=
BENCH_ARGS ?=
RESULTS_ARGS ?=
STACK_EVAL_ARGS ?=

.PHONY: help bootstrap build test demo demo-sim bench results results-stack train lock clean

help:
	@sed -n 's/^#   //p' Makefile

bootstrap:
	scripts/bootstrap.sh

build:
	$(ENV)
	colcon build $(COLCON_BUILD_ARGS)

# bootstrap includes the colcon build
test: bootstrap
	$(ENV)
	# results of earlier runs must not count
	rm -rf build/*/pytest.xml build/*/test_results build/*/Testing
	rc=0
	# the linter first (seconds): ROS's 99 columns, pyflakes, pycodestyle, docstrings (ruff.toml)
	ruff check src scripts || rc=1
	ruff format --check src scripts || rc=1
	# the system tests run the whole node suite on real time: alone, after the rest (beside
	# another package's tests the machine's load made their perception lag)
	colcon test --return-code-on-test-failure --event-handlers console_direct+ \
	  --packages-skip throw_system_tests \
	  --pytest-args $(foreach a,$(PYTEST_ARGS),' $(a)') || rc=1
	colcon test --return-code-on-test-failure --event-handlers console_direct+ \
	  --packages-select throw_system_tests \
	  --pytest-args $(foreach a,$(PYTEST_ARGS),' $(a)') || rc=1
	colcon test-result --verbose || rc=1
	colcon list | python scripts/check_tests.py || rc=1
	if [ $$rc -ne 0 ]; then echo 'make test: FAILED' >&2; exit 1; fi
	echo 'make test: passed'

demo: bootstrap
	$(ENV)
	exec ros2 run throw_bringup demo $(DEMO_ARGS)

demo-sim: bootstrap
	$(ENV)
	exec install/throw_sim/lib/throw_sim/throw_demo $(SIM_DEMO_ARGS)

bench: bootstrap
	$(ENV)
	exec python -m throw_sim.bench $(BENCH_ARGS)

results: bootstrap
	$(ENV)
	exec python -m throw_policy.results $(RESULTS_ARGS)

results-stack: bootstrap
	$(ENV)
	ros2 run throw_bringup evaluate $(STACK_EVAL_ARGS)
	exec python -m throw_policy.results $(RESULTS_ARGS)

train: bootstrap
	exec scripts/train_all.sh

lock:
	.venv/bin/python scripts/lock.py

clean:
	rm -rf build install log
