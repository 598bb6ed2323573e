# Sweeps (docs/sweeps.md): paper/sweeps/<name>.json names a base scene and axes over N, e (or
# N epsilon) and L; knudsen sweep expands it into one point scene per combination, and every
# point runs as ordinary MD from each start the sweep names, one first-passage run a start: from
# the homogeneous start until every replica has clustered for good and averaged beyond it, or
# its budget ends; from the packed start, to its budget (its escape time or a lower bound). The
# budgets are in collisions and t0. Then the models at the point, and the map (knudsen map) with
# its figure and the report's numbers.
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
RELEASE ?= results/paper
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

# $(1) the point, $(2) the start: one first-passage run (docs/sweeps.md), with the flags
# knudsen sweep gives the start at that point (its budget in collisions and t0, and for the
# homogeneous start --after-clustering); or, for a point with a release scene
# (SWEEP_RELEASE_<point>), its packed start is the release's run of that scene, unpacked.
define sweep_start_rule
ifneq ($$(and $$(SWEEP_RELEASE_$(1)),$$(filter cluster,$(2))),)
$(SWEEP_RUNS)/$(1)-$(2).json: $(SWEEP_DIR)/keys/$(1).txt $(RELEASE)/data/$$(SWEEP_RELEASE_$(1))-paper.json.gz
	@mkdir -p $(SWEEP_RUNS)
	gzip -dc $(RELEASE)/data/$(SWEEP_RELEASE_$(1))-paper.json.gz > $$@.tmp && mv $$@.tmp $$@
else
$(SWEEP_RUNS)/$(1)-$(2).json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_DIR)/keys/$(1).txt | $(KNUDSEN)
	@mkdir -p $(SWEEP_RUNS)
	$$(call md_lock,$$@) $$(call sweep_launch,$(1)-$(2),$$(call sweep_cap,$(1),$(2)),$(SWEEP_RUNS)/$(1)-$(2)) \
	  tools/or-failed.sh $$@ -- $(KNUDSEN) md --scene $$< --init $(2) --transient 0 --seed $(RELAX_SEED_$(2)) \
	  $(SWEEP_FLAGS_$(1)_$(2)) $$(if $(SCHEDULER),--checkpoint $(SWEEP_RUNS)/$(1)-$(2).ckpt) \
	  --threads $(MD_THREADS) --quiet --out $$@
endif
endef
# The collision cap of a point's start (for the scheduler's time limit).
sweep_cap = $(shell sed -n 's/^$(1) $(2) \([^ ]*\) .*/\1/p' $(SWEEP_DIR)/plan.txt)

# $(1) the point: the models, fitted to (hydro-fit) or compared with the first start's run, the
# hydrodynamic model at the pipeline's one C (the release's, at FIDELITY=best), and the hybrid
# with the wall's plateau (T0, Eq. 16) and with the plateau the MD follows (footnote 27,
# [1 - (1 - e)/2]^{2(N-1)} T0).
define sweep_point_rule
$(SWEEP_RUNS)/$(1)-hydro-fit.json: $(SWEEP_DIR)/points/$(1).json $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json | $(KNUDSEN)
	tools/or-failed.sh $$@ --from $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json -- \
	  $(KNUDSEN) hydro --scene $$< --fit $(SWEEP_RUNS)/$(1)-$(SWEEP_MODEL_START).json --out $$@
$(SWEEP_RUNS)/$(1)-hydro-C.json: $(SWEEP_DIR)/points/$(1).json $(C_FILE) | $(KNUDSEN)
	tools/or-failed.sh $$@ -- $(KNUDSEN) hydro --scene $$< --C $$(fitted_C) --out $$@
$(SWEEP_RUNS)/$(1)-hybrid.json: $(SWEEP_DIR)/points/$(1).json | $(KNUDSEN)
	tools/or-failed.sh $$@ -- $(KNUDSEN) hybrid --scene $$< --out $$@
$(SWEEP_RUNS)/$(1)-hybrid-footnote.json: $(SWEEP_DIR)/points/$(1).json | $(KNUDSEN)
	tools/or-failed.sh $$@ -- $(KNUDSEN) hybrid --scene $$< --plateau footnote --out $$@
endef

$(foreach p,$(SWEEP_POINTS),$(foreach s,$(SWEEP_STARTS),$(eval $(call sweep_start_rule,$(p),$(s)))))
$(foreach p,$(SWEEP_POINTS),$(eval $(call sweep_point_rule,$(p))))
.PRECIOUS: $(SWEEP_RUNS)/%.json

SWEEP_MD := $(foreach p,$(SWEEP_POINTS),$(foreach s,$(SWEEP_STARTS),$(SWEEP_RUNS)/$(p)-$(s).json))
SWEEP_MODELS := $(foreach p,$(SWEEP_POINTS),$(foreach m,hydro-fit hydro-C hybrid hybrid-footnote,$(SWEEP_RUNS)/$(p)-$(m).json))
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
	@awk -v rate=$(SWEEP_RATE) -v cores=$(CORES) -v taken=$(words $(SWEEP_TAKEN)) \
	  -v from="$(or $(SWEEP_PUBLISHED),no published map)" '!/^#/ { runs++; c += $$3; if ($$3 == 0) rel++ } \
	  END { printf "sweep-plan: %s: %d points taken from %s; to run: %d first-passage runs (%d of them the release'"'"'s, no MD)\n", \
	    "$(SWEEP)", taken, from, runs, rel; \
	  printf "sweep-plan: at most %.3g CPU h by their caps (%.3g collisions, %.3g collisions/CPU s), %.3g h on %d cores;\n", \
	    c / rate / 3600, c, rate, c / rate / 3600 / cores, cores; \
	  printf "sweep-plan: a homogeneous start that clusters, and a point that collapses, cost less; the caps per run: $(SWEEP_DIR)/plan.txt\n" }' \
	  $(SWEEP_DIR)/plan.txt

# What the sweep takes and runs, for make all's banner.
sweep_cap_text  = (at most $$(awk '!/^\#/ { c += $$3 } END { printf "%.2g", c / $(SWEEP_RATE) / 3600 }' $(SWEEP_DIR)/plan.txt) CPU h by the caps; make sweep-plan)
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
