# The release (results/paper/; docs/release.md) as a cache of the expensive MD, and the decision
# of where each MD run comes from. Included by paper/pipeline.mk.
#
#   make from-release    every figure and the report at paper fidelity from the published MD
#                        results, without running MD (the models, figures and text are made here)
#   make release-check   this binary re-runs one published replica to the end of its transient
#                        and must give its state fingerprint; the figure-data checks and the
#                        claims made from the published data must say what the release says
#   make release-checks  records the checks and claims on the published data as the release's
RELEASE := results/paper
RELEASE_CHECK_RUN     := fig5-N187
RELEASE_CHECK_REPLICA := 1
FROM_RELEASE ?=
ifneq ($(FROM_RELEASE),)
  ifneq ($(FIDELITY),paper)
    $(error FROM_RELEASE is for FIDELITY=paper (got '$(FIDELITY)'))
  endif
endif
# An MD result the release lacks stops make from-release with a message rather than running it.
MD_GUARD = $(if $(FROM_RELEASE),echo "from-release: $@ is not in $(RELEASE)/data (it would need MD)" >&2; exit 1; )

# --- where each MD run comes from -------------------------------------------------------------
# The cache is keyed on the runs' inputs: a scene whose file is byte for byte the one the release
# ran (results/paper/scenes.sha256) is, at FIDELITY=best, taken from it with its relaxation runs
# (TAKEN); every other scene is run (RUN_SCENES). FROM_RELEASE takes every published run. Each
# scene's decision is data/decision[-fidelity]/<scene>, rewritten only when it changes and a
# prerequisite of its runs, so that editing a scene, or undoing the edit, remakes exactly that
# scene's data and what reads them.
RELEASE_UNCHANGED := $(shell tools/release.sh unchanged $(RELEASE) $(SCENES))
ifneq ($(FROM_RELEASE),)
  TAKEN := $(filter $(patsubst $(RELEASE)/data/%-paper.json.gz,%,$(wildcard $(RELEASE)/data/*-paper.json.gz)),$(MD_SCENES))
else ifeq ($(FIDELITY),best)
  TAKEN := $(filter $(RELEASE_UNCHANGED),$(MD_SCENES))
else
  TAKEN :=
endif
RUN_SCENES := $(filter-out $(TAKEN),$(MD_SCENES))
DECISIONS  := data/decision$(SFX)
decision_of = $(if $(filter $(1),$(TAKEN)),release,run $(RUN_FIDELITY))
$(foreach s,$(MD_SCENES),$(call keep_value,$(DECISIONS)/$(s),$(call decision_of,$(s))))

# The files a taken scene brings: its run and its relaxation runs, each decided by the scene.
taken_files = data/$(1)$(SFX).json data/$(1)$(SFX).csv \
  $(if $(filter $(1),$(RELAX_SCENES)),data/$(1)-relax-cluster$(SFX).json) \
  $(if $(filter $(1),$(RELAX_HOMOGENEOUS)),data/$(1)-relax-homogeneous$(SFX).json)
TAKEN_FILES := $(foreach s,$(TAKEN),$(call taken_files,$(s)))
scene_of = $(firstword $(subst -relax-, ,$(1)))
$(filter %.json,$(TAKEN_FILES)): data/%$(SFX).json: $(RELEASE)/data/%-paper.json.gz $(DECISIONS)/$$(call scene_of,$$*)
	tools/release.sh take $< $@
$(filter %.csv,$(TAKEN_FILES)): data/%$(SFX).csv: $(RELEASE)/data/%-paper.csv.gz $(DECISIONS)/$$(call scene_of,$$*)
	tools/release.sh take $< $@

# The MD work-precision series, a benchmark of the release's engine, wherever the MD comes from
# the release.
TAKEN_MDWP := $(if $(and $(or $(FROM_RELEASE),$(filter best,$(FIDELITY))),$(wildcard $(RELEASE)/data/md-work-precision-paper.json.gz)),\
  $(call d,md-work-precision).json)
$(TAKEN_MDWP): data/%$(SFX).json: $(RELEASE)/data/%-paper.json.gz
	tools/release.sh take $< $@

# A published run unpacked whole, as a reference the runs here read (md --rare-reference).
data/release/%: $(RELEASE)/data/%.gz
	@mkdir -p data/release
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
SOURCES_DIR  := data/sources$(SFX)
SOURCE_FILES := $(MD_SCENES:%=$(SOURCES_DIR)/%.txt)
$(SOURCES_DIR)/%.txt: $(DECISIONS)/% $$(if $$(filter $$*,$$(TAKEN)),$(RELEASE_BITS))
	@mkdir -p $(@D)
	$(if $(filter $*,$(TAKEN)),echo "release $$(cat $(RELEASE_BITS))",cat $<) > $@

# --- the release's goals ----------------------------------------------------------------------
.PHONY: from-release release-check release-checks release-claims
from-release: deps-report build-pipeline
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=paper FROM_RELEASE=1 RELEASE=$(RELEASE) pipeline-all

# The claims as this binary makes them from the release's data (the models fitted here, as
# make from-release does): paper/claims-paper.json, which $(RELEASE)/claims.json publishes.
release-claims: build-pipeline
	@$(MAKE) --no-print-directory -j$(JOBS) FIDELITY=paper FROM_RELEASE=1 RELEASE=$(RELEASE) paper/claims-paper.json

# The checks on the published data, a check whose data are not yet published counted apart.
# Exit status 1 is a failed check, a result; 2 a usage error.
release_checks = rm -rf $(BUILD)/release && tools/release.sh unpack $(RELEASE) $(BUILD)/release && \
  { $(KNUDSEN) check --plan paper/checks.json --data $(BUILD)/release --suffix -paper --missing unpublished \
    > $(BUILD)/release-checks.txt; test $$? -le 1; }
release_differs = echo "release-check: $(1) no longer say what the release says; if the change is meant," \
  "make release-checks and commit it" >&2; exit 1

release-check: build-pipeline
	tools/release.sh verify $(KNUDSEN) $(RELEASE) $(RELEASE_CHECK_RUN) $(RELEASE_CHECK_REPLICA)
	$(release_checks)
	@diff $(RELEASE)/checks.txt $(BUILD)/release-checks.txt > /dev/null || { diff $(RELEASE)/checks.txt $(BUILD)/release-checks.txt; \
	  $(call release_differs,the checks on the published data ($(BUILD)/release-checks.txt against $(RELEASE)/checks.txt)); }
	@echo "release-check: the checks on the published data say what $(RELEASE)/checks.txt says: $$(tail -1 $(RELEASE)/checks.txt)"
	@$(MAKE) --no-print-directory release-claims
	@diff $(RELEASE)/claims.json paper/claims-paper.json > /dev/null || { diff $(RELEASE)/claims.json paper/claims-paper.json | head -40; \
	  $(call release_differs,the claims made from the published data (paper/claims-paper.json against $(RELEASE)/claims.json)); }
	@echo "release-check: the claims made from the published data are the release's ($(RELEASE)/claims.json)"

# The release's own record of its checks (a failed check there is a published finding, one the
# paper's statement disagrees with; release-check asks that they stay what they were).
release-checks: build-pipeline
	$(release_checks)
	cp $(BUILD)/release-checks.txt $(RELEASE)/checks.txt
	@$(MAKE) --no-print-directory release-claims
	cp paper/claims-paper.json $(RELEASE)/claims.json
	@tail -1 $(RELEASE)/checks.txt
