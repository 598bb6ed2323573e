# knudsen: the top-level driver. `make all` reproduces every figure and the report;
# `make test` runs the unit tests and the figure-data checks. See README.md.
# NATIVE=1: an opt-in build for this machine's processor (-march=native) in its own tree; a
# different binary, so bit-identity with the portable build is not promised.
NATIVE  ?= 0
ifeq ($(NATIVE),1)
BUILD   ?= build-native
CMAKE_FLAGS += -DKNUDSEN_NATIVE=ON
endif
BUILD   ?= build
JOBS    ?= 2
KNUDSEN := $(BUILD)/knudsen
CMAKE_FLAGS ?=

.PHONY: bench-reference reference build build-pipeline deps-build deps-figures deps-report deps-sanitize deps-lint deps-slurm \
        deps-test format format-check test unit-tests bench sanitize-build sanitize fuzz fuzz-corpus bad-input bad-input-check \
        test-slurm test-e2e clean distclean help
.DEFAULT_GOAL := build

help:
	@echo "make             build $(KNUDSEN) (and its tests) in $(BUILD)/"
	@echo "make all         every figure and paper/report.pdf: the release where it holds, the rest at default fidelity"
	@echo "                 (FIDELITY=quick|default|paper: every scene run at that level)"
	@echo "make test        format-check, unit tests, figure-data checks at FIDELITY=quick, release-check, limits-check, paper-start-check, test-e2e, test-slurm, sanitize, fuzz, bad-input-check"
	@echo "make test-e2e    the main job in a fresh clone of HEAD: make all from the release, again, one scene edited, two makes on one run"
	@echo "make from-release  every figure and the report at paper fidelity from results/paper/, without MD"
	@echo "make release-check this binary against the release's state fingerprint, and the checks on its data"
	@echo "make plan        the MD shards of FIDELITY=... with their estimated CPU, and the wall time on CORES=K cores"
	@echo "make test-slurm  the quick MD data through a one-node SLURM started here, against the local run (root)"
	@echo "make bench       instructions per collision (callgrind), engine speed (collisions/s, ns per collision beside the floor"
	@echo "                 of an event) and solver work-precision"
	@echo "make NATIVE=1    build for this processor (-march=native) in build-native/ (opt-in)"
	@echo "make sanitize    unit tests (without [long]) under AddressSanitizer + UBSan, in build-sanitize/"
	@echo "make fuzz        libFuzzer on the parsing and on damaged checkpoints, FUZZ_SECONDS (60) each"
	@echo "make fuzz-corpus merge the inputs the last make fuzz found into tests/fuzz/corpus/NAME/"
	@echo "make bad-input   regenerate docs/bad-input.md by running every bad input (fails on a crash or hang)"
	@echo "make bad-input-check  the same inputs through the sanitized binary, against docs/bad-input.md"
	@echo "make format      lay out every C++ source as .clang-format says (make format-check: only look)"
	@echo "make clean       remove generated data, figures and the report"

deps-build:
	@tools/ensure-packages.sh build
deps-figures:
	@tools/ensure-packages.sh build figures
deps-report:
	@tools/ensure-packages.sh build figures report
deps-sanitize:
	@tools/ensure-packages.sh build sanitize
deps-lint:
	@tools/ensure-packages.sh lint
deps-slurm:
	@tools/ensure-packages.sh slurm
# Every package make test needs, installed at once before its lanes run side by side (two apt-gets
# at once would fight over dpkg's lock).
deps-test:
	@tools/ensure-packages.sh build figures report sanitize lint slurm

$(BUILD)/CMakeCache.txt: CMakeLists.txt | deps-build
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

# (Under a lock: make test's two lanes may both ask for the release build.)
build: deps-build $(BUILD)/CMakeCache.txt
	flock $(BUILD)/build.lock cmake --build $(BUILD) -j $(JOBS)

# Only what the pipeline runs: knudsen and the two work-precision benchmarks, not the tests
# (about half of a fresh build).
# PREBUILT=1 takes them from $(BUILD) as they are, built from another checkout of the same
# sources (make test-e2e runs a fresh clone's pipeline with the binaries of the tree under test).
PIPELINE_TARGETS := knudsen knudsen-bench-hydro_work_precision knudsen-bench-md_work_precision
ifeq ($(PREBUILT),1)
build-pipeline:
	@for t in $(PIPELINE_TARGETS); do test -x $(BUILD)/$$t || { echo "PREBUILT=1: no $(BUILD)/$$t" >&2; exit 2; }; done
else
build-pipeline: deps-build $(BUILD)/CMakeCache.txt
	flock $(BUILD)/build.lock cmake --build $(BUILD) -j $(JOBS) --target $(PIPELINE_TARGETS)
endif

# ctest runs each Catch2 test by its name, and a name it splits (at a ';') or joins (an unbalanced
# bracket) matches no test, which Catch2 passes: so every test must be registered as one.
unit-tests: build
	@n=$$(ctest --test-dir $(BUILD) -N | sed -n 's/^Total Tests: //p'); \
	  m=$$($(BUILD)/knudsen-tests --list-test-names-only | grep -c .); [ "$$n" = "$$m" ] || { \
	  echo "unit-tests: ctest registers $$n tests, knudsen-tests has $$m: a test name with ';' or an unbalanced bracket" >&2; exit 1; }
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# First the instructions per collision (bench/instructions.sh, callgrind; skipped without
# valgrind), then the timed benchmarks.
bench: build
	@bench/instructions.sh $(BUILD)
	@for b in $(BUILD)/knudsen-bench-*; do echo "== $$b"; $$b || exit 1; done

# Default-fidelity summaries against long reference runs of other seeds (README, Benchmarks).
# A reference is seed 9001 (the scenes use 1) over ten times the scene's default averaging time,
# as replicas x t0 each; the four take about half a CPU hour and are made once, by make reference.
REF ?= data/reference
REF_SCENES := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
ref_run_fig4-e0.999 := 16 250000
ref_run_fig4-e0.9995 := 16 250000
ref_run_fig5-N187 := 16 625000
ref_run_fig5-N567 := 8 250000
reference: $(foreach s,$(REF_SCENES),$(REF)/$(s)-long.json)
$(REF)/%-long.json: paper/scenes/%.json | build
	@mkdir -p $(REF)
	$(KNUDSEN) md --scene $< --replicas $(word 1,$(ref_run_$*)) --duration $(word 2,$(ref_run_$*)) \
	  --seed 9001 --threads $(JOBS) --out $@ --csv $(@:.json=.csv)
bench-reference: build reference
	$(MAKE) --no-print-directory FIDELITY=default $(foreach s,$(REF_SCENES),data/$(s)-default.json)
	KNUDSEN=$(KNUDSEN) bench/against-reference.sh --ref $(REF) --scenes "$(REF_SCENES)"

# The sanitizers and the fuzzer share one clang tree, build-sanitize/: AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer at -O1, every report fatal.
SAN := build-sanitize
export UBSAN_OPTIONS ?= print_stacktrace=1
$(SAN)/CMakeCache.txt: CMakeLists.txt | deps-sanitize
	cmake -S . -B $(SAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DKNUDSEN_SANITIZE=ON -DKNUDSEN_FUZZ=ON

sanitize-build: deps-sanitize $(SAN)/CMakeCache.txt
	cmake --build $(SAN) -j $(JOBS) --target knudsen knudsen-tests $(FUZZ_TARGETS:%=knudsen-fuzz-%)

# The unit tests, sanitized. Left out: the [long] ones (minutes even unsanitized) and the
# kill-and-resume test (40 runs of the binary, 90 s sanitized); the checkpoint code it drives runs
# sanitized in "A saved and loaded run continues bit-identically" and in bad-input-check.
# The rest runs as two processes side by side, the [runs] tests and the others (about 70 and 95
# CPU s sanitized), each with its own log, printed whole when it fails.
SANITIZE_PARTS := "[runs]~[long]~[kill]" "~[runs]~[long]~[kill]"
sanitize: sanitize-build
	@i=0; pids=; for part in $(SANITIZE_PARTS); do i=$$((i + 1)); \
	  $(SAN)/knudsen-tests "$$part" > $(SAN)/sanitize-$$i.log 2>&1 & pids="$$pids $$!"; \
	done; rc=0; for p in $$pids; do wait $$p || rc=1; done; \
	for f in $(SAN)/sanitize-*.log; do \
	  if [ $$rc != 0 ]; then cat $$f; else echo "sanitize: $$(head -1 $$f): $$(tail -2 $$f | head -1)"; fi; \
	done; exit $$rc

# The fuzzers (tests/fuzz/NAME_fuzz.cpp): libFuzzer on the scene-file and command-line parsing
# (params) and on resuming from a damaged checkpoint (checkpoint), each for FUZZ_SECONDS, starting
# from its committed corpus tests/fuzz/corpus/NAME/. A crash, a leak, a sanitizer report or an
# input taking over 10 s fails, leaving the input as build-sanitize/fuzz/NAME-crash-*. New inputs
# go to build-sanitize/fuzz/NAME-found/; `make fuzz-corpus` merges them into minimal corpora
# (commit them).
FUZZ_TARGETS := $(patsubst tests/fuzz/%_fuzz.cpp,%,$(wildcard tests/fuzz/*_fuzz.cpp))
FUZZ_SECONDS ?= 60
# The fuzzers run side by side, each with its log ($(SAN)/fuzz/NAME.log), printed when it fails.
fuzz: sanitize-build
	rm -rf $(SAN)/fuzz && mkdir -p $(SAN)/fuzz
	@pids=; for t in $(FUZZ_TARGETS); do \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; mkdir -p $(SAN)/fuzz/$$t-found tests/fuzz/corpus/$$t; \
	  (cd $(SAN)/fuzz && ../knudsen-fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -max_len=512 -timeout=10 \
	    -print_final_stats=1 -artifact_prefix=$$t- $$t-found $(CURDIR)/tests/fuzz/corpus/$$t \
	    > $$t.log 2>&1 || { cat $$t.log; exit 1; }) & pids="$$pids $$!"; \
	done; rc=0; for p in $$pids; do wait $$p || rc=1; done; \
	for t in $(FUZZ_TARGETS); do echo "fuzz: $$t: $$(grep -m1 'stat::number_of_executed_units' $(SAN)/fuzz/$$t.log)"; done; \
	exit $$rc

fuzz-corpus: sanitize-build
	@for t in $(FUZZ_TARGETS); do \
	  rm -rf $(SAN)/fuzz/$$t-merged && mkdir -p $(SAN)/fuzz/$$t-merged $(SAN)/fuzz/$$t-found tests/fuzz/corpus/$$t; \
	  (cd $(SAN)/fuzz && ../knudsen-fuzz-$$t -merge=1 -max_len=512 $$t-merged $(CURDIR)/tests/fuzz/corpus/$$t $$t-found) \
	    || exit 1; \
	  rm -rf tests/fuzz/corpus/$$t && mv $(SAN)/fuzz/$$t-merged tests/fuzz/corpus/$$t; \
	done

# Every bad input tried, run through the binary, with what the user sees: docs/bad-input.md.
bad-input: build
	tools/bad-input-table.sh $(KNUDSEN) docs/bad-input.md

# The same inputs through the sanitized binary; fails on a crash, a hang, a sanitizer report, a
# file left behind, or when docs/bad-input.md no longer says what the program does.
bad-input-check: sanitize-build
	tools/bad-input-table.sh $(SAN)/knudsen $(SAN)/bad-input.md
	@diff docs/bad-input.md $(SAN)/bad-input.md >/dev/null || { \
	  echo "docs/bad-input.md is out of date (diff docs/bad-input.md $(SAN)/bad-input.md); run make bad-input" >&2; exit 1; }

# Every C++ source laid out as .clang-format says; `make format` rewrites them so.
SOURCES = $(shell git ls-files '*.cpp' '*.h' 2>/dev/null)
format-check: deps-lint
	@clang-format --dry-run -Werror $(SOURCES) || { echo "sources not formatted: run make format" >&2; exit 1; }
format: deps-lint
	clang-format -i $(SOURCES)

distclean: clean
	rm -rf $(BUILD) $(SAN) build-native

# The figures, the data behind them and the report.
-include paper/pipeline.mk
-include paper/sweep.mk
-include paper/first-passage.mk

# The pipeline through SCHEDULER=slurm on a one-node SLURM started for the test and stopped after
# it (tools/slurm-test.sh): the quick MD data against the local run, and a shard stopped by
# SIGTERM, resumed and merged.
test-slurm: deps-slurm build
	tools/slurm-test.sh $(KNUDSEN)

# What CI runs (.ci/run), as two lanes side by side so that neither core idles while the other
# lane runs a serial step (docs/testing.md): the release build and what runs it, and the sanitized
# tree, then the SLURM test (on the release build and check-quick's data, long made by then), so
# that the two lanes take about as long. Every line says its lane; each stage is followed by its
# wall and CPU time; any failure fails the test.
TEST_LANE_RELEASE  := build unit-tests check-quick release-check limits-check paper-start-check test-e2e
TEST_LANE_SANITIZE := sanitize-build sanitize fuzz bad-input-check test-slurm
test: FUZZ_SECONDS = 20
test: format-check deps-test
	@echo "make test: two lanes side by side: [release] $(TEST_LANE_RELEASE); [sanitize] $(TEST_LANE_SANITIZE)"
	@$(MAKE) --no-print-directory -j2 FUZZ_SECONDS=$(FUZZ_SECONDS) test-lane-release test-lane-sanitize
	@echo "stages: $(words format-check $(TEST_LANE_RELEASE) $(TEST_LANE_SANITIZE)) passed, 0 failed"
.PHONY: test-lane-release test-lane-sanitize
test-lane-release:
	@tools/test-lane.sh release "$(MAKE) --no-print-directory -j1" $(TEST_LANE_RELEASE)
test-lane-sanitize:
	@tools/test-lane.sh sanitize "$(MAKE) --no-print-directory -j1 FUZZ_SECONDS=$(FUZZ_SECONDS)" $(TEST_LANE_SANITIZE)

# The main job end to end in a fresh clone of HEAD, with this build's binary (tools/e2e-test.sh):
# make all from the release, a second make all, one scene edited, two makes on one MD run.
test-e2e: deps-report build-pipeline
	tools/e2e-test.sh $(BUILD)
