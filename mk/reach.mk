# mk/reach.mk - reachability maps (swarmik reach): the demo map and its benchmark.
#
#   make reach-demo   the KUKA iiwa 14's map at 0.1 m, 50 orientations, in two shards,
#                     into $(RESULTS)/reach_iiwa14.csv and its figure .png
#                     (REACH_STEP=, REACH_K= change the grid; REACH_FIGURE=docs/reach_iiwa14.png
#                     also puts the figure where docs/reach.md shows it)
#   make bench-reach  (part of make bench) the map's time, poses per second, one process and
#                     two shards, 1x and 4x budget, memory, and a sample of its poses solved
#                     by KDL's LMA with restarts beside (mk/bench_reach.sh), written into
#                     docs/reach.md (mk/reach_doc.sh); REACH_FINE=1 adds the map at half
#                     the step in two shards (minutes more)

REACH_STEP ?= 0.1
REACH_K ?= 50
REACH_SAMPLE ?= 40
REACH_FIGURE ?=
REACH_FINE ?= 0

.PHONY: reach-demo bench-reach
reach-demo: $(CLI)
	@sh mk/deps.sh plots >/dev/null 2>&1 || true
	@REACH_STEP=$(REACH_STEP) REACH_K=$(REACH_K) sh scripts/reach_demo.sh $(CLI) $(RESULTS) $(REACH_FIGURE)

bench-reach: $(CLI)
	@echo; echo "== reach: a reachability map of the iiwa 14 at $(REACH_STEP) m, $(REACH_K) orientations"
	@if sh mk/deps.sh kdl >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_POSE) >/dev/null; then \
	    REACH_FINE=$(REACH_FINE) sh mk/bench_reach.sh $(CLI) $(KDL_POSE) $(REACH_STEP) $(REACH_K) $(REACH_SAMPLE) $(BUILD)/bench-reach.out; \
	else \
	    echo "(KDL skipped: Orocos KDL, kdl_parser or $(CXX) not installed: sh mk/deps.sh kdl)"; \
	    REACH_FINE=$(REACH_FINE) sh mk/bench_reach.sh $(CLI) "" $(REACH_STEP) $(REACH_K) $(REACH_SAMPLE) $(BUILD)/bench-reach.out; \
	fi
	sh mk/reach_doc.sh $(BUILD)/bench-reach.out docs/reach.md

bench: bench-reach
