# The literate pipeline: data/ from the binary and paper/scenes/, figures/ from figures/*.gp,
# paper/report.pdf from paper/report.tex. Included by the top-level Makefile; see
# README.md, "Reproducing the figures".
#
#   make all      [FIDELITY=quick|default|paper]   every figure and the report, on $(JOBS) cores
#   make data | md-data | figures | report | check | clean
#   make plan     [FIDELITY=...] [CORES=K]          the MD shards, their CPU and the wall time on K cores
#   make ... SCHEDULER=slurm [SLURM_FLAGS=...]      every MD shard as a SLURM job (README, "On a cluster")
#
# Every data file carries its fidelity in its name (data/fig1-quick.json, data/fig1.json,
# data/fig1-paper.json), so the levels never overwrite one another.

FIDELITY ?= best
SCENES   := paper/scenes
# Quick: 1/20 of each scene's total averaging time, for CI, in at most QUICK_REPLICAS replicas:
# the cut takes replicas before length, since a replica's length decides which of the cluster's
# rare slow expansions it can meet (at 1/20 of their length, fig5-N187's 8 replicas of 6250 t0
# met none, and no hydrodynamic profile was as sharp as theirs), while 4 replicas still give
# their scatter 3 degrees of freedom. Paper: the paper's 5e7 t0 for every profile, in all over
# its replicas (the shard plan below splits it).
QUICK_SCALE    := 0.05
QUICK_REPLICAS := 4
PAPER_DURATION := 5e7
# The x_CM traces and the configurations of Fig. 1(a, b) show a window of the dynamics, the same
# at every fidelity.
TRACE_SCENES := fig3a fig3b fig1ab

# best (make all's own level): every MD run the release holds for an unchanged scene is taken
# from it, the others are run at default fidelity (below, "Where each MD run comes from").
# quick, default and paper force that level on every run. RUN_FIDELITY: the level of the runs
# this build makes.
ifeq ($(FIDELITY),best)
  SFX :=
  RUN_FIDELITY := default
else ifeq ($(FIDELITY),quick)
  SFX := -quick
else ifeq ($(FIDELITY),default)
  SFX := -default
else ifeq ($(FIDELITY),paper)
  SFX := -paper
else
  $(error FIDELITY must be best, quick, default or paper (got '$(FIDELITY)'))
endif
RUN_FIDELITY ?= $(FIDELITY)

# At paper fidelity, and under a scheduler, the runs write a checkpoint every 10 minutes and when
# stopped by SIGTERM or SIGINT, and resume from it (a checkpoint of other parameters is refused
# with a message naming it); under a scheduler tools/slurm-shard.sh adds the --resume.
md_checkpoint = $(if $(or $(filter paper,$(FIDELITY)),$(SCHEDULER)),--checkpoint $(1).ckpt --checkpoint-every 600 $(if $(SCHEDULER),,$(if $(wildcard $(1).ckpt),--resume $(1).ckpt)))

# How an MD run (data/<run>) averages at this fidelity: "scale S", every replica the scene's
# duration times S; "cut S,K", the scene's total averaging time times S in at most K of its R
# replicas (each the scene's duration times S R/min(R, K)); or "total T", T t0 over all its
# replicas as the shard plan splits them.
run_averaging = $(if $(filter $(1),$(TRACE_SCENES)),scale 1,$(if $(filter quick,$(FIDELITY)),cut $(QUICK_SCALE)$(comma)$(QUICK_REPLICAS),$(if $(filter paper,$(FIDELITY)),total $(PAPER_DURATION),scale 1)))
comma := ,
# Its md flags: the averaging time (a planned run's from its plan); for a run of one shard also
# its replicas, where the plan changes them.
averaging_mode  = $(firstword $(call run_averaging,$(1)))
averaging_value = $(lastword $(call run_averaging,$(1)))
md_averaging = $(if $(filter total,$(call averaging_mode,$(1))),--duration $(PLAN_DURATION_$(1)),$(if $(filter cut,$(call averaging_mode,$(1))),$(if $(PLANNED),--duration $(PLAN_DURATION_$(1)),--duration-scale $(firstword $(subst $(comma), ,$(call averaging_value,$(1)))) --replicas-at-most $(lastword $(subst $(comma), ,$(call averaging_value,$(1))))),$(if $(filter-out 1,$(call averaging_value,$(1))),--duration-scale $(call averaging_value,$(1)))))
md_fidelity  = $(strip $(call md_averaging,$(1)) $(PLAN_FLAGS_$(1)_0))

# --- shards and schedulers (README, "On a cluster") --------------------------------------------
# The shard plan of every MD run, data/plan/<run>[-fidelity].mk (tools/shard-plan.sh): its
# replicas, the time each averages, and their grouping into shards (replicas --first-replica ..),
# each estimated to need at most SHARD_HOURS of CPU from the scene's calibration, two short runs
# of it on this machine (data/calibration/). One shard writes data/<run>[-fidelity].json as ever;
# several write data/<run>-shard<K>[-fidelity].json, which knudsen merge combines, bit for bit as
# one run of all the replicas. A plan is made once and kept: its replicas and times are in every
# output, and neither the cores, the nodes nor the order the shards ran in changes a bit.
# Plans are used at FIDELITY=paper, under a scheduler and by `make plan`; otherwise the runs are
# as they always were.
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
NOPLAN_GOALS := build build-pipeline deps-build deps-figures deps-report deps-sanitize deps-lint deps-slurm deps-test format \
                format-check test unit-tests bench sanitize-build sanitize fuzz fuzz-corpus bad-input release-check release-checks \
                release-claims bad-input-check test-slurm test-e2e limits-check test-lane-release test-lane-sanitize clean distclean help
PLANNED := $(and $(if $(FROM_RELEASE),,yes),$(filter-out $(NOPLAN_GOALS),$(MAKECMDGOALS)),$(or $(filter paper,$(FIDELITY)),$(SCHEDULER),$(filter plan,$(MAKECMDGOALS))))
plan_of  = $(if $(PLANNED),data/plan/$(1)$(SFX).mk)
# A plan is remade when these settings change.
PLAN_SETTINGS      := data/plan/settings$(SFX).txt
PLAN_SETTINGS_TEXT := SHARD_HOURS=$(SHARD_HOURS) QUICK_SCALE=$(QUICK_SCALE) QUICK_REPLICAS=$(QUICK_REPLICAS) PAPER_DURATION=$(PAPER_DURATION)
ifneq ($(filter-out $(NOPLAN_GOALS),$(MAKECMDGOALS)),)
  $(shell mkdir -p data/plan data/calibration && { echo '$(PLAN_SETTINGS_TEXT)' | cmp -s - $(PLAN_SETTINGS) \
    || echo '$(PLAN_SETTINGS_TEXT)' > $(PLAN_SETTINGS); })
endif

ifeq ($(SCHEDULER),slurm)
  # An MD run as a SLURM job: $(1) its name, $(2) its shard in the plan, $(3) its checkpoint stem.
  md_launch = tools/slurm-shard.sh --name knudsen-$(1) --cpu $(PLAN_CPU_$(2)) --checkpoint $(3).ckpt \
              --retries $(SHARD_RETRIES) --margin $(SHARD_TIME_MARGIN) --flags '$(SLURM_FLAGS)' --
  MD_QUIET := --quiet
endif

# C is fitted once, on the N = 187, e = 0.9999 profile, and reused by every other hydro run.
C_SCENE := fig5-N187
C_FILE  := data/$(C_SCENE)-hydro$(SFX).json
fitted_C = $$($(KNUDSEN) extract --in $(C_FILE) --key /meta/C)

# The sweep whose map the report's section "Beyond the paper" reads (paper/sweep.mk).
REPORT_SWEEP := limits

MD_SCENES    := fig1 fig1ab fig3a fig3b fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
HYDRO_SCENES := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
FIGURES      := fig1ab fig1 fig2 fig3 fig4 fig5 fig6 fig7 exact-vs-shooting ideal-gas transition-width rare-events work-precision \
                md-work-precision

# The MD work-precision benchmark (N = 20, e = 0.99): the reference length and the averaging
# times compared with it, in t0. Quick: a short reference, so the whole run takes seconds.
ifeq ($(FIDELITY),quick)
  MDWP_FLAGS := --reference 4e5 --durations 1e3,3e3,1e4,3e4
else
  MDWP_FLAGS := --reference 4e6 --durations 1e3,3e3,1e4,3e4,1e5,3e5
endif

d = data/$(1)$(SFX)
MD_DATA     := $(foreach s,$(MD_SCENES),$(call d,$(s)).json)
HYDRO_DATA  := $(foreach s,$(HYDRO_SCENES),$(call d,$(s)-hydro).json)
MODEL_DATA  := $(HYDRO_DATA) $(call d,fig5-N187-shooting).json $(call d,fig5-N187-ideal).json \
               $(call d,fig5-N567-hybrid).json $(call d,fig5-N567-hybrid-footnote).json
# The fit of C with error weights, quoted beside the unweighted one the figures use.
ERRFIT_DATA := $(call d,$(C_SCENE)-hydro-errfit).json $(call d,$(C_SCENE)-ideal-errfit).json
# C fitted again on the N = 567 profile alone, with the C scene's weights, beside the one C.
CFIT_DATA   := $(call d,fig5-N567-Cfit).json
BENCH_DATA  := $(call d,work-precision).json $(call d,md-work-precision).json
COLLISION_DATA := $(call d,fig2).json
CHECK_DATA  := $(MD_DATA) $(MODEL_DATA) $(COLLISION_DATA)
ALL_DATA    := $(CHECK_DATA) $(ERRFIT_DATA) $(CFIT_DATA) $(BENCH_DATA)
REPORT      := paper/report$(SFX).pdf
NUMBERS     := paper/generated/report$(SFX)-numbers.tex
# The claims table as data, beside the report (src/pipeline/claims.h, docs/claims.md).
CLAIMS      := paper/claims$(SFX).json
WIDTHS      := $(call d,transition-width).dat

# Which data each figure draws.
FIG_DATA_fig1 := $(call d,fig1).csv
FIG_DATA_fig1ab := $(call d,fig1ab-a).dat $(call d,fig1ab-b).dat $(call d,fig1ab-geometry).dat
FIG_DATA_fig2 := $(call d,fig2).csv
FIG_DATA_fig3 := $(call d,fig3a-trace).dat $(call d,fig3b-trace).dat
FIG_DATA_fig4 := $(foreach s,fig4-e0.999 fig4-e0.9995 fig5-N187,$(call d,$(s)).csv $(call d,$(s)-hydro).csv)
FIG_DATA_fig5 := $(foreach s,fig5-N187 fig5-N567,$(call d,$(s)).csv $(call d,$(s)-hydro).csv)
FIG_DATA_fig6 := $(call d,fig5-N187).csv $(call d,fig5-N187-hydro).csv
FIG_DATA_fig7 := $(call d,fig5-N567).csv $(call d,fig5-N567-hybrid).csv $(call d,fig5-N567-hybrid-footnote).csv
FIG_DATA_exact-vs-shooting := $(call d,fig5-N187-hydro).csv $(call d,fig5-N187-shooting).csv
FIG_DATA_ideal-gas := $(call d,fig5-N187).csv $(call d,fig5-N187-hydro).csv $(call d,fig5-N187-ideal).csv
FIG_DATA_transition-width := $(WIDTHS)
RARE_SCENES := fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
FIG_DATA_rare-events := $(foreach s,$(RARE_SCENES),$(call d,$(s)-launches).dat $(call d,$(s)-depths).dat)
FIG_DATA_work-precision := $(call d,work-precision).dat $(call d,work-precision-exact).dat
FIG_DATA_md-work-precision := $(call d,md-work-precision).dat

# The convergence figure: the summaries of nested prefixes of the Fig. 4/5 scenes' batch series
# (knudsen convergence), from the runs above, no new MD; and the distributions of every MD
# scene's expansions (knudsen expansions).
CONV_SCENES  := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
CONV_DATA    := $(foreach s,$(CONV_SCENES),$(call d,$(s)-convergence).json)
EXPSTAT_DATA := $(foreach s,$(RARE_SCENES),$(call d,$(s)-expansion-stats).json)
ALL_DATA     += $(CONV_DATA) $(EXPSTAT_DATA)
FIGURES      += convergence expansions gas-episodes
FIG_DATA_convergence := $(CONV_DATA:.json=.dat)
FIG_DATA_expansions  := $(foreach s,$(RARE_SCENES),$(foreach k,depth duration waiting shares,$(call d,$(s)-exp-$(k)).dat))
# The multi-commuter episodes of every MD scene (knudsen expansions, "gas").
FIG_DATA_gas-episodes := $(foreach s,$(RARE_SCENES),$(foreach k,duration gap kmax fraction,$(call d,$(s)-gas-$(k)).dat))

# The relaxation from the start (knudsen relaxation, runs/relaxation.h): each scene of
# RELAX_SCENES run again with no transient from its packed start (those of RELAX_HOMOGENEOUS
# also from the paper's homogeneous one), RELAX_REPLICAS independent replicas of
# RELAX_DURATION_<scene> t0 each with seeds of their own (RELAX_SEED_<start>), several times the
# slowest relaxation measured there; quick runs 1/20 of that, too short to resolve the slow
# relaxations (their transient checks then say "not converged"), and paper fidelity the same as
# default: they are no averages. A scene's transient is set from its measured relaxation (make
# check: kind "transient"). The homogeneous start of N = 187 costs some 50 times more per t0
# while the gas is hot (every rod moving, 2e4 collisions per t0 against 400) and is still far
# from the steady S after 2e3 t0, so only N = 20 is run from it here; the lists are those of
# paper/checks.json, report.relaxation.
RELAX_SCENES      := fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
RELAX_HOMOGENEOUS := fig1
RELAX_REPLICAS    := 8
RELAX_SEED_cluster     := 1001
RELAX_SEED_homogeneous := 2001
RELAX_DURATION_fig1         := 2e4
RELAX_DURATION_fig4-e0.999  := 1e5
RELAX_DURATION_fig4-e0.9995 := 1e5
RELAX_DURATION_fig5-N187    := 1e5
RELAX_DURATION_fig5-N567    := 1e5
RELAX_SCALE := $(if $(filter quick,$(FIDELITY)),--duration-scale $(QUICK_SCALE))
RELAX_DATA := $(foreach s,$(RELAX_SCENES),$(call d,$(s)-relaxation-cluster).json) \
              $(foreach s,$(RELAX_HOMOGENEOUS),$(call d,$(s)-relaxation-homogeneous).json)
CHECK_DATA += $(RELAX_DATA)
ALL_DATA   += $(RELAX_DATA)
FIGURES    += relaxation
FIG_DATA_relaxation := $(foreach s,$(RELAX_SCENES),$(call d,$(s)-relax-cluster).dat) \
                       $(foreach s,$(RELAX_HOMOGENEOUS),$(call d,$(s)-relax-homogeneous).dat)

FIG_PDF := $(FIGURES:%=figures/%$(SFX).pdf)
FIG_PNG := $(FIGURES:%=figures/%$(SFX).png)

.PHONY: all banner data md-data figures report check clean check-quick pipeline-all plan
.DELETE_ON_ERROR:
.SECONDARY:

# `make all` builds once, then runs the pipeline on every core.
all: deps-report build-pipeline
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=$(FIDELITY) banner
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=$(FIDELITY) pipeline-all
pipeline-all: report figures

data: $(ALL_DATA)
md-data: $(MD_DATA)
figures: $(FIG_PDF) $(FIG_PNG)
report: $(REPORT)

# The checks on freshly made quick data, and the quick figures and report from them (so that a
# figure or a sentence that a short run breaks, one with no episode in it say, fails here), part
# of `make test`.
check-quick: build deps-report
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=quick check pipeline-all

check: $(CHECK_DATA) | $(KNUDSEN)
	$(KNUDSEN) check --plan paper/checks.json --data data --suffix "$(SFX)"

$(KNUDSEN):
	$(MAKE) build-pipeline

$(shell mkdir -p data paper/generated)

# --- the release (results/paper/; docs/release.md) --------------------------------------------
# make from-release: every figure and the report at paper fidelity from the published MD results,
# without running MD; the models, figures and text are made here, so a change of style or text
# gives the paper-fidelity report back. An MD result the release lacks stops it with a message
# rather than running the MD. make release-check (part of make test): this binary re-runs one
# published replica to the end of its transient and must give its state fingerprint, and the
# figure-data checks run on the published results, a check whose data are not yet published
# counted apart.
RELEASE := results/paper
RELEASE_CHECK_RUN     := fig5-N187
RELEASE_CHECK_REPLICA := 1
FROM_RELEASE ?=
MD_GUARD = $(if $(FROM_RELEASE),echo "from-release: $@ is not in $(RELEASE)/data (it would need MD)" >&2; exit 1; )
ifneq ($(FROM_RELEASE),)
  ifneq ($(FIDELITY),paper)
    $(error FROM_RELEASE is for FIDELITY=paper (got '$(FIDELITY)'))
  endif
endif

.PHONY: from-release release-check release-checks release-claims
from-release: deps-report build-pipeline
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=paper FROM_RELEASE=1 RELEASE=$(RELEASE) pipeline-all

# The claims as this binary makes them from the release's data (the models fitted here, as
# make from-release does): paper/claims-paper.json, which $(RELEASE)/claims.json publishes.
release-claims: build-pipeline
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=paper FROM_RELEASE=1 RELEASE=$(RELEASE) paper/claims-paper.json

release-check: build-pipeline
	tools/release.sh verify $(KNUDSEN) $(RELEASE) $(RELEASE_CHECK_RUN) $(RELEASE_CHECK_REPLICA)
	$(release_checks)
	@diff $(RELEASE)/checks.txt $(BUILD)/release-checks.txt > /dev/null || { diff $(RELEASE)/checks.txt $(BUILD)/release-checks.txt; \
	  echo "release-check: the checks on the published data ($(BUILD)/release-checks.txt) no longer say what the release says ($(RELEASE)/checks.txt); if the change is meant, make release-checks and commit it" >&2; exit 1; }
	@echo "release-check: the checks on the published data say what $(RELEASE)/checks.txt says: $$(tail -1 $(RELEASE)/checks.txt)"
	@$(MAKE) --no-print-directory release-claims
	@diff $(RELEASE)/claims.json paper/claims-paper.json > /dev/null || { diff $(RELEASE)/claims.json paper/claims-paper.json | head -40; \
	  echo "release-check: the claims made from the published data (paper/claims-paper.json) are not the release's ($(RELEASE)/claims.json); if the change is meant, make release-checks and commit it" >&2; exit 1; }
	@echo "release-check: the claims made from the published data are the release's ($(RELEASE)/claims.json)"

# The release's own record of its checks (a failed check there is a published finding, one the
# paper's statement disagrees with; release-check asks that they stay what they were).
release-checks: build-pipeline
	$(release_checks)
	cp $(BUILD)/release-checks.txt $(RELEASE)/checks.txt
	@$(MAKE) --no-print-directory release-claims
	cp paper/claims-paper.json $(RELEASE)/claims.json
	@tail -1 $(RELEASE)/checks.txt

# Exit status 1 is a failed check, a result; 2 a usage error.
release_checks = rm -rf $(BUILD)/release && tools/release.sh unpack $(RELEASE) $(BUILD)/release && \
  { $(KNUDSEN) check --plan paper/checks.json --data $(BUILD)/release --suffix -paper --missing unpublished \
    > $(BUILD)/release-checks.txt; test $$? -le 1; }

# --- where each MD run comes from -------------------------------------------------------------
# The release is a cache of the expensive MD, keyed on its inputs: a scene whose file is byte for
# byte the one the release ran (results/paper/scenes.sha256) is, at FIDELITY=best, taken from it
# with its relaxation runs (TAKEN); every other scene is run (RUN_SCENES). FROM_RELEASE takes
# every published run. Each MD run's decision is data/decision[-fidelity]/<scene>, rewritten only
# when it changes and a prerequisite of the run, so that editing a scene, or undoing the edit,
# remakes exactly that scene's data and what reads them.
RELEASE_UNCHANGED := $(shell tools/release.sh unchanged $(RELEASE) $(SCENES))
ifneq ($(FROM_RELEASE),)
  TAKEN := $(filter $(patsubst $(RELEASE)/data/%-paper.json.gz,%,$(wildcard $(RELEASE)/data/*-paper.json.gz)),$(MD_SCENES))
else ifeq ($(FIDELITY),best)
  TAKEN := $(filter $(RELEASE_UNCHANGED),$(MD_SCENES))
else
  TAKEN :=
endif
RUN_SCENES := $(filter-out $(TAKEN),$(MD_SCENES))
DECISIONS := data/decision$(SFX)
decision_of = $(if $(filter $(1),$(TAKEN)),release,run $(RUN_FIDELITY))
$(shell mkdir -p $(DECISIONS) $(foreach s,$(MD_SCENES),&& { echo '$(call decision_of,$(s))' | cmp -s - $(DECISIONS)/$(s) \
  || echo '$(call decision_of,$(s))' > $(DECISIONS)/$(s); }))

# The files a taken scene brings, and the MD work-precision series (a benchmark of the release's
# engine) wherever the MD comes from the release.
taken_files = data/$(1)$(SFX).json data/$(1)$(SFX).csv \
  $(if $(filter $(1),$(RELAX_SCENES)),data/$(1)-relax-cluster$(SFX).json) \
  $(if $(filter $(1),$(RELAX_HOMOGENEOUS)),data/$(1)-relax-homogeneous$(SFX).json)
TAKEN_MDWP := $(if $(and $(or $(FROM_RELEASE),$(filter best,$(FIDELITY))),$(wildcard $(RELEASE)/data/md-work-precision-paper.json.gz)),$(call d,md-work-precision).json)
define taken_rule
$(filter %.json,$(call taken_files,$(1))): data/%$(SFX).json: $(RELEASE)/data/%-paper.json.gz $(DECISIONS)/$(1)
	tools/release.sh take $$< $$@
$(filter %.csv,$(call taken_files,$(1))): data/%$(SFX).csv: $(RELEASE)/data/%-paper.csv.gz $(DECISIONS)/$(1)
	tools/release.sh take $$< $$@
endef
$(foreach s,$(TAKEN),$(eval $(call taken_rule,$(s))))
$(TAKEN_MDWP): data/%$(SFX).json: $(RELEASE)/data/%-paper.json.gz
	tools/release.sh take $< $@

# Whether this binary still makes the release's bits: release-check's published replica re-run to
# the end of its transient and its state fingerprint compared (tools/release.sh bits; the engine
# is one for every scene, and the fingerprint is the chain's whole state). If not, the scenes are
# still taken, as published: the release is the result of a named binary, and re-running it costs
# CPU hours; make says so in one line and the report on its title page and in the captions.
RELEASE_BITS := data/release-bits.txt
$(RELEASE_BITS): $(RELEASE)/data/$(RELEASE_CHECK_RUN)-paper.json.gz $(KNUDSEN)
	tools/release.sh bits $(KNUDSEN) $(RELEASE) $(RELEASE_CHECK_RUN) $(RELEASE_CHECK_REPLICA) $@

# The source of every MD run as the report states it: "release match|stale" or "run FIDELITY".
SOURCES_DIR := data/sources$(SFX)
define source_rule
$(SOURCES_DIR)/$(1).txt: $(DECISIONS)/$(1) $(if $(filter $(1),$(TAKEN)),$(RELEASE_BITS))
	@mkdir -p $$(@D)
	$(if $(filter $(1),$(TAKEN)),echo "release $$$$(cat $(RELEASE_BITS))",cat $$<) > $$@
endef
$(foreach s,$(MD_SCENES),$(eval $(call source_rule,$(s))))
SOURCE_FILES := $(MD_SCENES:%=$(SOURCES_DIR)/%.txt)

# What make all will take and run, with the CPU the runs need by their calibration (a few
# seconds of each run scene, remade when the scene changes).
banner: $(foreach s,$(RUN_SCENES),data/plan/$(s)$(SFX).mk)
	@tools/pipeline-banner.sh "$(FIDELITY)" "$(RUN_FIDELITY)" "$(TAKEN)" "$(RELEASE)" \
	  $(foreach s,$(RUN_SCENES),$(s):$(if $(filter $(s),$(RELAX_SCENES)),$(RELAX_REPLICAS)x$(RELAX_DURATION_$(s))x$(if $(filter $(s),$(RELAX_HOMOGENEOUS)),2,1),0x0x0))
	@$(MAKE) --no-print-directory SWEEP=$(REPORT_SWEEP) sweep-banner

# --- data ---------------------------------------------------------------------------------
# The rate of multi-commuter states is known from a longer run of a scene, when there is one: the
# paper-fidelity release (results/paper/, unpacked into data/release/) where the scene is the one
# the release ran, else make reference's run. Below paper fidelity an MD run passes it to md
# --rare-reference, so that a run too short to have met those states says so, and it is remade
# when the reference changes (a prerequisite of both its files).
rare_reference_of = $(if $(filter paper,$(FIDELITY)),,$(firstword $(if $(filter $(1),$(RELEASE_UNCHANGED)),data/release/$(1)-paper.json) $(wildcard $(REF)/$(1)-long.json)))
data/release/%: $(RELEASE)/data/%.gz
	@mkdir -p data/release
	tools/release.sh take $< $@
rare_reference_flag = $(if $(call rare_reference_of,$(1)),--rare-reference $(call rare_reference_of,$(1)))
$(foreach s,$(RUN_SCENES),$(if $(call rare_reference_of,$(s)),$(eval data/$(s)$(SFX).json data/$(s)$(SFX).csv: $(call rare_reference_of,$(s)))))
# An MD run holds a lock in data/locks/ while it runs (tools/md-lock.sh): a second make in the same
# tree that wants the same run waits for it and then takes its result instead of running it again.
# Its outputs are precious: md writes them atomically, so killing a make never deletes one that a
# run, this make's or another's, has finished.
md_lock = tools/md-lock.sh $(1) $^ --
MD_THREADS ?= $(if $(SCHEDULER),1,$(JOBS))
# (.PRECIOUS names each MD rule's own target pattern: make matches the pattern, not the file.)
.PRECIOUS: data/%$(SFX).json data/%$(SFX).csv data/%-relax-cluster$(SFX).json data/%-relax-homogeneous$(SFX).json \
  $(call d,md-work-precision).json
# Pattern rules of a scene: the most specific (longest suffix) wins, so "fig5-N187-hydro" is a
# hydro run of the scene fig5-N187, never an MD run of a scene of that name.
# (A run that the shard plan splits into several shards has its own rules, below.)
data/%$(SFX).json data/%$(SFX).csv: $(SCENES)/%.json $(DECISIONS)/% $(call plan_of,%) | $(KNUDSEN)
	$(MD_GUARD)$(call md_lock,data/$*$(SFX).json) $(call md_launch,$*,$*_0,data/$*$(SFX)) $(KNUDSEN) md --scene $< $(call md_fidelity,$*) $(call md_checkpoint,data/$*$(SFX)) $(call rare_reference_flag,$*) --threads $(MD_THREADS) $(MD_QUIET) --out data/$*$(SFX).json --csv data/$*$(SFX).csv
	rm -f data/$*$(SFX).ckpt

# The calibration of each scene, the plan of each run, and the rules of the runs split in shards.
define calibration_rule
data/calibration/$(1).json: $(SCENES)/$(1).json | $(KNUDSEN)
	tools/shard-plan.sh calibrate $(KNUDSEN) $$< $$@
endef

define plan_rule
data/plan/$(1)$(SFX).mk: $(SCENES)/$(1).json data/calibration/$(1).json \
    tools/shard-plan.sh $(PLAN_SETTINGS) | $(KNUDSEN)
	tools/shard-plan.sh plan $(KNUDSEN) $(1) $$< data/calibration/$(1).json \
	  $(call run_averaging,$(1)) $(SHARD_HOURS) $$@
endef

# $(1) the run.
define sharded_rule
SHARD_FILES_$(1) := $(foreach k,$(PLAN_SHARDS_$(1)),data/$(1)-shard$(k)$(SFX).json)
.PRECIOUS: $$(SHARD_FILES_$(1))
$$(SHARD_FILES_$(1)): data/$(1)-shard%$(SFX).json: $(SCENES)/$(1).json data/plan/$(1)$(SFX).mk | $(KNUDSEN)
	$$(call md_lock,$$@) $$(call md_launch,$(1)-shard$$*,$(1)_$$*,data/$(1)-shard$$*$(SFX)) $(KNUDSEN) md --scene $$< \
	  $(call md_averaging,$(1)) $$(PLAN_FLAGS_$(1)_$$*) \
	  $$(call md_checkpoint,data/$(1)-shard$$*$(SFX)) --threads $(MD_THREADS) $(MD_QUIET) --out $$@
	rm -f data/$(1)-shard$$*$(SFX).ckpt
data/$(1)$(SFX).json data/$(1)$(SFX).csv &: $$(SHARD_FILES_$(1)) | $(KNUDSEN)
	$(KNUDSEN) merge $$^ --out data/$(1)$(SFX).json --csv data/$(1)$(SFX).csv
endef

$(foreach s,$(MD_SCENES),$(eval $(call calibration_rule,$(s))))
$(foreach r,$(MD_SCENES),$(eval $(call plan_rule,$(r))))
ifneq ($(PLANNED),)
  PLAN_FILES := $(MD_SCENES:%=data/plan/%$(SFX).mk)
  include $(PLAN_FILES)
  $(foreach r,$(MD_SCENES),$(if $(word 2,$(PLAN_SHARDS_$(r))),$(eval $(call sharded_rule,$(r)))))
endif

# The shards of every MD run at this fidelity, their estimated CPU time and the wall time on
# CORES cores, from the plans (which calibrate the scenes first, a few seconds each).
plan: $(PLAN_FILES)
	@echo "plan: FIDELITY=$(FIDELITY), at most SHARD_HOURS=$(SHARD_HOURS) CPU hours a shard, the CPU estimated from each scene's calibration on this machine (data/calibration/)"
	@tools/shard-plan.sh report $(CORES) $(PLAN_FILES)

$(C_FILE) $(C_FILE:.json=.csv) &: $(SCENES)/$(C_SCENE).json $(call d,$(C_SCENE)).json | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --fit $(call d,$(C_SCENE)).json --out $(C_FILE) --csv $(C_FILE:.json=.csv)

data/%-hydro$(SFX).json data/%-hydro$(SFX).csv: $(SCENES)/%.json $(C_FILE) | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --C $(fitted_C) --out data/$*-hydro$(SFX).json --csv data/$*-hydro$(SFX).csv

data/%-shooting$(SFX).json data/%-shooting$(SFX).csv: $(SCENES)/%.json $(C_FILE) | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --C $(fitted_C) --method shooting \
	  --out data/$*-shooting$(SFX).json --csv data/$*-shooting$(SFX).csv

# The same fit weighted by the MD's error bars (the report quotes it; no figure uses it).
$(call d,$(C_SCENE)-hydro-errfit).json: $(SCENES)/$(C_SCENE).json $(call d,$(C_SCENE)).json | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --fit $(call d,$(C_SCENE)).json --fit-weights errors --out $@

$(call d,$(C_SCENE)-ideal-errfit).json: $(SCENES)/$(C_SCENE).json $(call d,$(C_SCENE)).json | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --model ideal --fit $(call d,$(C_SCENE)).json --fit-weights errors --out $@

$(call d,fig5-N567-Cfit).json: $(SCENES)/fig5-N567.json $(call d,fig5-N567).json $(C_FILE) | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --fit $(call d,fig5-N567).json \
	  --fit-weights $$($(KNUDSEN) extract --in $(C_FILE) --key /meta/params/fit-weights) --out $@

# Du-Li-Kadanoff's ideal gas gets its own best C, fitted on the same MD profile.
data/%-ideal$(SFX).json data/%-ideal$(SFX).csv: $(SCENES)/%.json data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) hydro --scene $< --model ideal --fit data/$*$(SFX).json \
	  --out data/$*-ideal$(SFX).json --csv data/$*-ideal$(SFX).csv

data/%-hybrid$(SFX).json data/%-hybrid$(SFX).csv: $(SCENES)/%.json | $(KNUDSEN)
	$(KNUDSEN) hybrid --scene $< --out data/$*-hybrid$(SFX).json --csv data/$*-hybrid$(SFX).csv

data/%-hybrid-footnote$(SFX).json data/%-hybrid-footnote$(SFX).csv: $(SCENES)/%.json | $(KNUDSEN)
	$(KNUDSEN) hybrid --scene $< --plateau footnote \
	  --out data/$*-hybrid-footnote$(SFX).json --csv data/$*-hybrid-footnote$(SFX).csv

# Fig. 1(a, b): the configurations (centre, velocity) at the scene's two snapshot times, and L, d.
$(call d,fig1ab-a).dat: $(call d,fig1ab).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /snapshots/0/x,/snapshots/0/v --out $@
$(call d,fig1ab-b).dat: $(call d,fig1ab).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /snapshots/1/x,/snapshots/1/v --out $@
$(call d,fig1ab-geometry).dat: $(call d,fig1ab).json | $(KNUDSEN)
	L=$$($(KNUDSEN) extract --in $< --key /meta/params/L) && dd=$$($(KNUDSEN) extract --in $< --key /meta/params/d) \
	  && printf '%s %s\n' "$$L" "$$dd" > $@

# Fig. 2: one collision by the engine's rule (no averaging: the same at every fidelity).
$(call d,fig2).json $(call d,fig2).csv &: $(SCENES)/fig2.json | $(KNUDSEN)
	$(KNUDSEN) collision --scene $< --out $(call d,fig2).json --csv $(call d,fig2).csv

data/%-trace$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /trace/t,/trace/x_cm --out $@

# The expansion statistics of a run (README, "Expansions"): launches per speed bin, and the time
# the cluster's edge spent in each depth bin.
data/%-launches$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /meta/expansions/speed_bin_lo,/meta/expansions/launches --out $@

data/%-depths$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /meta/expansions/depth_bin_lo,/meta/expansions/depth_time_t0 --out $@

data/%-convergence$(SFX).json: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) convergence --in $< --out $@

# Per prefix: t, batches, then per quantity its value and both errors over the longest prefix's
# value, and converged (1/0).
CONV_COLUMNS := t_t0,batches,dilute_n/value_over_final,dilute_n/error_blocking_over_final,dilute_n/error_replicas_over_final,dilute_n/converged,plateau_T/value_over_final,plateau_T/error_blocking_over_final,plateau_T/error_replicas_over_final,plateau_T/converged,spread_S/value_over_final,spread_S/error_blocking_over_final,spread_S/error_replicas_over_final,spread_S/converged
data/%-convergence$(SFX).dat: data/%-convergence$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /rows --columns $(CONV_COLUMNS) --out $@

# The relaxation runs and their analysis ($(1) the start).
define relax_rule
# Under a scheduler a relaxation run is a job too, with the time limit of its scene's first shard
# (a relaxation run costs about as much; one that runs out resumes from its checkpoint).
data/%-relax-$(1)$(SFX).json: $(SCENES)/%.json $(DECISIONS)/% $(call plan_of,%) | $(KNUDSEN)
	$(MD_GUARD)$$(call md_lock,$$@) $$(call md_launch,$$*-relax-$(1),$$*_0,data/$$*-relax-$(1)$(SFX)) \
	  $(KNUDSEN) md --scene $$< --transient 0 --init $(1) --seed $(RELAX_SEED_$(1)) \
	  --replicas $(RELAX_REPLICAS) --duration $$(RELAX_DURATION_$$*) $(RELAX_SCALE) \
	  $$(call md_checkpoint,data/$$*-relax-$(1)$(SFX)) --threads $(MD_THREADS) --quiet --out $$@
	rm -f data/$$*-relax-$(1)$(SFX).ckpt
data/%-relaxation-$(1)$(SFX).json: data/%-relax-$(1)$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) relaxation --in $$< --out $$@
# Per window: its bounds, then for S and x_CM the fraction of the fitted amplitude left, its
# error and the fit's.
data/%-relax-$(1)$(SFX).dat: data/%-relaxation-$(1)$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $$< --columns $(RELAX_COLUMNS) --out $$@
endef
RELAX_COLUMNS := /observables/spread_S/windows/t_lo,/observables/spread_S/windows/t_hi,/observables/spread_S/windows/scaled,/observables/spread_S/windows/scaled_error,/observables/spread_S/windows/scaled_model,/observables/x_cm/windows/scaled,/observables/x_cm/windows/scaled_error,/observables/x_cm/windows/scaled_model
$(foreach k,cluster homogeneous,$(eval $(call relax_rule,$(k))))

data/%-expansion-stats$(SFX).json: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) expansions --in $< --out $@

data/%-exp-depth$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /depth/x,/depth/p --out $@
data/%-exp-duration$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /duration/x,/duration/p --out $@
data/%-exp-waiting$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /waiting/x,/waiting/p,/waiting/poisson --out $@
data/%-exp-shares$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /shares --columns depth,time,density,spread --out $@
# Multi-commuter episodes: survival functions of lifetime and gap (t0) with exp(-x / mean), the
# episodes per largest k and the fraction with a largest k at least that, the fraction of time
# at each k.
data/%-gas-duration$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /gas/duration/x,/gas/duration/p,/gas/duration/memoryless --out $@
data/%-gas-gap$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /gas/gap/x,/gas/gap/p,/gas/gap/memoryless --out $@
data/%-gas-kmax$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /gas/k_max/k,/gas/k_max/episodes,/gas/k_max/at_least --out $@
data/%-gas-fraction$(SFX).dat: data/%-expansion-stats$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /gas/time_fraction/k,/gas/time_fraction/fraction --out $@

$(call d,work-precision).json: | $(KNUDSEN)
	$(BUILD)/knudsen-bench-hydro_work_precision --out $@

$(call d,work-precision).dat: $(call d,work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /shooting --columns rtol,error_T,error_n,cpu_seconds,function_evaluations --out $@

# The closed form's own cost, one line: cpu_seconds points.
$(call d,work-precision-exact).dat: $(call d,work-precision).json | $(KNUDSEN)
	c=$$($(KNUDSEN) extract --in $< --key /exact/cpu_seconds) && p=$$($(KNUDSEN) extract --in $< --key /exact/points) \
	  && printf '%s %s\n' "$$c" "$$p" > $@

# MD error against CPU time, our protocol against the paper's (bench/md_work_precision.cpp).
# (An explicit rule where the series is not taken from the release.)
ifeq ($(TAKEN_MDWP),)
$(call d,md-work-precision).json: | $(KNUDSEN)
	$(MD_GUARD)$(call md_lock,$@) $(BUILD)/knudsen-bench-md_work_precision $(MDWP_FLAGS) --out $@ > /dev/null
endif

$(call d,md-work-precision).dat: $(call d,md-work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /series \
	  --columns snapshot_every_t0,duration_t0,cpu_seconds,error_n,error_T,error_n_dilute,error_T_dilute --out $@

# The numbers of the report and the transition-width table, from every data file (cheap, so
# also remade whenever the binary that computes them is rebuilt).
$(NUMBERS) $(WIDTHS) $(CLAIMS) &: $(ALL_DATA) $(SOURCE_FILES) paper/checks.json $(KNUDSEN)
	$(KNUDSEN) report-numbers --plan paper/checks.json --data data --suffix "$(SFX)" --fidelity $(RUN_FIDELITY) \
	  --sources $(SOURCES_DIR) --shard-hours $(SHARD_HOURS) --out $(NUMBERS) --widths $(WIDTHS) --claims $(CLAIMS)

# --- figures ------------------------------------------------------------------------------
# One gnuplot script per figure: cairolatex (LaTeX fonts) compiled to a standalone vector PDF,
# and a pngcairo PNG for a quick look.
GNUPLOT = gnuplot -e "sfx='$(SFX)'; kind='$(1)'; out='$(2)'"

.SECONDEXPANSION:
figures/%$(SFX).pdf: figures/%.gp figures/style.gp $$(FIG_DATA_$$*) | deps-figures
	$(call GNUPLOT,pdf,figures/$*$(SFX).tex) $<
	pdflatex -interaction=batchmode -halt-on-error -output-directory figures figures/$*$(SFX).tex >/dev/null \
	  || { tail -20 figures/$*$(SFX).log; exit 1; }
	rm -f figures/$*$(SFX).aux figures/$*$(SFX).log

figures/%$(SFX).png: figures/%.gp figures/style.gp $$(FIG_DATA_$$*) | deps-figures
	$(call GNUPLOT,png,$@) $<

# --- report -------------------------------------------------------------------------------
# One report per fidelity (paper/report.pdf, paper/report-quick.pdf, ...): the job name picks
# its numbers file, paper/generated/<job>-numbers.tex, which also names its figures.
$(REPORT): paper/report.tex paper/exact_solution.tex $(NUMBERS) $(FIG_PDF) \
    paper/generated/sweep-$(REPORT_SWEEP)-numbers.tex figures/sweep-$(REPORT_SWEEP).pdf | deps-report
	cd paper && latexmk -pdf -jobname=report$(SFX) -interaction=nonstopmode -halt-on-error -silent report.tex \
	  >/dev/null || { tail -30 report$(SFX).log; exit 1; }
	@! grep -E "undefined|Undefined" paper/report$(SFX).log

clean:
	rm -f data/*.json data/*.csv data/*.dat figures/*.pdf figures/*.png figures/*.tex figures/*.aux figures/*.log
	rm -rf paper/generated data/plan data/calibration data/release data/release-bits.txt data/decision* data/sources* data/locks
	cd paper && rm -f report*.pdf report*.aux report*.log report*.fls report*.fdb_latexmk report*.out
