# Two commands: `make run` and `make test`. Both bootstrap .venv first (fast when up to date).
SHELL := /bin/bash
.DEFAULT_GOAL := help

ROOT := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
VENV ?= $(ROOT)/.venv
PY := $(VENV)/bin/python
export PYTHON ?= python3.11
export VENV

# Isolated DDS scope for every target: localhost-only discovery and, unless given, a random
# domain per make invocation, so parallel runs on one machine do not see each other.
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST
ifeq ($(strip $(ROS_DOMAIN_ID)),)
ROS_DOMAIN_ID := $(shell shuf -i 1-200 -n 1)
endif
export ROS_DOMAIN_ID
# Inherited from a venv Python (see scripts/bootstrap.sh); .venv/bin/python must set it itself.
unexport _ROS_WHEELS_BOOTSTRAP_COMPLETE

PYTEST_ARGS ?=

.PHONY: help bootstrap run test test-colcon lint constraints clean

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/'

bootstrap:  ## create .venv, install pinned deps, build aostp_msgs, install the packages
	@bash $(ROOT)/scripts/bootstrap.sh

# Sim time in lockstep (docs/lockstep.md): the outcome is a function of the seed, not of the
# machine; the controller steps as fast as it can and waits wherever a node must act.
run: bootstrap  ## the main job: scenario 5, a dozen bags, sim time, recorded to runs/<timestamp>/
	@$(VENV)/bin/aostp cell --scenario 5 --bags 12 --sim-time \
	    --record runs/$$(date +%Y%m%d-%H%M%S)

test: bootstrap  ## the test suite (pytest over tests/; exit code of pytest)
	@cd $(ROOT) && $(PY) -m pytest $(PYTEST_ARGS)

# Opt-in: colcon (requirements-colcon.txt, into build/colcon-tools, not into .venv) builds
# packages/ on the venv's ROS wheels in a temporary workspace (tests/test_colcon_build.py).
test-colcon: bootstrap  ## opt-in: colcon build of packages/ on the ROS wheels (a few minutes)
	@cd $(ROOT) && if ! cmp -s requirements-colcon.txt build/colcon-tools/.requirements; then \
	    rm -rf build/colcon-tools && \
	    $(PY) -m pip install -q --disable-pip-version-check --no-deps \
	        --target build/colcon-tools -r requirements-colcon.txt && \
	    cp requirements-colcon.txt build/colcon-tools/.requirements; fi
	@cd $(ROOT) && AOSTP_COLCON_TEST=1 $(PY) -m pytest -s tests/test_colcon_build.py $(PYTEST_ARGS)

lint: bootstrap  ## ruff check
	@cd $(ROOT) && $(VENV)/bin/ruff check .

constraints: bootstrap  ## re-pin constraints.txt from the current .venv
	@{ sed -n '1,2p' $(ROOT)/constraints.txt; \
	   $(PY) -m pip freeze --all --exclude-editable | grep -viE '^pip=='; } > $(ROOT)/constraints.txt.new
	@mv $(ROOT)/constraints.txt.new $(ROOT)/constraints.txt

clean:  ## remove build/ (the venv stays; rm -rf .venv for a cold start)
	rm -rf $(ROOT)/build
