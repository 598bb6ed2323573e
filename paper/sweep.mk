# Sweeps (docs/sweeps.md): paper/sweeps/<name>.json names a base scene and axes over N, e (or
# N epsilon) and L; knudsen sweep expands it into one point scene per combination, and every
# point runs as ordinary MD from each start the sweep names: a relaxation run from the start,
# then an averaging run with the transient that relaxation asked for, to the sweep's target
# error or its cap in collisions, whichever comes first. Then the models at the point, and the
# map (knudsen map) with its figure and the report's numbers.
#
#   make sweep [SWEEP=limits]         the map of paper/sweeps/$(SWEEP).json: data/sweeps/$(SWEEP)/
#                                     map.json, figures/sweep-$(SWEEP).pdf
#   make sweep-plan [SWEEP=...]       the runs and the CPU their caps allow, before running any
#   make limits-check                 (part of make test) this binary makes the published map's
#                                     bits and, from its points, its boundaries and numbers
#
# A published sweep (results/<name>/map.json, docs/release.md) is a cache like the release: a
# point whose key (its scene, starts and run flags) is the published one is taken from it, at
# every fidelity, and only the others run. The report's section "Beyond the paper" reads the
# map of REPORT_SWEEP.
#
# A point's scene and keys are rewritten only when they change, and are its runs' prerequisites,
# so that editing a sweep re-runs exactly the points it changed. Under SCHEDULER=slurm every run
# of a point goes to the scheduler, with the CPU its cap allows.
SWEEP      ?= limits
SWEEP_FILE := paper/sweeps/$(SWEEP).json
SWEEP_DIR  := data/sweeps/$(SWEEP)
SWEEP_RUNS := $(SWEEP_DIR)/runs
SWEEP_GOALS := sweep sweep-data sweep-plan limits-check
SWEEP_PUBLISHED := $(wildcard results/$(SWEEP)/map.json)
# The engine's speed the plan and the scheduler's time limits assume, in collisions per CPU
# second (a caps' bound, not a measurement of the run: the runs record their own CPU).
SWEEP_RATE ?= 1e7

# Read where a goal needs the sweep: its own, and the report's.
ifneq ($(filter $(SWEEP_GOALS) all banner sweep-banner pipeline-all report from-release,$(MAKECMDGOALS)),)
  ifeq ($(wildcard $(SWEEP_FILE)),)
    $(error SWEEP=$(SWEEP): no sweep file $(SWEEP_FILE) (the sweeps: $(notdir $(basename $(wildcard paper/sweeps/*.json)))))
  endif
  # Which published map the points are taken from (SWEEP_PUBLISHED= takes none), rewritten only
  # when it changes, so that the expansion follows it.
  $(call keep_value,$(SWEEP_DIR)/published.txt,$(SWEEP_PUBLISHED))
  -include $(SWEEP_DIR)/points.mk
endif

$(SWEEP_DIR)/points.mk: $(SWEEP_FILE) $(wildcard $(SCENES)/*.json) $(SWEEP_PUBLISHED) $(SWEEP_DIR)/published.txt | $(KNUDSEN)
	$(KNUDSEN) sweep --sweep $< --scenes $(SCENES) --dir $(SWEEP_DIR) $(if $(SWEEP_PUBLISHED),--published $(SWEEP_PUBLISHED))

# The first start is the one the models are fitted to and compared with.
SWEEP_MODEL_START = $(firstword $(SWEEP_STARTS))
sweep_cpu = $(shell awk 'BEGIN { printf "%d", $(1) / $(SWEEP_RATE) + 1 }')
ifeq ($(SCHEDULER),slurm)
  sweep_launch = tools/slurm-shard.sh --name knudsen-$(SWEEP)-$(1) --cpu $(call sweep_cpu,$(2)) --checkpoint $(3).ckpt \
                 --retries $(SHARD_RETRIES) --margin $(SHARD_TIME_MARGIN) --flags '$(SLURM_FLAGS)' --
endif

# $(1) the point, $(2) the start: a pilot of SWEEP_PILOT t0 (one replica) gives the collision
# rate from which the relaxation run's length is set, and the relaxation run's rate the
# averaging run's (tools/sweep-durations.sh).
SWEEP_PILOT := 20
define sweep_start_rule
$(SWEEP_RUNS)/$(1)-$(2)-pilot.json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_DIR)/keys/$(1)-relax.txt | $(KNUDSEN)
	@mkdir -p $(SWEEP_RUNS)
	$$(call sweep_launch,$(1)-$(2)-pilot,$(SWEEP_RELAX_CAP),$(SWEEP_RUNS)/$(1)-$(2)-pilot) \
	  tools/or-failed.sh $$@ -- $(KNUDSEN) md --scene $$< --init $(2) --transient 0 --seed $(RELAX_SEED_$(2)) \
	  --duration $(SWEEP_PILOT) --replicas 1 --trace-every $(SWEEP_PILOT) \
	  $$(if $(SCHEDULER),--checkpoint $(SWEEP_RUNS)/$(1)-$(2)-pilot.ckpt) --quiet --out $$@
$(SWEEP_RUNS)/$(1)-$(2)-relax.json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_RUNS)/$(1)-$(2)-pilot.json | $(KNUDSEN)
	$$(call md_lock,$$@) $$(call sweep_launch,$(1)-$(2)-relax,$(SWEEP_RELAX_CAP),$(SWEEP_RUNS)/$(1)-$(2)-relax) \
	  tools/or-failed.sh $$@ --from $(SWEEP_RUNS)/$(1)-$(2)-pilot.json -- $(KNUDSEN) md --scene $$< --init $(2) --transient 0 \
	  --seed $(RELAX_SEED_$(2)) $$$$(tools/sweep-durations.sh $(KNUDSEN) relax $(SWEEP_RUNS)/$(1)-$(2)-pilot.json \
	  $(SWEEP_REPLICAS) $(SWEEP_RELAX_MIN) $(SWEEP_RELAX_MAX) $(SWEEP_RELAX_CAP)) \
	  $$(if $(SCHEDULER),--checkpoint $(SWEEP_RUNS)/$(1)-$(2)-relax.ckpt) --threads $(MD_THREADS) --quiet --out $$@
$(SWEEP_RUNS)/$(1)-$(2)-relaxation.json: $(SWEEP_RUNS)/$(1)-$(2)-relax.json | $(KNUDSEN)
	tools/or-failed.sh $$@ --from $$< -- $(KNUDSEN) relaxation --in $$< --out $$@
$(SWEEP_RUNS)/$(1)-$(2).json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_DIR)/keys/$(1).txt $(SWEEP_RUNS)/$(1)-$(2)-relax.json \
    $(SWEEP_RUNS)/$(1)-$(2)-relaxation.json | $(KNUDSEN)
	$$(call md_lock,$$@) $$(call sweep_launch,$(1)-$(2),$(SWEEP_AVERAGE_CAP),$(SWEEP_RUNS)/$(1)-$(2)) \
	  tools/or-failed.sh $$@ --from $(SWEEP_RUNS)/$(1)-$(2)-relax.json -- \
	  sh -c 'tr=$$$$(tools/sweep-transient.sh $(KNUDSEN) $(SWEEP_RUNS)/$(1)-$(2)) && exec $(KNUDSEN) md --scene $$< --init $(2) \
	  --transient $$$$tr $$$$(tools/sweep-durations.sh $(KNUDSEN) average $(SWEEP_RUNS)/$(1)-$(2)-relax.json $(SWEEP_REPLICAS) \
	  $(SWEEP_AVERAGE_MIN) $(SWEEP_AVERAGE_MAX) $(SWEEP_AVERAGE_CAP) $$$$tr) $(SWEEP_TARGET) \
	  $$(if $(SCHEDULER),--checkpoint $(SWEEP_RUNS)/$(1)-$(2).ckpt) --threads $(MD_THREADS) --quiet --out $$@'
endef

# $(1) the point: the models, fitted to (hydro-fit) or compared with the first start's run, and
# the hydrodynamic model at the pipeline's one C (the release's, at FIDELITY=best).
define sweep_point_rule
$(SWEEP_RUNS)/$(1)-hydro-fit.json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json | $(KNUDSEN)
	tools/or-failed.sh $$@ --from $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json -- \
	  $(KNUDSEN) hydro --scene $$< --fit $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json --out $$@
$(SWEEP_RUNS)/$(1)-hydro-C.json: $(SWEEP_DIR)/points/$(1).json $(C_FILE) | $(KNUDSEN)
	tools/or-failed.sh $$@ -- $(KNUDSEN) hydro --scene $$< --C $$(fitted_C) --out $$@
$(SWEEP_RUNS)/$(1)-hybrid.json: $(SWEEP_DIR)/points/$(1).json | $(KNUDSEN)
	tools/or-failed.sh $$@ -- $(KNUDSEN) hybrid --scene $$< --out $$@
endef

$(foreach p,$(SWEEP_POINTS),$(foreach s,$(SWEEP_STARTS),$(eval $(call sweep_start_rule,$(p),$(s)))))
$(foreach p,$(SWEEP_POINTS),$(eval $(call sweep_point_rule,$(p))))
.PRECIOUS: $(SWEEP_RUNS)/%.json

SWEEP_MD := $(foreach p,$(SWEEP_POINTS),$(foreach s,$(SWEEP_STARTS),$(SWEEP_RUNS)/$(p)-$(s).json))
SWEEP_MODELS := $(foreach p,$(SWEEP_POINTS),$(foreach m,hydro-fit hydro-C hybrid,$(SWEEP_RUNS)/$(p)-$(m).json))
SWEEP_MAP := $(SWEEP_DIR)/map.json
SWEEP_OUT := $(SWEEP_MAP) $(SWEEP_DIR)/map.dat $(SWEEP_DIR)/boundaries.dat paper/generated/sweep-$(SWEEP)-numbers.tex

.PHONY: sweep sweep-data sweep-plan
sweep-data: $(SWEEP_MD)
sweep: $(SWEEP_OUT) figures/sweep-$(SWEEP).pdf

$(SWEEP_OUT) &: $(SWEEP_MD) $(SWEEP_MODELS) $(SWEEP_FILE) $(SWEEP_DIR)/points.mk $(SWEEP_PUBLISHED) \
    $(SWEEP_DIR)/published.txt $(KNUDSEN)
	$(KNUDSEN) map --sweep $(SWEEP_FILE) --scenes $(SCENES) --dir $(SWEEP_DIR) --out $(SWEEP_MAP) \
	  $(if $(SWEEP_PUBLISHED),--published $(SWEEP_PUBLISHED)) \
	  --table $(SWEEP_DIR)/map.dat --boundaries $(SWEEP_DIR)/boundaries.dat --numbers paper/generated/sweep-$(SWEEP)-numbers.tex

figures/sweep-$(SWEEP).pdf: figures/sweep-map.gp figures/style.gp $(SWEEP_DIR)/map.dat $(SWEEP_DIR)/boundaries.dat | deps-figures
	gnuplot -e "table='$(SWEEP_DIR)/map.dat'; bounds='$(SWEEP_DIR)/boundaries.dat'; kind='pdf'; out='figures/sweep-$(SWEEP).tex'" $<
	pdflatex -interaction=batchmode -halt-on-error -output-directory figures figures/sweep-$(SWEEP).tex >/dev/null \
	  || { tail -20 figures/sweep-$(SWEEP).log; exit 1; }
	rm -f figures/sweep-$(SWEEP).aux figures/sweep-$(SWEEP).log

sweep-plan: $(SWEEP_DIR)/points.mk
	@n=$(words $(SWEEP_POINTS)); s=$(words $(SWEEP_STARTS)); \
	awk -v n=$$n -v s=$$s -v r=$(SWEEP_RELAX_CAP) -v a=$(SWEEP_AVERAGE_CAP) -v rate=$(SWEEP_RATE) -v cores=$(CORES) 'BEGIN { \
	  runs = n * s; cpu = runs * (r + a) / rate; \
	  printf "sweep-plan: %s: %d points taken from %s; to run: %d points x %d starts = %d relaxation and %d averaging runs\n", \
	    "$(SWEEP)", $(words $(SWEEP_TAKEN)), "$(or $(SWEEP_PUBLISHED),no published map)", n, s, runs, runs; \
	  printf "sweep-plan: at most %.3g CPU h by their caps (%.3g + %.3g collisions a start, %.3g collisions/CPU s), %.3g h on %d cores;\n", \
	    cpu / 3600, r, a, rate, cpu / 3600 / cores, cores; \
	  printf "sweep-plan: the averaging runs add their transients (the relaxation asks for them), " \
	    "points that reach the target or collapse cost less\n" }'

# What the sweep takes and runs, for make all's banner.
sweep_cap_hours = $(words $(SWEEP_POINTS)) * $(words $(SWEEP_STARTS)) * ($(SWEEP_RELAX_CAP) + $(SWEEP_AVERAGE_CAP)) / $(SWEEP_RATE) / 3600
sweep_cap_text  = (at most $$(awk 'BEGIN { printf "%.2g", $(sweep_cap_hours) }') CPU h by the caps; make sweep-plan)
sweep-banner: $(SWEEP_DIR)/points.mk
	@echo "make all: the sweep $(SWEEP) (report, Beyond the paper): $(words $(SWEEP_TAKEN)) points from" \
	  "$(or $(SWEEP_PUBLISHED),no published map), $(words $(SWEEP_POINTS)) to run$(if $(SWEEP_POINTS), $(sweep_cap_text))"

# The published map (results/$(SWEEP)/): this binary re-makes the state of one published run
# where its transient ended (LIMITS_CHECK_POINT, its first start), and the map remade from the
# published points (their boundaries and the report's numbers) is the published one.
LIMITS_CHECK_POINT ?= N20-Ne0.1
limits-check: build-pipeline
	tools/limits-check.sh $(KNUDSEN) $(SWEEP_FILE) $(SCENES) results/$(SWEEP) $(LIMITS_CHECK_POINT) $(BUILD)/limits-check
.PHONY: sweep-banner limits-check
