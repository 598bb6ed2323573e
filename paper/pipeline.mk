# The literate pipeline: data/ from the binary and paper/scenes/, figures/ from figures/*.gp,
# paper/report.pdf from paper/report.tex. Included by the top-level Makefile; see
# README.md, "Reproducing the figures".
#
#   make all      [FIDELITY=quick|default|paper]   every figure and the report, on $(JOBS) cores
#   make data | figures | report | check | clean
#
# Every data file carries its fidelity in its name (data/fig1-quick.json, data/fig1.json,
# data/fig1-paper.json), so the levels never overwrite one another.

FIDELITY ?= default
SCENES   := paper/scenes
# Quick: 1/20 of each scene's averaging time, for CI. Paper: the paper's 5e7 t0 per run, except
# where PAPER_DURATION_<scene> caps it (the report states the time actually averaged).
QUICK_SCALE    := 0.05
PAPER_DURATION := 5e7
PAPER_DURATION_fig5-N567 := 5e6
# The x_CM traces and the configurations of Fig. 1(a, b) show a window of the dynamics, the same
# at every fidelity.
TRACE_SCENES := fig3a fig3b fig1ab

ifeq ($(FIDELITY),quick)
  SFX := -quick
else ifeq ($(FIDELITY),default)
  SFX :=
else ifeq ($(FIDELITY),paper)
  SFX := -paper
else
  $(error FIDELITY must be quick, default or paper (got '$(FIDELITY)'))
endif

# At paper fidelity the long runs write a checkpoint every 10 minutes and resume from it after
# an interruption (a checkpoint of other parameters is refused with a message naming it).
md_checkpoint = $(if $(filter paper,$(FIDELITY)),--checkpoint $(1).ckpt --checkpoint-every 600 $(if $(wildcard $(1).ckpt),--resume $(1).ckpt))

# The md flags of a scene at this fidelity.
md_fidelity = $(if $(filter $(1),$(TRACE_SCENES)),,$(if $(filter quick,$(FIDELITY)),--duration-scale $(QUICK_SCALE),$(if $(filter paper,$(FIDELITY)),--duration $(or $(PAPER_DURATION_$(1)),$(PAPER_DURATION)))))

# C is fitted once, on the N = 187, e = 0.9999 profile, and reused by every other hydro run.
C_SCENE := fig5-N187
C_FILE  := data/$(C_SCENE)-hydro$(SFX).json
fitted_C = $$($(KNUDSEN) extract --in $(C_FILE) --key /meta/C)

# Independent replicas (seeds 2..) of the Fig. 4 scenes, for the MD transition width.
WIDTH_SCENES := fig4-e0.999 fig4-e0.9995 fig5-N187
REPLICAS     := 2 3 4

MD_SCENES    := fig1 fig1ab fig3a fig3b fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
HYDRO_SCENES := fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567
FIGURES      := fig1ab fig1 fig2 fig3 fig4 fig5 fig6 fig7 exact-vs-shooting ideal-gas transition-width work-precision \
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
REPLICA_DATA := $(foreach s,$(WIDTH_SCENES),$(foreach r,$(REPLICAS),$(call d,$(s)-r$(r)).json))
BENCH_DATA  := $(call d,work-precision).json $(call d,md-work-precision).json
COLLISION_DATA := $(call d,fig2).json
CHECK_DATA  := $(MD_DATA) $(MODEL_DATA) $(COLLISION_DATA)
ALL_DATA    := $(CHECK_DATA) $(ERRFIT_DATA) $(CFIT_DATA) $(REPLICA_DATA) $(BENCH_DATA)
REPORT      := paper/report$(SFX).pdf
NUMBERS     := paper/generated/report$(SFX)-numbers.tex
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
FIG_DATA_work-precision := $(call d,work-precision).dat $(call d,work-precision-exact).dat
FIG_DATA_md-work-precision := $(call d,md-work-precision).dat

FIG_PDF := $(FIGURES:%=figures/%$(SFX).pdf)
FIG_PNG := $(FIGURES:%=figures/%$(SFX).png)

.PHONY: all data figures report check clean check-quick pipeline-all
.DELETE_ON_ERROR:
.SECONDARY:

# `make all` builds once, then runs the pipeline on every core.
all: deps-report build
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=$(FIDELITY) pipeline-all
pipeline-all: report figures

data: $(ALL_DATA)
figures: $(FIG_PDF) $(FIG_PNG)
report: $(REPORT)

# The checks on freshly made quick data (C++ only), part of `make test`.
check-quick: build
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=quick check

check: $(CHECK_DATA) | $(KNUDSEN)
	$(KNUDSEN) check --plan paper/checks.json --data data --suffix "$(SFX)"

$(KNUDSEN):
	$(MAKE) build

$(shell mkdir -p data paper/generated)

# --- data ---------------------------------------------------------------------------------
# Pattern rules of a scene: the most specific (longest suffix) wins, so "fig5-N187-hydro" is a
# hydro run of the scene fig5-N187, never an MD run of a scene of that name.
data/%$(SFX).json data/%$(SFX).csv: $(SCENES)/%.json | $(KNUDSEN)
	$(KNUDSEN) md --scene $< $(call md_fidelity,$*) $(call md_checkpoint,data/$*$(SFX)) --out data/$*$(SFX).json --csv data/$*$(SFX).csv
	rm -f data/$*$(SFX).ckpt

define replica_rule
data/%-r$(1)$$(SFX).json: $$(SCENES)/%.json | $$(KNUDSEN)
	$$(KNUDSEN) md --scene $$< --seed $(1) $$(call md_fidelity,$$*) $$(call md_checkpoint,$$(@:.json=)) --out $$@
	rm -f $$(@:.json=.ckpt)
endef
$(foreach r,$(REPLICAS),$(eval $(call replica_rule,$(r))))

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

$(call d,work-precision).json: | $(KNUDSEN)
	$(BUILD)/knudsen-bench-hydro_work_precision --out $@

$(call d,work-precision).dat: $(call d,work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /shooting --columns rtol,error_T,error_n,cpu_seconds,function_evaluations --out $@

# The closed form's own cost, one line: cpu_seconds points.
$(call d,work-precision-exact).dat: $(call d,work-precision).json | $(KNUDSEN)
	c=$$($(KNUDSEN) extract --in $< --key /exact/cpu_seconds) && p=$$($(KNUDSEN) extract --in $< --key /exact/points) \
	  && printf '%s %s\n' "$$c" "$$p" > $@

# MD error against CPU time, our protocol against the paper's (bench/md_work_precision.cpp).
$(call d,md-work-precision).json: | $(KNUDSEN)
	$(BUILD)/knudsen-bench-md_work_precision $(MDWP_FLAGS) --out $@ > /dev/null

$(call d,md-work-precision).dat: $(call d,md-work-precision).json | $(KNUDSEN)
	$(KNUDSEN) extract --in $< --rows /series \
	  --columns snapshot_every_t0,duration_t0,cpu_seconds,error_n,error_T,error_n_dilute,error_T_dilute --out $@

# The numbers of the report and the transition-width table, from every data file (cheap, so
# also remade whenever the binary that computes them is rebuilt).
$(NUMBERS) $(WIDTHS) &: $(ALL_DATA) paper/checks.json $(KNUDSEN)
	$(KNUDSEN) report-numbers --plan paper/checks.json --data data --suffix "$(SFX)" --fidelity $(FIDELITY) \
	  --out $(NUMBERS) --widths $(WIDTHS)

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
$(REPORT): paper/report.tex paper/exact_solution.tex $(NUMBERS) $(FIG_PDF) | deps-report
	cd paper && latexmk -pdf -jobname=report$(SFX) -interaction=nonstopmode -halt-on-error -silent report.tex \
	  >/dev/null || { tail -30 report$(SFX).log; exit 1; }
	@! grep -E "undefined|Undefined" paper/report$(SFX).log

clean:
	rm -f data/*.json data/*.csv data/*.dat figures/*.pdf figures/*.png figures/*.tex figures/*.aux figures/*.log
	rm -rf paper/generated
	cd paper && rm -f report*.pdf report*.aux report*.log report*.fls report*.fdb_latexmk report*.out
