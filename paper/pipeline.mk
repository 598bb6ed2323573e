# The literate pipeline, read top to bottom: scenes (paper/scenes/) → data (data/) → figures
# (figures/) → report (paper/report.pdf). Included by the top-level Makefile; docs/pipeline.md
# is its manual.
#
#   make all      [FIDELITY=quick|default|paper]   every figure and the report, on $(JOBS) cores
#   make data | md-data | figures | report | check | clean
#   make plan     [FIDELITY=...] [CORES=K]          the MD shards, their CPU and the wall time on K cores
#   make ... SCHEDULER=slurm [SLURM_FLAGS=...]      every MD shard as a SLURM job (docs/cluster.md)
#
# Every data file carries its fidelity in its name (data/fig1-quick.json, data/fig1.json,
# data/fig1-paper.json), so the levels never overwrite one another. Where each MD run comes from
# (the release or this build) is paper/release.mk; how a run is split into shards and sent to a
# scheduler, paper/shards.mk; the sweeps and the limits map, paper/sweep.mk.

# --- fidelity ---------------------------------------------------------------------------------
# best (make all's own level): every MD run the release holds for an unchanged scene is taken
# from it, the others are run at default fidelity. quick, default and paper force that level on
# every run. RUN_FIDELITY: the level of the runs this build makes.
FIDELITY ?= best
ifeq ($(FIDELITY),best)
  SFX :=
  RUN_FIDELITY := default
else ifneq ($(filter $(FIDELITY),quick default paper),)
  SFX := -$(FIDELITY)
else
  $(error FIDELITY must be best, quick, default or paper (got '$(FIDELITY)'))
endif
RUN_FIDELITY ?= $(FIDELITY)

# What a level does to a run's averaging, the one definition that md's flags, the shard plan
# (tools/shard-plan.sh) and the banner (tools/pipeline-banner.sh) are given. An averaging is a
# mode and a value: "scale S", every replica the scene's duration times S; "cut S,K", the scene's
# total averaging time times S in at most K of its R replicas (each the scene's duration times
# S R/min(R, K): md --duration-scale S --replicas-at-most K); "total T", T t0 over all its
# replicas as the shard plan splits them.
#   quick: 1/20 of each scene's total averaging time in at most 4 replicas. The cut takes replicas
#     before length, since a replica's length decides which of the cluster's rare slow expansions
#     it can meet (at 1/20 of their length, fig5-N187's 8 replicas of 6250 t0 met none, and no
#     hydrodynamic profile was as sharp as theirs), while 4 replicas still give their scatter 3
#     degrees of freedom. Relaxation runs are 1/20 as long, with all their replicas.
#   default: the scene's own averaging.
#   paper: the paper's 5e7 t0 for every profile, in all over its replicas.
# The x_CM traces and the configurations of Fig. 1(a, b) show a window of the dynamics, the same
# at every fidelity.
QUICK_SCALE    := 0.05
QUICK_REPLICAS := 4
PAPER_DURATION := 5e7
comma := ,
# A list as one comma-separated word, as md and extract take lists.
commas = $(subst $() ,$(comma),$(strip $(1)))
averaging_quick   := cut $(QUICK_SCALE)$(comma)$(QUICK_REPLICAS)
averaging_default := scale 1
averaging_paper   := total $(PAPER_DURATION)
relax_scale_quick := $(QUICK_SCALE)
TRACE_SCENES := fig3a fig3b fig1ab
run_averaging = $(if $(filter $(1),$(TRACE_SCENES)),scale 1,$(averaging_$(RUN_FIDELITY)))
RELAX_SCALE   := $(or $(relax_scale_$(RUN_FIDELITY)),1)

# An averaging as md flags: a planned run's time from its plan (shards.mk).
averaging_flags_scale = $(if $(filter-out 1,$(2)),--duration-scale $(2))
averaging_flags_cut   = $(if $(PLANNED),--duration $(PLAN_DURATION_$(1)),--duration-scale $(word 1,$(subst $(comma), ,$(2))) \
                        --replicas-at-most $(word 2,$(subst $(comma), ,$(2))))
averaging_flags_total = --duration $(PLAN_DURATION_$(1))
md_averaging = $(call averaging_flags_$(word 1,$(call run_averaging,$(1))),$(1),$(word 2,$(call run_averaging,$(1))))

# At paper fidelity, and under a scheduler, the runs write a checkpoint every 10 minutes and when
# stopped by SIGTERM or SIGINT, and resume from it (a checkpoint of other parameters is refused
# with a message naming it); under a scheduler tools/slurm-shard.sh adds the --resume.
md_checkpoint = $(if $(or $(filter paper,$(FIDELITY)),$(SCHEDULER)),--checkpoint $(1).ckpt --checkpoint-every 600 \
                $(if $(SCHEDULER),,$(if $(wildcard $(1).ckpt),--resume $(1).ckpt)))

# --- scenes -----------------------------------------------------------------------------------
SCENES       := paper/scenes
MD_SCENES    := fig1 fig1ab fig3a fig3b fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
HYDRO_SCENES := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
# The scenes whose expansions and multi-commuter episodes are analysed.
RARE_SCENES  := fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
# The convergence of the Fig. 4/5 scenes' averages over nested prefixes of their batch series.
CONV_SCENES  := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
# C is fitted once, on the N = 187, e = 0.9999 profile, and reused by every other hydro run.
C_SCENE := fig5-N187
# The sweep whose map the report's section "Beyond the paper" reads (paper/sweep.mk).
REPORT_SWEEP := limits

# The relaxation from the start (knudsen relaxation, runs/relaxation.h): each scene of
# RELAX_SCENES run again with no transient from its packed start (those of RELAX_HOMOGENEOUS
# also from the paper's homogeneous one), RELAX_REPLICAS independent replicas of
# RELAX_DURATION_<scene> t0 each with seeds of their own (RELAX_SEED_<start>), several times the
# slowest relaxation measured there. At quick fidelity they are too short to resolve the slow
# relaxations (their transient checks then say "not converged"); paper fidelity runs them as
# default does: they are no averages. A scene's transient is set from its measured relaxation
# (make check: kind "transient"). The homogeneous start of N = 187 costs some 50 times more per
# t0 while the gas is hot (every rod moving, 2e4 collisions per t0 against 400) and is still far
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

# A file that holds a value, rewritten only when the value changes, so that what depends on it is
# remade exactly then: $(call keep_value,FILE,VALUE).
keep_value = $(shell mkdir -p $(dir $(1)) && { echo '$(2)' | cmp -s - $(1) || echo '$(2)' > $(1); })

# The data file of a run at this fidelity, and its CSV or table.
d   = data/$(1)$(SFX)
csv = $(foreach r,$(1),data/$(r)$(SFX).csv)
dat = $(foreach r,$(1),data/$(r)$(SFX).dat)

# A rule's prerequisites may name its own stem, $$*, where a scene's run reads a file of that scene.
.SECONDEXPANSION:
include paper/release.mk
include paper/shards.mk

# --- the MD runs ------------------------------------------------------------------------------
# The rate of multi-commuter states is known from a longer run of a scene, when there is one: the
# paper-fidelity release (unpacked into data/release/) where the scene is the one the release
# ran, else make reference's run. Below paper fidelity an MD run passes it to md
# --rare-reference, so that a run too short to have met those states says so, and it is remade
# when the reference changes.
rare_reference_of = $(if $(filter paper,$(FIDELITY)),,$(firstword \
  $(if $(filter $(1),$(RELEASE_UNCHANGED)),data/release/$(1)-paper.json) $(wildcard $(REF)/$(1)-long.json)))
rare_reference_flag = $(if $(call rare_reference_of,$(1)),--rare-reference $(call rare_reference_of,$(1)))

# An MD run holds a lock in data/locks/ while it runs (tools/md-lock.sh): a second make in the same
# tree that wants the same run waits for it and then takes its result instead of running it again.
# Its outputs are precious: md writes them atomically, so killing a make never deletes one that a
# run, this make's or another's, has finished.
md_lock = tools/md-lock.sh $(1) $^ --
MD_THREADS ?= $(if $(SCHEDULER),1,$(JOBS))
# (.PRECIOUS names each MD rule's own target pattern: make matches the pattern, not the file.)
.PRECIOUS: data/%$(SFX).json data/%$(SFX).csv data/%-relax-cluster$(SFX).json data/%-relax-homogeneous$(SFX).json \
  $(call d,md-work-precision).json

# An MD run of a scene, $(1): its averaging at this fidelity (for a run of one shard, also the
# replicas its plan gives it), its checkpoint and its rare-event reference.
md_run = $(MD_GUARD)$(call md_lock,data/$(1)$(SFX).json) $(call md_launch,$(1),$(1)_0,data/$(1)$(SFX)) \
  $(KNUDSEN) md --scene $< $(call md_averaging,$(1)) $(PLAN_FLAGS_$(1)_0) $(call md_checkpoint,data/$(1)$(SFX)) \
  $(call rare_reference_flag,$(1)) --threads $(MD_THREADS) $(MD_QUIET) --out data/$(1)$(SFX).json --csv data/$(1)$(SFX).csv \
  && rm -f data/$(1)$(SFX).ckpt

# data/<scene>.json and .csv: the scene's MD, or where the plan splits it, its shards merged
# (shards.mk); where the release holds the scene, taken from it instead (release.mk). Pattern
# rules of a scene: the most specific (longest suffix) wins, so "fig5-N187-hydro" is a hydro run
# of the scene fig5-N187, never an MD run of a scene of that name.
data/%$(SFX).json data/%$(SFX).csv: $(SCENES)/%.json $(DECISIONS)/% $(call plan_of,%) $$(call rare_reference_of,$$*) \
    $$(call shard_files,$$*) | $(KNUDSEN)
	$(if $(call shard_files,$*),$(call md_merge,$*),$(call md_run,$*))

# A relaxation run from the start $(1); under a scheduler a job too, with the time limit of its
# scene's first shard (a relaxation run costs about as much; one that runs out resumes from its
# checkpoint).
relax_run = $(MD_GUARD)$(call md_lock,$@) $(call md_launch,$*-relax-$(1),$*_0,data/$*-relax-$(1)$(SFX)) \
  $(KNUDSEN) md --scene $< --transient 0 --init $(1) --seed $(RELAX_SEED_$(1)) --replicas $(RELAX_REPLICAS) \
  --duration $(RELAX_DURATION_$*) $(call averaging_flags_scale,,$(RELAX_SCALE)) $(call md_checkpoint,data/$*-relax-$(1)$(SFX)) \
  --threads $(MD_THREADS) --quiet --out $@ && rm -f data/$*-relax-$(1)$(SFX).ckpt
data/%-relax-cluster$(SFX).json: $(SCENES)/%.json $(DECISIONS)/% $(call plan_of,%) | $(KNUDSEN)
	$(call relax_run,cluster)
data/%-relax-homogeneous$(SFX).json: $(SCENES)/%.json $(DECISIONS)/% $(call plan_of,%) | $(KNUDSEN)
	$(call relax_run,homogeneous)

# MD error against CPU time, our protocol against the paper's (bench/md_work_precision.cpp, N =
# 20, e = 0.99): the reference length and the averaging times compared with it, in t0. Quick: a
# short reference, so the whole run takes seconds. (A rule where the series is not taken from the
# release.)
ifeq ($(FIDELITY),quick)
  MDWP_FLAGS := --reference 4e5 --durations 1e3,3e3,1e4,3e4
else
  MDWP_FLAGS := --reference 4e6 --durations 1e3,3e3,1e4,3e4,1e5,3e5
endif
ifeq ($(TAKEN_MDWP),)
$(call d,md-work-precision).json: | $(KNUDSEN)
	$(MD_GUARD)$(call md_lock,$@) $(BUILD)/knudsen-bench-md_work_precision $(MDWP_FLAGS) --out $@ > /dev/null
endif

# The shooting solver's work-precision against the closed form (bench/hydro_work_precision.cpp).
$(call d,work-precision).json: | $(KNUDSEN)
	$(BUILD)/knudsen-bench-hydro_work_precision --out $@

# Fig. 2: one collision by the engine's rule (no averaging: the same at every fidelity).
$(call d,fig2).json $(call d,fig2).csv &: $(SCENES)/fig2.json | $(KNUDSEN)
	$(KNUDSEN) collision --scene $< --out $(call d,fig2).json --csv $(call d,fig2).csv

# --- the models -------------------------------------------------------------------------------
C_FILE   := $(call d,$(C_SCENE)-hydro).json
fitted_C  = $$($(KNUDSEN) extract --in $(C_FILE) --key /meta/C)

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

# C fitted again on the N = 567 profile alone, with the C scene's weights, beside the one C.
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

# --- the analyses of the runs -----------------------------------------------------------------
data/%-relaxation-cluster$(SFX).json: data/%-relax-cluster$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) relaxation --in $< --out $@
data/%-relaxation-homogeneous$(SFX).json: data/%-relax-homogeneous$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) relaxation --in $< --out $@

data/%-convergence$(SFX).json: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) convergence --in $< --out $@

data/%-expansion-stats$(SFX).json: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) expansions --in $< --out $@

# --- the tables the figures draw ----------------------------------------------------------------
# Fig. 1(a, b): the configurations (centre, velocity) at the scene's two snapshot times, and L, d.
$(call d,fig1ab-a).dat: $(call d,fig1ab).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /snapshots/0/x,/snapshots/0/v --out $@
$(call d,fig1ab-b).dat: $(call d,fig1ab).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /snapshots/1/x,/snapshots/1/v --out $@
$(call d,fig1ab-geometry).dat: $(call d,fig1ab).json | $(KNUDSEN)
	L=$$($(KNUDSEN) extract --in $< --key /meta/params/L) && dd=$$($(KNUDSEN) extract --in $< --key /meta/params/d) \
	  && printf '%s %s\n' "$$L" "$$dd" > $@

data/%-trace$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /trace/t,/trace/x_cm --out $@

# The expansion statistics of a run (docs/commands.md, "Expansions"): launches per speed bin, and
# the time the cluster's edge spent in each depth bin.
data/%-launches$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /meta/expansions/speed_bin_lo,/meta/expansions/launches --out $@
data/%-depths$(SFX).dat: data/%$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --columns /meta/expansions/depth_bin_lo,/meta/expansions/depth_time_t0 --out $@

# Per prefix: t, batches, then per quantity its value and both errors over the longest prefix's
# value, and converged (1/0).
conv_columns = $(foreach q,dilute_n plateau_T spread_S,$(foreach c,value error_blocking error_replicas,$(q)/$(c)_over_final) \
  $(q)/converged)
data/%-convergence$(SFX).dat: data/%-convergence$(SFX).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /rows --columns $(call commas,t_t0 batches $(conv_columns)) --out $@

# Per window of a relaxation: its bounds, then for S and x_CM the fraction of the fitted amplitude
# left, its error and the fit's.
relax_columns := $(foreach c,t_lo t_hi scaled scaled_error scaled_model,/observables/spread_S/windows/$(c)) \
  $(foreach c,scaled scaled_error scaled_model,/observables/x_cm/windows/$(c))
relax_table = $(KNUDSEN) extract --in $< --columns $(call commas,$(relax_columns)) --out $@
data/%-relax-cluster$(SFX).dat: data/%-relaxation-cluster$(SFX).json | $(KNUDSEN)
	$(relax_table)
data/%-relax-homogeneous$(SFX).dat: data/%-relaxation-homogeneous$(SFX).json | $(KNUDSEN)
	$(relax_table)

# The distributions of a run's expansions: depth, duration, waiting time, and the shares of time,
# density and spread by depth.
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

$(call d,work-precision).dat: $(call d,work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /shooting --columns rtol,error_T,error_n,cpu_seconds,function_evaluations --out $@
# The closed form's own cost, one line: cpu_seconds points.
$(call d,work-precision-exact).dat: $(call d,work-precision).json | $(KNUDSEN)
	c=$$($(KNUDSEN) extract --in $< --key /exact/cpu_seconds) && p=$$($(KNUDSEN) extract --in $< --key /exact/points) \
	  && printf '%s %s\n' "$$c" "$$p" > $@

$(call d,md-work-precision).dat: $(call d,md-work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /series \
	  --columns snapshot_every_t0,duration_t0,cpu_seconds,error_n,error_T,error_n_dilute,error_T_dilute --out $@

# --- the report's numbers and the claims ------------------------------------------------------
MD_DATA     := $(foreach s,$(MD_SCENES),$(call d,$(s)).json)
MODEL_DATA  := $(foreach s,$(HYDRO_SCENES),$(call d,$(s)-hydro).json) $(call d,fig5-N187-shooting).json \
               $(call d,fig5-N187-ideal).json $(call d,fig5-N567-hybrid).json $(call d,fig5-N567-hybrid-footnote).json
RELAX_DATA  := $(foreach s,$(RELAX_SCENES),$(call d,$(s)-relaxation-cluster).json) \
               $(foreach s,$(RELAX_HOMOGENEOUS),$(call d,$(s)-relaxation-homogeneous).json)
# What make check checks (paper/checks.json), and what the report's numbers read besides: the fit
# of C with error weights, C fitted on N = 567 alone, the benchmarks, the convergence and the
# expansions.
CHECK_DATA  := $(MD_DATA) $(MODEL_DATA) $(call d,fig2).json $(RELAX_DATA)
ALL_DATA    := $(CHECK_DATA) $(call d,$(C_SCENE)-hydro-errfit).json $(call d,$(C_SCENE)-ideal-errfit).json \
               $(call d,fig5-N567-Cfit).json $(call d,work-precision).json $(call d,md-work-precision).json \
               $(foreach s,$(CONV_SCENES),$(call d,$(s)-convergence).json) \
               $(foreach s,$(RARE_SCENES),$(call d,$(s)-expansion-stats).json)
NUMBERS     := paper/generated/report$(SFX)-numbers.tex
WIDTHS      := $(call d,transition-width).dat
# The claims table as data, beside the report (src/analysis/claims.h, docs/claims.md).
CLAIMS      := paper/claims$(SFX).json

check: $(CHECK_DATA) | $(KNUDSEN)
	$(KNUDSEN) check --plan paper/checks.json --data data --suffix "$(SFX)"

# The numbers of the report, the transition-width table and the claims, from every data file
# (cheap, so also remade whenever the binary that computes them is rebuilt).
$(NUMBERS) $(WIDTHS) $(CLAIMS) &: $(ALL_DATA) $(SOURCE_FILES) paper/checks.json $(KNUDSEN)
	$(KNUDSEN) report-numbers --plan paper/checks.json --data data --suffix "$(SFX)" --fidelity $(RUN_FIDELITY) \
	  --sources $(SOURCES_DIR) --shard-hours $(SHARD_HOURS) --out $(NUMBERS) --widths $(WIDTHS) --claims $(CLAIMS)

# --- figures ----------------------------------------------------------------------------------
# One gnuplot script per figure, figures/<name>.gp: cairolatex (LaTeX fonts) compiled to a
# standalone vector PDF, and a pngcairo PNG for a quick look. Each rule names the script and the
# data the figure draws.
figure = figures/$(1)$(SFX).pdf figures/$(1)$(SFX).png
fig    = figures/$(basename $(notdir $<))$(SFX)
GNUPLOT = gnuplot -e "sfx='$(SFX)'; kind='$(1)'; out='$(2)'"
define draw
$(call GNUPLOT,pdf,$(fig).tex) $<
pdflatex -interaction=batchmode -halt-on-error -output-directory figures $(fig).tex >/dev/null || { tail -20 $(fig).log; exit 1; }
rm -f $(fig).aux $(fig).log
$(call GNUPLOT,png,$(fig).png) $<
endef

$(call figure,fig1ab) &: figures/fig1ab.gp figures/style.gp $(call dat,fig1ab-a fig1ab-b fig1ab-geometry) | deps-figures
	$(draw)
$(call figure,fig1) &: figures/fig1.gp figures/style.gp $(call csv,fig1) | deps-figures
	$(draw)
$(call figure,fig2) &: figures/fig2.gp figures/style.gp $(call csv,fig2) | deps-figures
	$(draw)
$(call figure,fig3) &: figures/fig3.gp figures/style.gp $(call dat,fig3a-trace fig3b-trace) | deps-figures
	$(draw)
$(call figure,fig4) &: figures/fig4.gp figures/style.gp \
    $(call csv,fig4-e0.999 fig4-e0.999-hydro fig4-e0.9995 fig4-e0.9995-hydro fig5-N187 fig5-N187-hydro) | deps-figures
	$(draw)
$(call figure,fig5) &: figures/fig5.gp figures/style.gp $(call csv,fig5-N187 fig5-N187-hydro fig5-N567 fig5-N567-hydro) | deps-figures
	$(draw)
$(call figure,fig6) &: figures/fig6.gp figures/style.gp $(call csv,fig5-N187 fig5-N187-hydro) | deps-figures
	$(draw)
$(call figure,fig7) &: figures/fig7.gp figures/style.gp $(call csv,fig5-N567 fig5-N567-hybrid fig5-N567-hybrid-footnote) | deps-figures
	$(draw)
$(call figure,exact-vs-shooting) &: figures/exact-vs-shooting.gp figures/style.gp $(call csv,fig5-N187-hydro fig5-N187-shooting) \
    | deps-figures
	$(draw)
$(call figure,ideal-gas) &: figures/ideal-gas.gp figures/style.gp $(call csv,fig5-N187 fig5-N187-hydro fig5-N187-ideal) | deps-figures
	$(draw)
$(call figure,transition-width) &: figures/transition-width.gp figures/style.gp $(WIDTHS) | deps-figures
	$(draw)
$(call figure,rare-events) &: figures/rare-events.gp figures/style.gp $(call dat,$(foreach s,$(RARE_SCENES),$(s)-launches $(s)-depths)) \
    | deps-figures
	$(draw)
$(call figure,work-precision) &: figures/work-precision.gp figures/style.gp $(call dat,work-precision work-precision-exact) | deps-figures
	$(draw)
$(call figure,md-work-precision) &: figures/md-work-precision.gp figures/style.gp $(call dat,md-work-precision) | deps-figures
	$(draw)
$(call figure,convergence) &: figures/convergence.gp figures/style.gp $(call dat,$(CONV_SCENES:%=%-convergence)) | deps-figures
	$(draw)
$(call figure,expansions) &: figures/expansions.gp figures/style.gp \
    $(call dat,$(foreach s,$(RARE_SCENES),$(foreach k,depth duration waiting shares,$(s)-exp-$(k)))) | deps-figures
	$(draw)
$(call figure,gas-episodes) &: figures/gas-episodes.gp figures/style.gp \
    $(call dat,$(foreach s,$(RARE_SCENES),$(foreach k,duration gap kmax fraction,$(s)-gas-$(k)))) | deps-figures
	$(draw)
$(call figure,relaxation) &: figures/relaxation.gp figures/style.gp \
    $(call dat,$(RELAX_SCENES:%=%-relax-cluster) $(RELAX_HOMOGENEOUS:%=%-relax-homogeneous)) | deps-figures
	$(draw)

FIGURES := fig1ab fig1 fig2 fig3 fig4 fig5 fig6 fig7 exact-vs-shooting ideal-gas transition-width rare-events \
           work-precision md-work-precision convergence expansions gas-episodes relaxation
FIG_PDF := $(FIGURES:%=figures/%$(SFX).pdf)
FIG_PNG := $(FIGURES:%=figures/%$(SFX).png)

# --- report -----------------------------------------------------------------------------------
# One report per fidelity (paper/report.pdf, paper/report-quick.pdf, ...): the job name picks
# its numbers file, paper/generated/<job>-numbers.tex, which also names its figures.
REPORT := paper/report$(SFX).pdf
$(REPORT): paper/report.tex paper/exact_solution.tex $(NUMBERS) $(FIG_PDF) \
    paper/generated/sweep-$(REPORT_SWEEP)-numbers.tex figures/sweep-$(REPORT_SWEEP).pdf | deps-report
	cd paper && latexmk -pdf -jobname=report$(SFX) -interaction=nonstopmode -halt-on-error -silent report.tex \
	  >/dev/null || { tail -30 report$(SFX).log; exit 1; }
	@! grep -E "undefined|Undefined" paper/report$(SFX).log

# --- goals ------------------------------------------------------------------------------------
.PHONY: all banner data md-data figures report check clean check-quick pipeline-all plan
.DELETE_ON_ERROR:
.SECONDARY:

# `make all` builds once, says what it will take and run, then runs the pipeline on every core.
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

# What make all will take and run, with the CPU the runs need by their calibration (a few
# seconds of each run scene, remade when the scene changes).
# A scene's relaxation runs as REPLICASxDURATIONxSTARTS.
relax_spec = $(if $(filter $(1),$(RELAX_SCENES)),$(RELAX_REPLICAS)x$(RELAX_DURATION_$(1))x$(if \
  $(filter $(1),$(RELAX_HOMOGENEOUS)),2,1),0x0x0)
banner: $(foreach s,$(RUN_SCENES),data/plan/$(s)$(SFX).mk)
	@tools/pipeline-banner.sh "$(FIDELITY)" "$(RUN_FIDELITY)" "$(TAKEN)" "$(RELEASE)" "$(RELAX_SCALE)" \
	  $(foreach s,$(RUN_SCENES),$(s):$(call relax_spec,$(s)))
	@$(MAKE) --no-print-directory SWEEP=$(REPORT_SWEEP) sweep-banner

$(KNUDSEN):
	$(MAKE) build-pipeline

$(shell mkdir -p data paper/generated)

# Generated files only: nothing git tracks lives where these patterns reach.
clean:
	rm -f data/*.json data/*.csv data/*.dat figures/*.pdf figures/*.png figures/*.tex figures/*.aux figures/*.log
	rm -rf paper/generated data/plan data/calibration data/release data/release-bits.txt data/decision* data/sources* data/locks
	cd paper && rm -f report*.pdf report*.aux report*.log report*.fls report*.fdb_latexmk report*.out
