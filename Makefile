# knudsen: the top-level driver. `make all` reproduces every figure and the report;
# `make test` runs the unit tests and the figure-data checks. See README.md.
BUILD   ?= build
JOBS    ?= 2
KNUDSEN := $(BUILD)/knudsen
CMAKE_FLAGS ?=

.PHONY: build deps-build deps-figures deps-report deps-fuzz test unit-tests bench sanitize fuzz bad-input clean distclean help
.DEFAULT_GOAL := build

help:
	@echo "make             build $(KNUDSEN) (and its tests) in $(BUILD)/"
	@echo "make all         reproduce every figure and paper/report.pdf (FIDELITY=quick|default|paper)"
	@echo "make test        unit tests, then the figure-data checks at FIDELITY=quick"
	@echo "make bench       engine speed (collisions per second) and solver work-precision"
	@echo "make sanitize    unit tests (without [long]) under AddressSanitizer + UBSan, in build-sanitize/"
	@echo "make fuzz        libFuzzer on the scene-file and command-line parsing for FUZZ_SECONDS (60)"
	@echo "make bad-input   regenerate docs/bad-input.md by running every bad input (fails on a crash or hang)"
	@echo "make clean       remove generated data, figures and the report"

deps-build:
	@tools/ensure-packages.sh build
deps-figures:
	@tools/ensure-packages.sh build figures
deps-report:
	@tools/ensure-packages.sh build figures report
deps-fuzz:
	@tools/ensure-packages.sh build fuzz

$(BUILD)/CMakeCache.txt: CMakeLists.txt | deps-build
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps-build $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

unit-tests: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD)/knudsen-bench-*; do echo "== $$b"; $$b || exit 1; done

# The unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer, in their own tree;
# the [long] tests (minutes even unsanitized) are left out.
sanitize: deps-build
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNUDSEN_SANITIZE=ON
	cmake --build build-sanitize -j $(JOBS)
	build-sanitize/knudsen-tests "~[long]"

# libFuzzer on the parameter parsing for a bounded time. The inputs it finds are merged into a
# minimal corpus in tests/fuzz/corpus/ (commit it); a crash leaves its input in build-fuzz/.
FUZZ_SECONDS ?= 60
fuzz: deps-fuzz
	cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DKNUDSEN_FUZZ=ON
	cmake --build build-fuzz --target knudsen-fuzz-params -j $(JOBS)
	rm -rf build-fuzz/found build-fuzz/merged && mkdir -p build-fuzz/found build-fuzz/merged
	build-fuzz/knudsen-fuzz-params -max_total_time=$(FUZZ_SECONDS) -max_len=512 -timeout=10 \
	  -artifact_prefix=build-fuzz/ build-fuzz/found tests/fuzz/corpus
	build-fuzz/knudsen-fuzz-params -merge=1 -max_len=512 build-fuzz/merged tests/fuzz/corpus build-fuzz/found
	rm -rf tests/fuzz/corpus && mv build-fuzz/merged tests/fuzz/corpus

# Every bad input tried, run through the binary, with what the user sees: docs/bad-input.md.
bad-input: build
	tools/bad-input-table.sh $(KNUDSEN) docs/bad-input.md

distclean: clean
	rm -rf $(BUILD) build-sanitize build-fuzz

# The figures, the data behind them and the report.
-include paper/pipeline.mk

test: unit-tests
