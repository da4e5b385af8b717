# needlesteer quick start: `make demo` and `make test` on a fresh Debian 12 machine.
# Both install missing packages (scripts/install-deps), configure and build (Release) first.

BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# Unity build (CMake batches of 8 sources per compiler run): a clean build, which is what make demo,
# make test and CI do, takes less time, and so does make lint's clang-tidy (scripts/tidy_units.py).
# UNITY=OFF for one compiler run per source (incremental work; checks each source's includes).
UNITY ?= ON
# Debian's interpreter, the one python3-matplotlib installs into (not a pyenv or venv shim).
PYTHON ?= /usr/bin/python3

.PHONY: all deps configure build demo closed-loop-demo evaluation figures test lint format sanitize fuzz package clean

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@mkdir -p $(BUILD_DIR)
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=$(UNITY) $(CMAKE_FLAGS) > $(BUILD_DIR)/configure.log 2>&1 \
	  || { cat $(BUILD_DIR)/configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: needlesteerd on its built-in default (the simple scenario), driven over DDS by
# `needlectl insert`; its summary printed, the daemon stopped cleanly, results and plots
# (errors.png, trajectory.png) in results/demo (scripts/demo).
demo: build
	@PYTHON=$(PYTHON) bash scripts/demo $(BUILD_DIR)

# The daemon against a plant that is not its model (`needlesteer plant`, its gel 30 % softer, a
# noisy and late tip tracker), open loop and closed on the tip, over DDS: the plant's true errors
# of both side by side (scripts/closed-loop-demo; 1000 nodes, under two minutes after the build).
closed-loop-demo: build
	@PYTHON=$(PYTHON) bash scripts/closed-loop-demo $(BUILD_DIR)

# The tables and figures of docs/EVALUATION.md (about two hours on 2 cores, the closed loop included).
evaluation: build
	@PYTHON=$(PYTHON) bash scripts/evaluate $(BUILD_DIR)

# The figures of docs/ (generated, not committed): docs/figures/*.png.
figures: build
	@$(BUILD_DIR)/tools/needlesteer run config/scenarios/straight_insertion.toml \
	  --controller replay --out $(BUILD_DIR)/figures/straight_insertion
	@mkdir -p docs/figures
	@$(PYTHON) tools/plot/plot_insertion.py $(BUILD_DIR)/figures/straight_insertion \
	  --out docs/figures/straight_insertion.png --title "straight_insertion.toml"

# The tests run the BLAS as the programs run their factorisations: the hardware threads less the
# control thread's one (runtime::worker_pool_threads; 1 on 2 cores). With a pool as wide as the
# machine, OpenBLAS's idle threads spin between the calls of the tests that never narrow it, on
# the cores the other tests and the lint need (insertion_tests: 16.6 CPU-seconds on 2 threads, 9.2
# on 1, in the same wall time).
TEST_BLAS_THREADS ?= $(shell n=$$(nproc); echo $$(( n > 1 ? n - 1 : 1 )))

test: build
	@cd $(BUILD_DIR) && OPENBLAS_NUM_THREADS=$(TEST_BLAS_THREADS) ctest --output-on-failure -j $(JOBS)

# Debian packages (CPack, cmake/Package.cmake): build/needlesteer_<version>_amd64.deb (the programs,
# the systemd units, the configuration), needlesteer-dev (libraries, headers, CMake package) and
# needlesteer-dbgsym (the programs' debug symbols).
package: build
	@cd $(BUILD_DIR) && cpack

# clang-format check and clang-tidy over the project's sources (warnings are errors).
lint: configure
	@bash scripts/lint $(BUILD_DIR)

format:
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' | xargs clang-format -i

# Every libFuzzer target for FUZZ_SECONDS each (10 minutes by default) in the address sanitizer
# tree build/asan, from the corpus earlier runs grew; make test runs each for a few seconds only.
FUZZ_SECONDS ?= 600
fuzz: deps
	@bash tests/fuzz/run_all.sh . $(BUILD_DIR)/asan $(FUZZ_SECONDS)

# What make test runs under the sanitizers, alone (tests/sanitizers): the clang trees build/asan
# (AddressSanitizer + UndefinedBehaviorSanitizer: the unit tests, the fuzz targets) and
# build/tsan (ThreadSanitizer: the runtime's, the daemon's and the end-to-end tests), built,
# then those tests.
sanitize: build
	@cd $(BUILD_DIR) && OPENBLAS_NUM_THREADS=$(TEST_BLAS_THREADS) ctest --output-on-failure -L sanitize -j $(JOBS)

clean:
	@rm -rf $(BUILD_DIR)
