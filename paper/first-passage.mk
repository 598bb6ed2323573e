# From the paper's start: every paper scene run from the homogeneous start (the paper's random
# positions and velocities), 4 replicas each, until each replica has clustered for good and
# averaged 1e6 t0 beyond, or has run the paper's 5e7 t0 (observers/cluster_state.h for the
# state and its clustering time, md --after-clustering for the stopping rule).
#
# The runs are long (hours of CPU in all) and resume from checkpoints kept beside their results
# in results/paper-start/: `make paper-start` starts or resumes every scene's run; SIGTERM or
# Ctrl-C saves the checkpoint (exit 75) and the same command goes on later, on any machine.
# A checkpoint is resumed only by the binary that wrote it, so these runs use the binary of the
# commit that started them, built in its own tree (build-paper-start/) from that commit.
# While a run is going, <scene>-partial.json holds its result after the last completed round.
PAPER_START_SCENES := fig1 fig3a fig3b fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
PAPER_START_DIR := results/paper-start
# A checkpoint is resumed only by the binary that wrote it, so each scene names the commit whose
# binary made (or is making) its run, built in its own tree $(PAPER_START_TREE)/<commit>/, and
# new runs take PAPER_START_COMMIT's. The finished runs and fig5-N567's are 53be2ecf9273's;
# fig5-N187 runs with 1d6fa816ba94, whose expansion digest is bounded (the earlier binary's list
# of expansions grew by millions of entries while several rods were in the gas).
PAPER_START_COMMIT := 1d6fa816ba94
PAPER_START_EARLIER := 53be2ecf9273
PAPER_START_BY_EARLIER := fig1 fig3a fig3b fig4-e0.999 fig4-e0.9995 fig5-N567 packed
paper_start_commit = $(if $(filter $(1),$(PAPER_START_BY_EARLIER)),$(PAPER_START_EARLIER),$(PAPER_START_COMMIT))
PAPER_START_TREE := build-paper-start
# The first round is 5e7 / 2^12 t0, so that the doubling rounds end exactly at the paper's 5e7.
PAPER_START_FLAGS := --init homogeneous --transient 0 --duration 12207.03125 --max-duration 5e7 \
  --after-clustering 1e6 --replicas 4 --bin 10 --trace-every 1000

# The reference from the packed start (the release's start) at two of the scenes, with the same
# observer and rounds, over 1.5625e6 t0 a replica: what the state and its escapes look like in
# the steady state the release measured. A few CPU minutes.
PAPER_START_PACKED := fig4-e0.9995 fig5-N187
PAPER_START_PACKED_FLAGS := --init cluster --transient 0 --duration 12207.03125 --max-duration 1562500 \
  --replicas 4 --bin 10 --trace-every 1000

# Run control, which a checkpoint does not hold (a resumed run may change it): the threads of each
# scene's run (up to its 4 replicas) and a launcher, e.g. PAPER_START_LAUNCH="srun --ntasks=1
# --cpus-per-task=4" inside a SLURM allocation.
PAPER_START_THREADS ?= 1
PAPER_START_LAUNCH ?=

# Everything a scene's result depends on besides its scene, rewritten only when it changes (the
# packed-start reference is 53be2ecf9273's, as `packed` above).
paper_start_key = mkdir -p $(dir $(1)) && { echo '$(2)' | cmp -s - $(1) || echo '$(2)' > $(1); }
$(foreach s,$(PAPER_START_SCENES),$(shell $(call paper_start_key,$(PAPER_START_DIR)/keys/$(s).txt,$(call paper_start_commit,$(s)) $(PAPER_START_FLAGS))))
$(shell $(call paper_start_key,$(PAPER_START_DIR)/packed/key.txt,$(call paper_start_commit,packed) $(PAPER_START_PACKED_FLAGS)))

.PHONY: paper-start paper-start-plan
paper-start: $(PAPER_START_SCENES:%=$(PAPER_START_DIR)/%.json)

# The rules that run MD are read only for these goals, so that the report, which reads the
# results, never starts or builds anything for them. A run builds the binary its key names (the
# key's first word) before it starts.
ifneq ($(filter paper-start $(PAPER_START_DIR)/% $(PAPER_START_TREE)/%,$(MAKECMDGOALS)),)
$(PAPER_START_TREE)/%/build/knudsen:
	test -d $(PAPER_START_TREE)/$*/src || git worktree add --detach $(PAPER_START_TREE)/$*/src $*
	cmake -S $(PAPER_START_TREE)/$*/src -B $(PAPER_START_TREE)/$*/build -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(PAPER_START_TREE)/$*/build -j $(JOBS) --target knudsen
.PRECIOUS: $(PAPER_START_TREE)/%/build/knudsen

paper_start_binary = $(PAPER_START_TREE)/$$(cut -d' ' -f1 $(1))/build/knudsen
$(PAPER_START_DIR)/%.json: paper/scenes/%.json $(PAPER_START_DIR)/keys/%.txt
	$(MAKE) --no-print-directory $(call paper_start_binary,$(word 2,$^))
	$(PAPER_START_LAUNCH) nice -n 19 $(call paper_start_binary,$(word 2,$^)) md --scene $< $(PAPER_START_FLAGS) \
	  --threads $(PAPER_START_THREADS) \
	  --checkpoint $(PAPER_START_DIR)/$*.ckpt --checkpoint-every 600 \
	  --partial $(PAPER_START_DIR)/$*-partial.json \
	  $(if $(wildcard $(PAPER_START_DIR)/$*.ckpt),--resume $(PAPER_START_DIR)/$*.ckpt) --out $@

$(PAPER_START_DIR)/packed/%.json: paper/scenes/%.json $(PAPER_START_DIR)/packed/key.txt
	@mkdir -p $(@D)
	$(MAKE) --no-print-directory $(call paper_start_binary,$(word 2,$^))
	nice -n 19 $(call paper_start_binary,$(word 2,$^)) md --scene $< $(PAPER_START_PACKED_FLAGS) --quiet --out $@
paper-start: $(PAPER_START_PACKED:%=$(PAPER_START_DIR)/packed/%.json)
endif

# The report's section "From the paper's start": the runs' clustering times as they stand (a run
# still going is read from its result after its last completed round and marked as running).
PAPER_START_NUMBERS := paper/generated/paper-start-numbers.tex
PAPER_START_PACKED_NUMBERS := paper/generated/packed-start-numbers.tex
paper_start_comma := ,
paper_start_space := $(paper_start_comma:,=) $(paper_start_comma:,=)
paper_start_join = $(subst $(paper_start_space),$(paper_start_comma),$(strip $(1)))
# The state after clustering is compared with the release's run of the same scene (from the
# packed start, 5e7 t0), where it has the replicas for errors.
$(PAPER_START_NUMBERS) $(PAPER_START_PACKED_NUMBERS) &: \
    $(wildcard $(PAPER_START_SCENES:%=$(PAPER_START_DIR)/%*.json) $(PAPER_START_PACKED:%=$(PAPER_START_DIR)/packed/%.json)) \
    $(PAPER_START_SCENES:%=data/release/%-paper.json) $(KNUDSEN)
	mkdir -p paper/generated data
	$(KNUDSEN) passage --dir $(PAPER_START_DIR) \
	  --scenes $(call paper_start_join,$(PAPER_START_SCENES)) --reference 'data/release/%-paper.json' \
	  --out data/paper-start.json --numbers $(PAPER_START_NUMBERS)
	$(KNUDSEN) passage --dir $(PAPER_START_DIR)/packed \
	  --scenes $(call paper_start_join,$(PAPER_START_PACKED)) \
	  --stem packedstart --out data/paper-start-packed.json --numbers $(PAPER_START_PACKED_NUMBERS)
$(REPORT): $(PAPER_START_NUMBERS) $(PAPER_START_PACKED_NUMBERS)

# The published table (results/paper-start/passage.json), made from the runs as they stand, and
# make test's check that this binary makes the published runs and table (tools/paper-start-check.sh:
# fig3a's replica 0 again, a few CPU seconds).
PAPER_START_TABLE := $(PAPER_START_DIR)/passage.json
PAPER_START_CHECK_SCENE := fig3a
.PHONY: paper-start-publish paper-start-check
paper-start-publish: $(KNUDSEN)
	$(KNUDSEN) passage --dir $(PAPER_START_DIR) --scenes $(call paper_start_join,$(PAPER_START_SCENES)) \
	  --out $(PAPER_START_TABLE)
paper-start-check: build-pipeline
	tools/paper-start-check.sh $(KNUDSEN) $(PAPER_START_DIR) $(call paper_start_join,$(PAPER_START_SCENES)) \
	  $(PAPER_START_CHECK_SCENE) $(BUILD)/paper-start-check

# What is left of the runs, in CPU hours, and the wall time on CORES cores (default 64).
paper-start-plan: $(KNUDSEN)
	@mkdir -p data
	@$(KNUDSEN) passage --dir $(PAPER_START_DIR) \
	  --scenes $(call paper_start_join,$(PAPER_START_SCENES)) \
	  --out data/paper-start.json --cores $(or $(CORES),64)
