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
PAPER_START_COMMIT := 53be2ecf9273
PAPER_START_TREE := build-paper-start
PAPER_START_KNUDSEN ?= $(PAPER_START_TREE)/build/knudsen
# The first round is 5e7 / 2^12 t0, so that the doubling rounds end exactly at the paper's 5e7.
PAPER_START_FLAGS := --init homogeneous --transient 0 --duration 12207.03125 --max-duration 5e7 \
  --after-clustering 1e6 --replicas 4 --bin 10 --trace-every 1000

.PHONY: paper-start
paper-start: $(PAPER_START_SCENES:%=$(PAPER_START_DIR)/%.json)

$(PAPER_START_TREE)/build/knudsen:
	test -d $(PAPER_START_TREE)/src || git worktree add --detach $(PAPER_START_TREE)/src $(PAPER_START_COMMIT)
	cmake -S $(PAPER_START_TREE)/src -B $(PAPER_START_TREE)/build -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(PAPER_START_TREE)/build -j $(JOBS) --target knudsen

$(PAPER_START_DIR)/%.json: paper/scenes/%.json paper/first-passage.mk | $(PAPER_START_KNUDSEN)
	nice -n 19 $(PAPER_START_KNUDSEN) md --scene $< $(PAPER_START_FLAGS) --threads 1 \
	  --checkpoint $(PAPER_START_DIR)/$*.ckpt --checkpoint-every 600 \
	  --partial $(PAPER_START_DIR)/$*-partial.json \
	  $(if $(wildcard $(PAPER_START_DIR)/$*.ckpt),--resume $(PAPER_START_DIR)/$*.ckpt) --out $@
