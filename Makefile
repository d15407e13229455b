# Set-up and the two commands of the README: `make run` and `make test`.
# Each installs what is missing (Debian packages, a virtual environment, afnav itself), builds, then
# runs the main job or every test. A second run only rebuilds what changed.
SHELL := /bin/bash
VENV ?= .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
OUT ?= out
JOBS ?= $(shell nproc)
APT_PACKAGES := g++ make libeigen3-dev libbox2d-dev libfcl-dev libgtest-dev libgmock-dev libkissfft-dev
PY_PACKAGES := numpy matplotlib tqdm pytest hypothesis "dask[distributed]" pyarrow \
               scipy scikit-image shapely pyyaml pillow tomlkit \
               "scikit-build-core>=0.10" "pybind11>=2.12" pybind11-stubgen cmake ninja \
               mcap mcap-ros2-support rosbags h5py imageio-ffmpeg duckdb
SOURCES := $(shell find cpp bindings python tests/cpp tests/consumer examples -type f 2>/dev/null) \
           CMakeLists.txt pyproject.toml $(wildcard cmake/*) tests/CMakeLists.txt

.PHONY: run test system venv install stubs clean sanitize-build fuzz
.DEFAULT_GOAL := run

system: .stamps/apt
.stamps/apt: Makefile
	@missing=$$(for p in $(APT_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages: $$missing"; \
	  SUDO=$$([ "$$(id -u)" = 0 ] || echo sudo); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi
	@mkdir -p .stamps && touch $@

venv: $(VENV)/.deps
$(VENV)/.deps: Makefile | .stamps/apt
	@[ -x $(PY) ] || python3 -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q $(PY_PACKAGES)
	@touch $@

install: $(VENV)/.installed
$(VENV)/.installed: $(VENV)/.deps $(SOURCES)
	CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) $(PIP) install -q --no-build-isolation --no-deps \
	  --config-settings=cmake.define.AFNAV_BUILD_TESTS=ON .
	@touch $@

# The main job: the paper's experiment (10 layouts x 15 runs and the baselines; resumable, so a second
# `make run` only redraws), plus the flow-line and mask figures. The sonar's fast path by default;
# `make run FULL=1` uses the full time-domain chain (much slower, see docs/experiment.md).
SONAR_MODE := $(if $(FULL),,--fast)
run: install
	$(VENV)/bin/afnav plot flowlines --layout 2 --out $(OUT)/figures
	$(VENV)/bin/afnav plot masks --layout 2 --out $(OUT)/figures
	$(VENV)/bin/afnav experiment paper --out $(OUT)/paper$(if $(FULL),-full,) $(SONAR_MODE)
	@echo "figures in $(OUT)/figures and $(OUT)/paper$(if $(FULL),-full,)/figures"

# `make test SANITIZE=1`: the C++ alone (afnav::control, afnav::sim, their GoogleTest suites, the
# consumer and example projects; no Python extension) built with AddressSanitizer and
# UndefinedBehaviorSanitizer in build/sanitize, then its ctest. Any report fails the test.
SANITIZE_DIR := build/sanitize
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
                UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ifeq ($(SANITIZE),1)
test: sanitize-build
	$(SANITIZE_ENV) $(VENV)/bin/ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS)
else
test: install
	ctest --test-dir build/py --output-on-failure -j $(JOBS)
endif

sanitize-build: $(VENV)/.deps
	$(VENV)/bin/cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAFNAV_SANITIZE=ON -DAFNAV_BUILD_TESTS=ON -DAFNAV_BUILD_PYTHON=OFF
	$(SANITIZE_ENV) $(VENV)/bin/cmake --build $(SANITIZE_DIR) -j $(JOBS)

# libFuzzer (Clang from Debian: apt-get install clang-14 libclang-rt-14-dev): afnav::control built
# with coverage instrumentation, ASan and UBSan in build/fuzz, each target run FUZZ_RUNS inputs.
FUZZ_DIR := build/fuzz
FUZZ_RUNS ?= 200000
FUZZ_CXX ?= clang++-14
fuzz: $(VENV)/.deps
	CXX=$(FUZZ_CXX) $(VENV)/bin/cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAFNAV_LIBFUZZER=ON -DAFNAV_BUILD_SIM=OFF -DAFNAV_BUILD_TESTS=OFF \
	  -DAFNAV_BUILD_PYTHON=OFF -DAFNAV_FUZZ_RUNS=$(FUZZ_RUNS)
	$(VENV)/bin/cmake --build $(FUZZ_DIR) -j $(JOBS)
	$(SANITIZE_ENV) $(VENV)/bin/ctest --test-dir $(FUZZ_DIR) --output-on-failure

stubs: install
	rm -rf python/afnav/_core
	AFNAV_CORE_DIR=build/py/afnav_core PYTHONPATH=python $(PY) -m pybind11_stubgen afnav._core -o python

clean:
	rm -rf build .stamps $(VENV)/.installed
