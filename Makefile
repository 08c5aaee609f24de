# Entry points that do all the set-up themselves on a fresh Debian 12 machine.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# The fuzz targets' own build (clang, libFuzzer, ASan + UBSan; docs/fuzzing.md).
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_CXX ?= clang++-14
FUZZ_CC ?= clang-14

.PHONY: deps configure build run test fuzz-smoke format clean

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
	@if command -v $(FUZZ_CXX) >/dev/null 2>&1; then $(MAKE) --no-print-directory fuzz-smoke; \
	else echo "fuzz smoke run skipped: $(FUZZ_CXX) not found (docs/fuzzing.md)"; fi

# A few seconds of each fuzz target on its seed corpus (ctest label `fuzz`). Only the fuzz
# targets and the layers they link are built with clang; the seeds' HDF5 files are written by
# the release build's eglider.
fuzz-smoke: build
	cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=$(FUZZ_CC) \
	  -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) -DEGLIDER_FUZZ=ON -DEGLIDER_CUDA=OFF \
	  -DEGLIDER_FUZZ_SEED_EGLIDER=$(abspath $(BUILD_DIR))/eglider
	cmake --build $(FUZZ_BUILD_DIR) --target eglider_fuzz -j $(JOBS)
	ctest --test-dir $(FUZZ_BUILD_DIR) -L fuzz --output-on-failure --no-tests=error -j $(JOBS)

format:
	clang-format -i $$(git ls-files "*.h" "*.cpp" "*.cu" "*.cuh")

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_BUILD_DIR)
