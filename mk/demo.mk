# mk/demo.mk - reproducing the paper: make validate, make demo, make plots.
#
#   make validate   ABC on the Karaboga & Akay (2009) benchmarks, ours beside published
#   make demo       the paper's single target and 100-point study, CSV + PNG + REPORT.md
#   make plots      redraw the PNGs from the CSVs under results/
#
# RESULTS is where the demo writes (git-ignored).

RESULTS ?= results
VALIDATE := $(BUILD)/validate
VALIDATE_ARGS ?=

.PHONY: validate demo plots demo-test

$(VALIDATE): src/tools/validate.c $(LIB) $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ src/tools/validate.c $(LIB) -lm

validate: $(VALIDATE)
	$(VALIDATE) $(VALIDATE_ARGS)
