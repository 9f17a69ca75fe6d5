# ratchet — front door. `make demo` and `make test` do all set-up on a fresh Debian machine:
# install the missing Debian packages (idempotent; sudo when not root), configure, build, run.
#
#   make demo      install, build, run the main job on the built-in default scene
#   make test      install, build, run every test except those labelled `slow`
#   make slow      the long verification runs (label `slow`)
#   make bench     build and run the engine benchmark beside LAMMPS, with every ratio (installs
#                  LAMMPS, the benchmark's peer, if missing; bench/README.md)
#   make build     configure and build only (Release, into build/)
#   make dev       Debug + AddressSanitizer + UndefinedBehaviorSanitizer (build-dev/): builds the
#                  program and the tests below and runs them under the sanitizers: the quick
#                  fuzz subset (tests/app/fuzz_test.cc) and the Ceres fits (curve_fit_test)
#   make dev-all   the same build of everything, then the whole default suite (-LE slow) under
#                  the sanitizers (slow: a Debug + ASan build of every test)

BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian packages the build, the tests and the plots need.
PACKAGES := cmake ninja-build g++ make pkg-config libceres-dev libgoogle-glog-dev libeigen3-dev \
            libgsl-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev \
            gnuplot-nox zlib1g-dev libopenmpi-dev openmpi-bin

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps configure build demo test slow bench bench-deps dev dev-all clean

all: build

deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./$(BUILD_DIR)/ratchet demo --out demo-out

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE slow

slow: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L slow

# The benchmark's own dependency (LAMMPS, the peer code of bench/README.md), installed here only.
BENCH_PACKAGES := lammps

bench-deps:
	@command -v lmp > /dev/null 2>&1 || { \
	  echo "Installing the benchmark's peer code: $(BENCH_PACKAGES)"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $(BENCH_PACKAGES) || \
	  echo "note: could not install $(BENCH_PACKAGES); the LAMMPS columns will be skipped"; }

# LAMMPS and dem_bench side by side in one run, every ratio (bench/vs_lammps.sh for the knobs);
# then the CPU cost of one converged cycle, the old numerics against the recommended ones.
bench: build bench-deps
	BENCH=./$(BUILD_DIR)/bench/dem_bench bash bench/vs_lammps.sh
	./$(BUILD_DIR)/bench/cycle_cost

# A sanitizer report aborts the process (SIGABRT), so that a report in a `ratchet` the fuzz test
# runs is a crash it fails on, never an ordinary non-zero exit (the fuzz test also fails on any
# sanitizer text on stderr). A clean pass is the proof.
DEV_ENV := ASAN_OPTIONS=abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
DEV_TARGETS := ratchet fuzz_test curve_fit_test
DEV_TESTS := ^(Fuzz\.|CurveFit)

dev: deps
	cmake --preset dev > /dev/null
	cmake --build build-dev -j $(JOBS) --target $(DEV_TARGETS)
	cd build-dev && $(DEV_ENV) ctest --output-on-failure -j $(JOBS) -R '$(DEV_TESTS)'

dev-all: deps
	cmake --preset dev > /dev/null
	cmake --build build-dev -j $(JOBS)
	cd build-dev && $(DEV_ENV) ctest --output-on-failure -j $(JOBS) -LE slow

clean:
	rm -rf $(BUILD_DIR) build-dev
