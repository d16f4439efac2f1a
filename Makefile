# Thin wrapper over CMake: `make run` and `make test` are the two commands in README.md.
BUILD_DIR  ?= build
ASAN_DIR   ?= build-asan
JOBS       ?= 2
CONFIG     ?= data/experiments/quick.yaml

# Debian 12 packages the project builds, tests and plots with. The second
# half serves the tests of real clients: the venv below (python3-venv; torch,
# pandas, matplotlib, cloudpickle, typing-extensions, packaging and pathspec are
# what stable-baselines3, gymnasium and scikit-build-core need besides their
# PyPI pins) and a single-node Slurm (tests/slurm_array_test.sh).
DEB_PACKAGES := cmake g++ make pkg-config \
	libode-dev libompl-dev libfcl-dev libccd-dev libeigen3-dev \
	libboost-test-dev liburdfdom-dev libyaml-cpp-dev libcli11-dev \
	gnuplot-nox ompl-demos parallel \
	pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml \
	python3-venv python3-torch python3-pandas python3-matplotlib python3-cloudpickle \
	python3-typing-extensions python3-packaging python3-pathspec slurm-wlm munge

# The Python test environment: Debian's /usr/bin/python3 (the interpreter the
# extension is built for) with its packages visible, plus the exact PyPI pins
# of python/requirements-test.txt (gymnasium, stable-baselines3,
# scikit-build-core). Rebuilt when the pins change; `make clean` keeps it.
VENV       ?= .venv
VENV_PINS  := python/requirements-test.txt

# The replay viewer's tools, as COMMAND:DEBIAN_PACKAGE: installed only when the
# command is missing (node and npm may come from outside Debian's packages),
# and its npm packages, installed when node_modules is older than the lock
# (--ignore-scripts: esbuild finds its prebuilt binary without its postinstall).
VIEWER_COMMANDS := node:nodejs npm:npm chromium:chromium python3:python3
VIEWER_DIR := bench/viewer

.PHONY: deps build test run asan clean venv

# Idempotent: dpkg says what is missing; apt-get runs only when something is.
deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	for cp in $(VIEWER_COMMANDS); do \
	  command -v $${cp%%:*} >/dev/null 2>&1 || missing="$$missing $${cp#*:}"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing; \
	fi
	@if [ ! -d $(VIEWER_DIR)/node_modules ] || [ $(VIEWER_DIR)/package-lock.json -nt $(VIEWER_DIR)/node_modules ]; then \
	  echo "npm ci in $(VIEWER_DIR)"; \
	  (cd $(VIEWER_DIR) && npm ci --no-audit --no-fund --ignore-scripts) && touch $(VIEWER_DIR)/node_modules; \
	fi
	@$(MAKE) --no-print-directory venv

# --no-deps: Debian's torch says it is 1.13.0a0, which pip would not take for
# SB3's torch>=1.13 and would replace with a CUDA wheel of several GB; the check
# script verifies every requirement of the pinned packages instead.
venv: $(VENV)/.pins-installed
$(VENV)/.pins-installed: $(VENV_PINS) tests/python_deps_check.py
	@test -x $(VENV)/bin/python || { echo "creating $(VENV)"; /usr/bin/python3 -m venv --system-site-packages $(VENV); }
	$(VENV)/bin/python -m pip install -q --disable-pip-version-check --no-deps -r $(VENV_PINS)
	$(VENV)/bin/python tests/python_deps_check.py $(VENV_PINS)
	@touch $@

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DSKILLSEQ_TEST_PYTHON=$(CURDIR)/$(VENV)/bin/python
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The quick comparison (data/experiments/quick.yaml: the paper's settings, the
# best-known ones and random, 3 seeds each, -j 2); resumable: rerunning skips
# finished runs and resumes unfinished ones. compare ends with three lines:
# where the figures are, the verdict, and how to watch an episode in 3D.
run: build
	$(BUILD_DIR)/bin/skillseq compare --config $(CONFIG) -j $(JOBS) --out results/quick

asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKILLSEQ_SANITIZE=ON
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ctest --output-on-failure -j $(JOBS) -LE heavy

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
