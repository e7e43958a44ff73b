# mk/keepout_bench.mk - keep-out IK on a work cell, beside KDL + FCL (part of make bench).
#
#   make bench-keepout   for the iiwa 14 and the Panda (data/robots' URDFs, the sphere
#                        models and the work cell of examples/keepout: a table top, a post
#                        beside the arm, a shelf above), BENCH_TARGETS 6-D targets each
#                        the FK of a joint sample kept when clear (src/tools/keepout_bench.c):
#                        the hybrid with the model and a KEEPOUT_CLEARANCE clearance beside
#                        the same targets without it, every answer re-checked by KDL's FK
#                        and FCL's distances, and KDL's LMA with random restarts, each
#                        answer checked by FCL, retried until clear within 5 ms
#                        (src/tools/kdl_keepout.cpp); mk/bench_keepout.sh runs them and
#                        mk/keepout_doc.sh writes the table into docs/keepout.md.
#                        Needs KDL, kdl_parser and FCL (mk/deps.sh kdl fcl).
KEEPOUT_BENCH := $(BUILD)/keepout_bench
KDL_KEEPOUT := $(BUILD)/kdl_keepout
KEEPOUT_REPS ?= 3
KEEPOUT_CLEARANCE ?= 0.01

DEPFILES += $(BUILD)/obj/keepout/keepout_bench.d
$(BUILD)/obj/keepout/keepout_bench.o: src/tools/keepout_bench.c $(BUILD)/obj/keepout/keepout_bench.d $(BUILD_CONFIG)
	@mkdir -p $(@D)
	$(Q)$(COMPILE) $(CLI_INC) $(CLI_CPPFLAGS) -c $< -o $@

$(KEEPOUT_BENCH): $(BUILD)/obj/keepout/keepout_bench.o $(BENCH_TARGETS_OBJ) $(CLI_PARTS) $(LIB)
	$(Q)$(LINK) -o $@ $^ $(CLI_LIBS) $(LINK_LIBS)

$(KDL_KEEPOUT): src/tools/kdl_keepout.cpp src/tools/kdl_restarts.hpp src/tools/kdl_stats.hpp
	@mkdir -p $(@D)
	$(Q)$(CXX) $(KDL_CXXFLAGS) -std=c++14 -Wall -Wextra -Werror $$(pkg-config --cflags orocos-kdl fcl) \
	    -o $@ src/tools/kdl_keepout.cpp -lkdl_parser -lurdfdom_model $$(pkg-config --libs orocos-kdl fcl)

.PHONY: bench-keepout
bench-keepout: $(KEEPOUT_BENCH)
	@echo; echo "== keep-out: $(BENCH_TARGETS) clear 6-D targets per arm, clearance $(KEEPOUT_CLEARANCE) m; ok = 1e-9 m and 1e-9 rad, clear by FCL"
	@echo "$$(date -u '+%Y-%m-%d %H:%M UTC'), $$(uname -m), $$(nproc) cores, load $$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null), least of $(KEEPOUT_REPS) repeats per target" > $(BUILD)/bench-keepout.env
	@if sh mk/deps.sh kdl >/dev/null 2>&1 && sh mk/deps.sh fcl >/dev/null 2>&1 && command -v $(CXX) >/dev/null 2>&1 && \
	    $(MAKE) --no-print-directory $(KDL_KEEPOUT) >/dev/null; then \
	    sh mk/bench_keepout.sh $(KEEPOUT_BENCH) $(KDL_KEEPOUT) $(BENCH_TARGETS) $(KEEPOUT_REPS) $(KEEPOUT_CLEARANCE) $(BUILD) | tee $(BUILD)/bench-keepout.out && \
	    sh mk/keepout_doc.sh $(BUILD)/bench-keepout.out $(BUILD)/bench-keepout.env docs/keepout.md; \
	else \
	    echo "(skipped: Orocos KDL, kdl_parser, FCL or $(CXX) not installed: sh mk/deps.sh kdl fcl)"; \
	fi

bench: bench-keepout
