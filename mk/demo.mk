# mk/demo.mk - reproducing the paper: make validate, make demo, make plots.
#
#   make validate   ABC on the Karaboga & Akay (2009) benchmarks, ours beside published
#   make demo       the paper's single target and 100-point study: CSV, PNG, REPORT.md
#                   (installs what it needs first, or builds without URDF: below)
#   make plots      redraw the PNGs from the CSV files under $(RESULTS)
#   demo-test       (in make test) a small demo run: the CSV files have the columns
#                   the gnuplot scripts read, REPORT.md's numbers are the CSVs'
#
# RESULTS is where the demo writes (git-ignored); DEMO_ENV passes SEEDS=,
# POINT_SEEDS=, JOBS= ... to scripts/demo.sh.

RESULTS ?= results
VALIDATE := $(BUILD)/validate
VALIDATE_ARGS ?=
DEMO_ENV ?=

.PHONY: validate demo plots demo-test

DEPFILES += $(BUILD)/obj/tools/validate.d
$(VALIDATE): $(BUILD)/obj/tools/validate.o $(LIB)
	$(Q)$(LINK) -o $@ $^ $(LINK_LIBS)

validate: $(VALIDATE)
	$(VALIDATE) $(VALIDATE_ARGS)

# make demo sets itself up: it says what it needs (mk/deps.sh plan), installs
# expat when missing, and where it cannot, builds the command line without
# URDF support (the demo's arm is the embedded one) and says so.  The figures
# need gnuplot: installed when missing, and when that cannot be done the demo
# says so and still succeeds with CSV and report.
.PHONY: demo-run
demo:
	@sh mk/deps.sh plan urdf plots
	@if [ "$(URDF)" = 0 ] || sh mk/deps.sh urdf; then u=$(URDF); else u=0; \
	    echo "demo: expat (libexpat1-dev) is missing and cannot be installed here: building swarmik without URDF support (the demo needs none)"; \
	fi; $(MAKE) --no-print-directory URDF=$$u demo-run

demo-run: $(CLI)
	@$(DEMO_ENV) SWARMIK=$(CLI) RESULTS=$(RESULTS) sh scripts/demo.sh
	@if sh mk/deps.sh plots; then \
	    RESULTS=$(RESULTS) sh scripts/plots.sh; \
	else \
	    echo "demo: plots skipped (no gnuplot); CSV files and REPORT.md are in $(RESULTS)/."; \
	    echo "demo: for the figures: sudo apt-get install -y gnuplot-nox && make plots"; \
	fi

plots:
	@sh mk/deps.sh plan plots && sh mk/deps.sh plots
	@RESULTS=$(RESULTS) sh scripts/plots.sh

demo-test: $(CLI) $(VALIDATE)
	@SWARMIK=$(CLI) VALIDATE=$(VALIDATE) REAL=$(REAL) WORK=$(BUILD)/demo-test sh tests/demo/test_demo.sh
