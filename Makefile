# needlesteer quick start: `make demo` and `make test` on a fresh Debian 12 machine.
# Both install missing packages (scripts/install-deps), configure and build (Release) first.

BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test lint format sanitize clean

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@mkdir -p $(BUILD_DIR)
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD_DIR)/configure.log 2>&1 \
	  || { cat $(BUILD_DIR)/configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The most complete end-to-end path that exists: load and validate the built-in default
# scenario, place the robot at the start pose, print joints and poses.
demo: build
	@$(BUILD_DIR)/tools/needlesteer start-pose

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# clang-format check and clang-tidy over the project's sources (warnings are errors).
lint: configure
	@bash scripts/lint $(BUILD_DIR)

format:
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' | xargs clang-format -i

# Debug build with AddressSanitizer + UndefinedBehaviorSanitizer, then every test.
sanitize: deps
	@cmake --preset sanitize > /dev/null && cmake --build --preset sanitize -j $(JOBS) \
	  && ctest --preset sanitize -j $(JOBS)

clean:
	@rm -rf $(BUILD_DIR)
