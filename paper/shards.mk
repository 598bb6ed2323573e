# Shards and schedulers (docs/cluster.md). Included by paper/pipeline.mk.
#
# The shard plan of every MD run, data/plan/<run>[-fidelity].mk (tools/shard-plan.sh): its
# replicas, the time each averages, and their grouping into shards (replicas --first-replica ..),
# each estimated to need at most SHARD_HOURS of CPU from the scene's calibration, two short runs
# of it on this machine (data/calibration/). One shard writes data/<run>[-fidelity].json itself;
# several write data/<run>-shard<K>[-fidelity].json, which knudsen merge combines, bit for bit as
# one run of all the replicas. A plan is made once and kept: its replicas and times are in every
# output, and neither the cores, the nodes nor the order the shards ran in changes a bit.
# Plans are used at FIDELITY=paper, under a scheduler and by `make plan`; otherwise a run is
# one md command with the scene's replicas.
SCHEDULER         ?=
SHARD_HOURS       ?= 0.25
SHARD_RETRIES     ?= 2
SHARD_TIME_MARGIN ?= 1.5
SLURM_FLAGS       ?=
CORES             ?= $(JOBS)
ifneq ($(filter-out slurm,$(SCHEDULER)),)
  $(error SCHEDULER must be slurm or unset (got '$(SCHEDULER)'))
endif

# Goals that never need a plan (so that, e.g., make clean FIDELITY=paper calibrates nothing).
NOPLAN_GOALS := build build-pipeline deps-build deps-figures deps-report deps-sanitize deps-lint deps-slurm deps-test \
                format format-check test unit-tests bench sanitize-build sanitize fuzz fuzz-corpus bad-input \
                release-check release-checks release-claims bad-input-check test-slurm test-e2e limits-check \
                test-lane-release test-lane-sanitize clean distclean help
PLAN_GOALS := $(filter-out $(NOPLAN_GOALS),$(MAKECMDGOALS))
PLANNED := $(and $(if $(FROM_RELEASE),,yes),$(PLAN_GOALS),$(or $(filter paper,$(FIDELITY)),$(SCHEDULER),$(filter plan,$(MAKECMDGOALS))))
plan_of  = $(if $(PLANNED),data/plan/$(1)$(SFX).mk)

# A plan is remade when the settings that shape it change.
PLAN_SETTINGS      := data/plan/settings$(SFX).txt
PLAN_SETTINGS_TEXT := SHARD_HOURS=$(SHARD_HOURS) QUICK_SCALE=$(QUICK_SCALE) QUICK_REPLICAS=$(QUICK_REPLICAS) \
                      PAPER_DURATION=$(PAPER_DURATION)
ifneq ($(PLAN_GOALS),)
  $(call keep_value,$(PLAN_SETTINGS),$(PLAN_SETTINGS_TEXT))
endif

# The calibration of a scene, and the plan of its run at this fidelity.
data/calibration/%.json: $(SCENES)/%.json | $(KNUDSEN)
	@mkdir -p $(@D)
	tools/shard-plan.sh calibrate $(KNUDSEN) $< $@

data/plan/%$(SFX).mk: $(SCENES)/%.json data/calibration/%.json tools/shard-plan.sh $(PLAN_SETTINGS) | $(KNUDSEN)
	tools/shard-plan.sh plan $(KNUDSEN) $* $< data/calibration/$*.json $(call run_averaging,$*) $(SHARD_HOURS) $@

ifneq ($(PLANNED),)
  PLAN_FILES := $(MD_SCENES:%=data/plan/%$(SFX).mk)
  include $(PLAN_FILES)
endif

# A run its plan splits: data/<run>-shard<K>.json, one md command each, merged into data/<run>.json
# and .csv by the MD rule (pipeline.mk). A shard's plan entries are PLAN_*_<run>_<K>.
shard_files = $(if $(word 2,$(PLAN_SHARDS_$(1))),$(foreach k,$(PLAN_SHARDS_$(1)),data/$(1)-shard$(k)$(SFX).json))
shard_run   = $(firstword $(subst -shard, ,$(1)))
shard_key   = $(subst -shard,_,$(1))
SHARD_FILES := $(foreach r,$(MD_SCENES),$(call shard_files,$(r)))
md_merge    = $(KNUDSEN) merge $(call shard_files,$(1)) --out data/$(1)$(SFX).json --csv data/$(1)$(SFX).csv
.PRECIOUS: $(SHARD_FILES)
$(SHARD_FILES): data/%$(SFX).json: $(SCENES)/$$(call shard_run,$$*).json data/plan/$$(call shard_run,$$*)$(SFX).mk | $(KNUDSEN)
	$(call md_lock,$@) $(call md_launch,$*,$(call shard_key,$*),data/$*$(SFX)) $(KNUDSEN) md --scene $< \
	  $(call md_averaging,$(call shard_run,$*)) $(PLAN_FLAGS_$(call shard_key,$*)) \
	  $(call md_checkpoint,data/$*$(SFX)) --threads $(MD_THREADS) $(MD_QUIET) --out $@
	rm -f data/$*$(SFX).ckpt

# An MD run as a SLURM job: $(1) its name, $(2) its shard in the plan, $(3) its checkpoint stem.
ifeq ($(SCHEDULER),slurm)
  md_launch = tools/slurm-shard.sh --name knudsen-$(1) --cpu $(PLAN_CPU_$(2)) --checkpoint $(3).ckpt \
              --retries $(SHARD_RETRIES) --margin $(SHARD_TIME_MARGIN) --flags '$(SLURM_FLAGS)' --
  MD_QUIET := --quiet
endif

# The shards of every MD run at this fidelity, their estimated CPU time and the wall time on
# CORES cores, from the plans (which calibrate the scenes first, a few seconds each).
plan: $(PLAN_FILES)
	@echo "plan: FIDELITY=$(FIDELITY), at most SHARD_HOURS=$(SHARD_HOURS) CPU hours a shard, the CPU estimated" \
	  "from each scene's calibration on this machine (data/calibration/)"
	@tools/shard-plan.sh report $(CORES) $(PLAN_FILES)
