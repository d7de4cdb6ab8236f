# Social navigation workspace — the two commands a newcomer needs are `make demo` and `make test`.
# Every target does its own prerequisites, is idempotent and is quick when they are already done:
#   setup  apt-get the Debian ROS 1 packages (tools/apt-packages.txt) and make .venv
#          (/usr/bin/python3 -m venv --system-site-packages + pinned requirements.txt)
#   build  catkin workspace (repo root = source space) in build/ and devel/, Release
#   test   every pytest, gtest and rostest; non-zero exit when anything fails
#   demo   headless demo (GUI=1 adds rviz)
#   bench  benchmark tables (median of repeated runs)
SHELL := /bin/bash
ROOT := $(CURDIR)
VENV := $(ROOT)/.venv
PY := $(VENV)/bin/python
BUILD := $(ROOT)/build
DEVEL := $(ROOT)/devel
STAMPS := $(ROOT)/.stamps
JOBS ?= $(shell nproc)
GUI ?= 0
# The venv first, then Debian's /usr/bin: `python3` must be the venv's (rospy + PyPI packages), never
# pyenv's. catkin's CMake helpers get the same interpreter through -DPYTHON_EXECUTABLE.
export PATH := $(VENV)/bin:/usr/bin:/bin:$(PATH)
export ROS_HOME := $(BUILD)/ros_home
export ROS_LOG_DIR := $(BUILD)/ros_home/log
# ROS 1 on loopback unless the user set ROS_IP / ROS_HOSTNAME or a remote ROS_MASTER_URI: every target
# that starts ROS nodes sources tools/ros_env.sh (directly or through tools/run_*.sh).
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
APT_PACKAGES := $(shell grep -v '^\s*\#' tools/apt-packages.txt | grep -v '^\s*$$')
APT_GUI_PACKAGES := $(shell grep -v '^\s*\#' tools/apt-packages-gui.txt | grep -v '^\s*$$')

.PHONY: setup setup-apt setup-gui build test demo bench soak suite faults clean help
.DEFAULT_GOAL := help

help:
	@echo "make demo    run the headless demo (GUI=1 also opens rviz)"
	@echo "make test    build and run every pytest, gtest and rostest"
	@echo "make bench   print the benchmark tables"
	@echo "make soak    30-minute crowd soak run (SOAK_MINUTES=1 for a check)"
	@echo "make suite   generated scenario suite, social vs ablation (SUITE=full|quick|dev|smoke, SUITE_JOBS=3)"
	@echo "make faults  kill and restart sensor drivers, leg detector, fusion mid-episode (FAULTS_ARGS=--help)"
	@echo "make setup   install Debian packages and the Python venv only"
	@echo "make build   setup + catkin build (Release)"

# --- setup -----------------------------------------------------------------------------------------
# apt: only when a listed package is missing (dpkg-query is fast), so a second run costs ~0.1 s.
setup-apt:
	@missing=$$(for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${db:Status-Abbrev}' $$p 2>/dev/null | grep -q '^ii' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "setup: installing Debian packages: $$(echo $$missing | tr '\n' ' ')"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing >/dev/null \
	  || { echo "setup: apt-get install failed" >&2; exit 1; }; \
	fi

setup-gui: setup-apt
	@missing=$$(for p in $(APT_GUI_PACKAGES); do dpkg-query -W -f='$${db:Status-Abbrev}' $$p 2>/dev/null | grep -q '^ii' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

$(STAMPS)/venv: requirements.txt | setup-apt
	@mkdir -p $(STAMPS)
	@[ -x $(PY) ] || /usr/bin/python3 -m venv --system-site-packages $(VENV)
	@echo "setup: pip install -r requirements.txt into .venv"
	@{ $(PY) -m pip install -q --disable-pip-version-check -r requirements.txt 2>&1; echo $$? > $(STAMPS)/pip.rc; } \
	  | grep -v '^WARNING: Location' || true; exit $$(cat $(STAMPS)/pip.rc)
	@touch $(VENV)/CATKIN_IGNORE $@

setup: setup-apt $(STAMPS)/venv

# --- build -----------------------------------------------------------------------------------------
$(BUILD)/Makefile: CMakeLists.txt | setup
	@mkdir -p $(BUILD) && touch $(BUILD)/CATKIN_IGNORE
	cd $(BUILD) && cmake $(ROOT) -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=$(PY) \
	  -DCATKIN_DEVEL_PREFIX=$(DEVEL) -DCATKIN_ENABLE_TESTING=ON > $(BUILD)/cmake.log \
	  || { tail -50 $(BUILD)/cmake.log; exit 1; }

build: setup $(BUILD)/Makefile
	@echo "build: catkin workspace (Release, -j$(JOBS)), log in $(BUILD)/build.log"
	@$(MAKE) --no-print-directory -C $(BUILD) -j$(JOBS) > $(BUILD)/build.log 2>&1 \
	  || { grep -n -E 'error|Error' $(BUILD)/build.log | head -40; tail -20 $(BUILD)/build.log; exit 1; }
	@touch $(DEVEL)/CATKIN_IGNORE
	@n=$$(grep -c 'warning:' $(BUILD)/build.log); [ "$$n" -eq 0 ] || echo "build: $$n compiler warnings (see $(BUILD)/build.log)"

# --- test ------------------------------------------------------------------------------------------
test: build
	@BUILD=$(BUILD) DEVEL=$(DEVEL) tools/run_tests.sh

# --- demo / bench ----------------------------------------------------------------------------------
demo: build $(if $(filter 1,$(GUI)),setup-gui)
	@BUILD=$(BUILD) DEVEL=$(DEVEL) GUI=$(GUI) tools/run_demo.sh

bench: build
	@BUILD=$(BUILD) DEVEL=$(DEVEL) tools/run_bench.sh

# 30-minute crowd run (not part of `make test`): node liveness, memory growth, deadline misses.
SOAK_MINUTES ?= 30
soak: build
	@set +u; source $(DEVEL)/setup.bash; set -u; source tools/ros_env.sh; rosrun social_eval soak --minutes $(SOAK_MINUTES)

# Generated scenario suite (not part of `make test`, which runs the 4-episode smoke suite): per category
# success with 95 % CIs, collisions, medians and ratios to the ablation; out/suite_<SUITE>/suite.md.
SUITE ?= full
SUITE_JOBS ?= 3
suite: build
	@set +u; source $(DEVEL)/setup.bash; set -u; source tools/ros_env.sh; rosrun social_eval run_scenarios \
	  --suite social_eval/suites/$(SUITE).yaml --jobs $(SUITE_JOBS) --out out/suite_$(SUITE)

# Fault injection (not part of `make test`, whose fault_injection.test runs a short subset): every case x
# SIGINT/SIGKILL x 3 repeats in the running simulated graph; table in out/faults/faults.md.
FAULTS_ARGS ?=
faults: build
	@set +u; source $(DEVEL)/setup.bash; set -u; source tools/ros_env.sh; rosrun social_eval faults $(FAULTS_ARGS)

clean:
	rm -rf $(BUILD) $(DEVEL) $(STAMPS)
