# Entry points that do all the set-up themselves on a fresh Debian 12 machine.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build run test format clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(BUILD_DIR)/eglider run --out default-results.h5
	@echo "results: default-results.h5 (HDF5; layout in docs/results-format.md), report: default-results.html"

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure --no-tests=error -j $(JOBS)

format:
	clang-format -i $$(git ls-files "*.h" "*.cpp" "*.cu" "*.cuh")

clean:
	rm -rf $(BUILD_DIR)
