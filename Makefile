# knudsen: the top-level driver. `make all` reproduces every figure and the report;
# `make test` runs the unit tests and the figure-data checks. See README.md.
BUILD   ?= build
JOBS    ?= 2
KNUDSEN := $(BUILD)/knudsen
CMAKE_FLAGS ?=

.PHONY: build deps-build deps-figures deps-report test unit-tests bench sanitize clean distclean help
.DEFAULT_GOAL := build

help:
	@echo "make             build $(KNUDSEN) (and its tests) in $(BUILD)/"
	@echo "make all         reproduce every figure and paper/report.pdf (FIDELITY=quick|default|paper)"
	@echo "make test        unit tests, then the figure-data checks at FIDELITY=quick"
	@echo "make bench       engine speed (collisions per second) and solver work-precision"
	@echo "make clean       remove generated data, figures and the report"

deps-build:
	@tools/ensure-packages.sh build
deps-figures:
	@tools/ensure-packages.sh build figures
deps-report:
	@tools/ensure-packages.sh build figures report

$(BUILD)/CMakeCache.txt: CMakeLists.txt | deps-build
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps-build $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

unit-tests: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD)/knudsen-bench-*; do echo "== $$b"; $$b || exit 1; done

# The unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer, in their own tree.
sanitize: deps-build
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNUDSEN_SANITIZE=ON
	cmake --build build-sanitize -j $(JOBS)
	ctest --test-dir build-sanitize --output-on-failure -j $(JOBS)

distclean: clean
	rm -rf $(BUILD) build-sanitize

# The figures, the data behind them and the report.
-include paper/pipeline.mk

test: unit-tests
